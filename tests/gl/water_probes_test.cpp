// The water pass's benchmark probes (WaterPassProbes): the visible-pixel count per surface
// that tarn-bench reflections' `wasted` column rests on must count the pool's water when the
// camera sees it and none when something in front hides it, and no query is made while the probes
// are off.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_scene.h"
#include "render/png_writer.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 320, kHeight = 180;

class WaterProbes : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    pool_.create();
  }

  WaterPassMeasurement render_from(glm::dvec3 eye_m, glm::dvec3 target_m) {
    CameraPath path;
    path.fov_deg = 50.0;
    path.keys.push_back({0.0, eye_m, target_m});
    const CameraState camera =
        camera_on_path(path, 0.0, float(kWidth) / kHeight, far_plane_for(pool_.level.terrain));
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*pool_.world, 0, camera, time_s_, *pool_.scene, target);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;
    if (const char* dump = std::getenv("TARN_TEST_DUMP")) {
      (void)write_png_rgb8(std::string(dump) + "/probes" + std::to_string(dumped_++) + ".png",
                           kWidth, kHeight, target.read_rgb8());
    }
    return pool_.scene->read_water_probes();
  }

  testing::PoolScene pool_;
  double time_s_ = 0.0;
  int dumped_ = 0;
};

const glm::dvec3 kPoolCentre(32.0, 5.0, 30.0);

TEST_F(WaterProbes, VisiblePixelsCountThePoolInViewAndNoneWhenHidden) {
  pool_.scene->set_water_probes({.gpu_time = true, .visible_pixels = true});
  // From the near shore (the "fixed" camera): most of the frame's lower half is water.
  const WaterPassMeasurement seen = render_from({32.0, 11.0, 62.0}, kPoolCentre);
  ASSERT_EQ(seen.visible_px.count(1), 1u);
  EXPECT_GT(seen.visible_px.at(1), uint64_t(kWidth * kHeight / 10));
  EXPECT_GT(seen.gpu_ms, 0.0);
  // The same view with a 2 m cube just in front of the eye: the pool is in the frustum (and
  // drawn) but hidden.
  const glm::dvec3 eye(32.0, 11.0, 62.0);
  const glm::vec3 in_front(eye + 2.0 * glm::normalize(kPoolCentre - eye));
  pool_.scene->set_markers({{in_front, 1.0f, {0.5f, 0.5f, 0.5f}}});
  const WaterPassMeasurement hidden = render_from(eye, kPoolCentre);
  ASSERT_EQ(hidden.visible_px.count(1), 1u) << "the pool should be drawn (in the frustum)";
  EXPECT_EQ(hidden.visible_px.at(1), 0u);
}

TEST_F(WaterProbes, NothingIsMeasuredWhileTheProbesAreOff) {
  const WaterPassMeasurement off = render_from({32.0, 11.0, 62.0}, kPoolCentre);
  EXPECT_TRUE(off.visible_px.empty());
  EXPECT_EQ(off.gpu_ms, 0.0);
}

}  // namespace
}  // namespace tarn::render
