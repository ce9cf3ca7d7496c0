// The water shader checked against geometry, not against a golden: a bright marker above
// the pool must show in the reflection exactly where mirroring its position through the
// water plane predicts, never above the waterline, and a marker under the water must not be
// reflected at all (the oblique near plane clips it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_level.h"
#include "pool_scene.h"
#include "reflect/mirror.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 640, kHeight = 360;

class WaterRender : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    pool_.create();
    if (HasFatalFailure()) return;
    camera_ = camera_on_path(level_.cameras.at("fixed"), 0.0, float(kWidth) / kHeight,
                             far_plane_for(level_.terrain));
  }

  // Only the reflection: no refraction (so nothing under the water shows through), an even
  // Fresnel mix, a flat still surface.
  void reflection_only(bool reflection) {
    RenderSettings settings;
    settings.effects = {reflection, false, false, false, false, false, false, false, false};
    world_->set_render_settings(settings);
    // The newest capture only: with blending, a capture fades in over the next interval.
    reflect::ScheduleOptions schedule = world_->schedule();
    schedule.interpolate = false;
    world_->set_schedule(schedule);
  }

  std::vector<uint8_t> render(const std::vector<Marker>& markers) {
    scene_->set_markers(markers);
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*world_, 0, camera_, time_s_, *scene_, target);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;  // each render is a frame of its own, captured afresh
    std::vector<uint8_t> pixels = target.read_rgb8();
    if (const char* dump = std::getenv("TARN_TEST_DUMP")) {
      (void)write_png_rgb8(std::string(dump) + "/frame" + std::to_string(dumped_++) + ".png",
                           kWidth, kHeight, pixels);
    }
    return pixels;
  }

  // Image pixel (x right, y down) where a world point lands.
  glm::vec2 pixel_of(glm::vec3 p) const {
    const glm::vec4 clip = camera_.view_projection() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * kWidth, (0.5f - ndc.y * 0.5f) * kHeight};
  }

  static std::vector<glm::ivec2> changed(const std::vector<uint8_t>& a,
                                         const std::vector<uint8_t>& b) {
    std::vector<glm::ivec2> out;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const size_t k = (static_cast<size_t>(y) * kWidth + x) * 3;
        int diff = 0;
        for (int c = 0; c < 3; ++c)
          diff = std::max(diff, std::abs(int(a[k + c]) - int(b[k + c])));
        if (diff > 24) out.push_back({x, y});
      }
    }
    return out;
  }

  testing::PoolScene pool_;
  const Level& level_ = pool_.level;
  std::unique_ptr<world::World>& world_ = pool_.world;
  std::unique_ptr<SceneRenderer>& scene_ = pool_.scene;
  CameraState camera_;
  double time_s_ = 0.0;
  int dumped_ = 0;
};

const glm::vec3 kMagenta(6.0f, 0.0f, 6.0f);

TEST_F(WaterRender, MarkerReflectionLandsWhereMirroringPredictsAndBelowTheWaterline) {
  const float level = static_cast<float>(testing::kPoolWaterLevelM);
  const Marker marker{{32.0f, level + 3.0f, 20.0f}, 0.5f, kMagenta};

  reflection_only(true);
  const std::vector<uint8_t> plain = render({});
  const std::vector<uint8_t> with_marker = render({marker});
  reflection_only(false);
  const std::vector<uint8_t> plain_no_reflection = render({});
  const std::vector<uint8_t> direct_only = render({marker});

  // What the marker changed with reflections on, less what it changed with them off: the
  // pixels of its reflection alone.
  std::vector<glm::ivec2> all = changed(plain, with_marker);
  std::vector<glm::ivec2> direct = changed(plain_no_reflection, direct_only);
  std::vector<glm::ivec2> reflected;
  for (const glm::ivec2& p : all) {
    if (std::find(direct.begin(), direct.end(), p) == direct.end()) reflected.push_back(p);
  }
  ASSERT_GT(direct.size(), 20u) << "the marker itself is not visible";
  ASSERT_GT(reflected.size(), 20u) << "the marker has no reflection";
  // The mirror image of a cube is a cube of the same size: similar pixel counts.
  EXPECT_GT(reflected.size(), direct.size() / 3);
  EXPECT_LT(reflected.size(), direct.size() * 3);

  glm::vec2 centroid(0.0f);
  for (const glm::ivec2& p : reflected)
    centroid += glm::vec2(p) + 0.5f;
  centroid /= static_cast<float>(reflected.size());
  const glm::vec3 image = glm::vec3(reflect::mirror_matrix({0.0f, 1.0f, 0.0f, -level}) *
                                    glm::vec4(marker.center_m, 1.0f));
  const glm::vec2 predicted = pixel_of(image);
  EXPECT_NEAR(centroid.x, predicted.x, 2.0f);
  EXPECT_NEAR(centroid.y, predicted.y, 2.0f);

  // The waterline under the marker: its foot on the plane. A reflection never rises above it.
  const float waterline_y = pixel_of({marker.center_m.x, level, marker.center_m.z}).y;
  for (const glm::ivec2& p : reflected)
    EXPECT_GT(float(p.y), waterline_y) << p.x << "," << p.y;
}

