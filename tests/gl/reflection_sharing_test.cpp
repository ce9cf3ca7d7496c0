// Near-level sharing as drawn (issue 12 item 4): the pool cut down its middle into two
// surfaces 10 cm apart in height, one capture per frame. With sharing the group that is not
// captured shows the other group's capture and must come close to the every-frame image;
// with sharing off that same frame it has no capture yet and shows the sky, visibly worse.
// The scheduler's choice is unit-tested (CaptureSharing.*); this checks that the renderer
// really draws a sharer from its host's capture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <memory>
#include <vector>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_level.h"
#include "water_psnr.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"
#include "world/world.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 640, kHeight = 360;
constexpr double kSecondLevelM = testing::kPoolWaterLevelM + 0.1;

// The pool with its water split at x = 32 m, the plane the fixed camera stands and looks in:
// surface 1 fills the left half of the picture, surface 2 (10 cm higher) the right half.
Level make_split_pool_level() {
  Level level = testing::make_pool_level();
  WaterMask& mask = level.water.mask;
  for (int j = 0; j < mask.height; ++j) {
    for (int i = mask.width / 2; i < mask.width; ++i) {
      uint16_t& id = mask.ids[static_cast<size_t>(j) * mask.width + i];
      if (id == 1) id = 2;
    }
  }
  WaterSurface second = level.water.surfaces.front();
  second.id = 2;
  second.name = "Pool, right half";
  second.level_m = kSecondLevelM;
  level.water.surfaces.push_back(second);
  return level;
}

class ReflectionSharing : public testing::GlTest {
 protected:
  struct Frame {
    std::vector<uint8_t> pixels, water;
    reflect::CapturePlan plan;
  };

  // The last of `frames` frames (1/60 s apart, a still camera) of a fresh world and renderer
  // under `schedule`: reflections only, as in the march test, so the score measures what the
  // captures show.
  Frame render_frames(const reflect::ScheduleOptions& schedule, int frames) {
    Frame out;
    auto world = world::World::create(level_, assets_);
    EXPECT_TRUE(world.ok()) << world.error().message();
    if (!world.ok()) return out;
    auto scene = SceneRenderer::create(level_, assets_, ".");
    EXPECT_TRUE(scene.ok()) << scene.error().message();
    if (!scene.ok()) return out;
    RenderSettings settings;
    settings.effects = {true, false, false, false, false, false, false};
    world->set_render_settings(settings);
    world->set_schedule(schedule);
    const CameraState camera = camera_on_path(
        level_.cameras.at("fixed"), 0.0, float(kWidth) / kHeight, far_plane_for(level_.terrain));
    gl::RenderTarget target(kWidth, kHeight);
    for (int frame = 0; frame < frames; ++frame) {
      const Status drawn = render_view(*world, 0, camera, frame / 60.0, *scene, target);
      EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    }
    out.pixels = target.read_rgb8();
    out.water = scene->read_water_mask();
    if (const char* dump = std::getenv("TARN_TEST_DUMP")) {
      (void)write_png_rgb8(std::string(dump) + "/sharing" + std::to_string(dumped_++) + ".png",
                           kWidth, kHeight, out.pixels);
    }
    if (const reflect::CapturePlan* plan = world->last_plan(0)) out.plan = *plan;
    return out;
  }

  reflect::ScheduleOptions one_capture(double share_px) {
    reflect::ScheduleOptions schedule = reflect::options_from(level_.schedule);
    schedule.policy = SchedulePolicy::kGraded;
    schedule.budget.captures_per_frame = 1;
    schedule.budget.budget_ms = 0.0;
    schedule.interpolate = false;
    schedule.share_px = share_px;
    return schedule;
  }

  Level level_ = make_split_pool_level();
  world::PropAssets assets_;
  int dumped_ = 0;
};

TEST_F(ReflectionSharing, ASharerShowsItsHostsCaptureInsteadOfTheSky) {
  reflect::ScheduleOptions every_frame = one_capture(0.0);
  every_frame.policy = SchedulePolicy::kEveryFrame;
  const Frame reference = render_frames(every_frame, 1);
  ASSERT_EQ(reference.plan.groups.size(), 2u) << "10 cm apart must make two groups";
  // Frame 0 captures one group; the other shows the sky (a group shares only a capture that
  // exists before the frame).
  const Frame sky = render_frames(one_capture(16.0), 1);
  ASSERT_EQ(sky.plan.captured_groups.size(), 1u);
  const int host = sky.plan.captured_groups.front();
  // Frame 1: the other group shows the host's capture from frame 0 and is not captured.
  const Frame shared = render_frames(one_capture(16.0), 2);
  ASSERT_EQ(shared.plan.groups.size(), 2u);
  const reflect::GroupPlan& sharer =
      shared.plan.groups[0].id == host ? shared.plan.groups[1] : shared.plan.groups[0];
  EXPECT_EQ(sharer.source, host);
  EXPECT_FALSE(sharer.captured);

  // The sharer's half of the picture (a few columns clear of the seam).
  const int x0 = sharer.id == 1 ? 0 : kWidth / 2 + 4;
  const int x1 = sharer.id == 1 ? kWidth / 2 - 4 : kWidth;
  const double shared_db = testing::water_psnr_db(shared.pixels, reference.pixels, reference.water,
                                                  kWidth, x0, x1, 5000);
  const double sky_db =
      testing::water_psnr_db(sky.pixels, reference.pixels, reference.water, kWidth, x0, x1, 5000);
  std::printf("sharer (surface %d) against every-frame: shared %.2f dB, no capture (sky) %.2f dB\n",
              sharer.id, shared_db, sky_db);
  // The host's plane is 10 cm off the sharer's: its capture is close, not exact.
  EXPECT_GT(shared_db, 30.0);
  EXPECT_GT(shared_db, sky_db + 10.0);
}

}  // namespace
}  // namespace tarn::render
