// GPU occlusion feeding the scheduler: the water pixels that pass the depth test in the main
// pass (the water pass's GL_SAMPLES_PASSED queries) reach the world's plans two frames late
// as the surfaces' visible_px. On the pool level, seen from behind its hill, the terrain hides
// the pool completely: once the counts arrive its visible_px is 0 and it is not captured;
// raised above the hill it is captured again within 2 frames. Every test here also fails on
// a GL error (GlTest).
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_scene.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 320, kHeight = 180;
const glm::dvec3 kPoolCentre(32.0, 5.0, 30.0);
// Just beyond the terrain's edge behind the hill (the ground 9.2 m at the edge, the hill's top
// 15 m at z = 4): the hill fills the view and every line to the pool passes through it.
const glm::dvec3 kBehindHill(32.0, 10.0, -1.5);
// High above the same spot: the pool shows over the hill.
const glm::dvec3 kAboveHill(32.0, 40.0, -1.5);

class Occlusion : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    pool_.create();
    // Repeatable: the counts a plan uses are waited for when not yet there.
    pool_.scene->set_occlusion_readback_waits(true);
  }

  // Renders the next frame from eye_m and returns its plan's entry for the pool.
  reflect::SurfacePlan render_from(glm::dvec3 eye_m, bool* captured) {
    CameraPath path;
    path.fov_deg = 50.0;
    path.keys.push_back({0.0, eye_m, kPoolCentre});
    const CameraState camera =
        camera_on_path(path, 0.0, float(kWidth) / kHeight, far_plane_for(pool_.level.terrain));
    const Status drawn = render_view(*pool_.world, 0, camera, time_s_, *pool_.scene, target_);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;
    const reflect::CapturePlan* plan = pool_.world->last_plan(0);
    EXPECT_NE(plan, nullptr);
    EXPECT_EQ(plan->surfaces.size(), 1u);
    *captured = std::find(plan->captured_groups.begin(), plan->captured_groups.end(), 1) !=
                plan->captured_groups.end();
    return plan->surfaces.at(0);
  }

  testing::PoolScene pool_;
  gl::RenderTarget target_{kWidth, kHeight};
  double time_s_ = 0.0;
};

TEST_F(Occlusion, HiddenWaterIsNotCapturedAndIsCapturedWithinTwoFramesOnceSeen) {
  ASSERT_EQ(world::World::kMeasuredOcclusionLagFrames, 2);
  bool captured = false;
  // Frames 0 and 1 have no count yet: they plan by the bounds, and the pool (in the frustum,
  // the eye above it) is captured.
  reflect::SurfacePlan pool = render_from(kBehindHill, &captured);
  EXPECT_FALSE(pool.visible_px);
  EXPECT_TRUE(captured);
  render_from(kBehindHill, &captured);
  for (int frame = 2; frame < 6; ++frame) {
    pool = render_from(kBehindHill, &captured);
    ASSERT_TRUE(pool.visible_px) << "frame " << frame << ": frame " << frame - 2 << "'s count";
    EXPECT_EQ(*pool.visible_px, 0.0) << "frame " << frame << ": the hill hides the pool";
    EXPECT_FALSE(pool.visible);
    EXPECT_FALSE(captured) << "frame " << frame << ": hidden water was captured";
  }
  // Raised above the hill at frame 6: captured by frame 8, with the pixels it showed.
  std::optional<int> captured_at;
  for (int frame = 6; frame <= 8 && !captured_at; ++frame) {
    pool = render_from(kAboveHill, &captured);
    if (captured) captured_at = frame;
  }
  ASSERT_TRUE(captured_at) << "the pool in view was not captured within 2 frames";
  EXPECT_EQ(*captured_at, 8) << "frames 6 and 7 still plan with the hidden frames' counts";
  ASSERT_TRUE(pool.visible_px);
  EXPECT_GT(*pool.visible_px, kWidth * kHeight / 100.0);
}

TEST_F(Occlusion, WithMeasuredOcclusionOffTheHiddenPoolIsCaptured) {
  pool_.world->set_measured_occlusion(false);
  bool captured = false;
  for (int frame = 0; frame < 4; ++frame) {
    const reflect::SurfacePlan pool = render_from(kBehindHill, &captured);
    EXPECT_FALSE(pool.visible_px);
    EXPECT_TRUE(captured) << "frame " << frame;
  }
}

}  // namespace
}  // namespace tarn::render