TEST_F(WaterRender, MarkerBelowTheWaterIsNotReflected) {
  const float level = static_cast<float>(testing::kPoolWaterLevelM);
  // 2 m under the surface, 2 m above the bed; unclipped, its mirror image would float 2 m
  // above the water in plain view of the camera.
  const Marker marker{{32.0f, level - 2.0f, 20.0f}, 0.5f, kMagenta};
  reflection_only(true);
  const std::vector<uint8_t> plain = render({});
  const std::vector<uint8_t> with_marker = render({marker});
  EXPECT_EQ(changed(plain, with_marker).size(), 0u);
}

TEST_F(WaterRender, MarkerUnderTheWaterShowsThroughRefraction) {
  // The other side of the test above: with refraction on, the same marker is seen through
  // the water (fogged), so the previous test's silence is the clip plane's doing.
  const float level = static_cast<float>(testing::kPoolWaterLevelM);
  const Marker marker{{32.0f, level - 1.0f, 20.0f}, 0.5f, kMagenta};
  RenderSettings settings;
  settings.effects.detail_normals = false;
  settings.effects.displacement = false;
  world_->set_render_settings(settings);
  EXPECT_GT(changed(render({}), render({marker})).size(), 10u);
}

TEST_F(WaterRender, HeightsViewShowsARaisedDropInRedAndStillWaterInGrey) {
  const float level = static_cast<float>(testing::kPoolWaterLevelM);
  const glm::vec2 drop_m(32.0f, 34.0f), still_m(20.0f, 34.0f);  // 12 m apart, both in the pool
  ASSERT_TRUE(world_->drop(drop_m, 2.0f, 0.5f));
  auto rgb_at = [&](const std::vector<uint8_t>& pixels, glm::vec2 xz) {
    const glm::ivec2 p(pixel_of({xz.x, level, xz.y}));
    const size_t k = (static_cast<size_t>(p.y) * kWidth + static_cast<size_t>(p.x)) * 3;
    return glm::ivec3(pixels[k], pixels[k + 1], pixels[k + 2]);
  };

  scene_->set_heights_view(0.05f);
  const std::vector<uint8_t> heights = render({});
  const glm::ivec3 raised = rgb_at(heights, drop_m), still = rgb_at(heights, still_m);
  EXPECT_GT(raised.r, raised.b + 120) << "the drop's crest is not red";
  EXPECT_GT(raised.r, raised.g + 120);
  EXPECT_LT(std::abs(still.r - still.b), 12) << "still water is not grey";
  EXPECT_LT(std::abs(still.r - still.g), 12);
  EXPECT_GT(still.r, 60);

  // Off again, the same water is shaded: the crest is no longer red.
  scene_->set_heights_view(0.0f);
  const glm::ivec3 shaded = rgb_at(render({}), drop_m);
  EXPECT_LT(shaded.r, shaded.b + 40);
}

}  // namespace
}  // namespace tarn::render
