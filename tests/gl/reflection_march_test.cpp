// Depth-aware reuse of a reflection capture (ReflectionLookup::kMarch) against the image a
// capture taken this frame gives, on the pool test level: a capture taken from an eye some
// metres away must, marched through its depth, come measurably closer to the every-frame
// image than the plain lookup of the same stale capture does; and a capture taken from this
// very eye must look the same either way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_level.h"
#include "water_psnr.h"
#include "pool_scene.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 640, kHeight = 360;

class ReflectionMarch : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    pool_.create();
    if (HasFatalFailure()) return;
    const float aspect = float(kWidth) / kHeight;
    here_ = camera_on_path(level_.cameras.at("fixed"), 0.0, aspect, far_plane_for(level_.terrain));
    // The eye the stale capture was taken from: 5 m to the side and 2 m higher, looking at
    // the same point (what a camera walking round the pool saw a moment ago).
    CameraPath moved = level_.cameras.at("fixed");
    moved.keys[0].position_m += glm::dvec3(5.0, 2.0, 0.0);
    there_ = camera_on_path(moved, 0.0, aspect, far_plane_for(level_.terrain));

    // Only the reflection (no refraction to dilute the score, an even Fresnel mix, a flat
    // still surface), and the newest capture alone.
    RenderSettings settings;
    settings.effects = {true, false, false, false, false, false, false, false, false};
    world_->set_render_settings(settings);
    schedule_capturing(true);
  }

  // every-frame (capture every frame) or graded with no capture budget (keep the last one).
  void schedule_capturing(bool capture) {
    reflect::ScheduleOptions schedule = world_->schedule();
    schedule.policy = capture ? SchedulePolicy::kEveryFrame : SchedulePolicy::kGraded;
    schedule.budget.captures_per_frame = 0;
    schedule.budget.budget_ms = 0.0;
    schedule.interpolate = false;
    world_->set_schedule(schedule);
  }

  std::vector<uint8_t> render(const CameraState& camera, ReflectionLookup lookup) {
    scene_->set_reflection_lookup(lookup);
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*world_, 0, camera, time_s_, *scene_, target);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;
    std::vector<uint8_t> pixels = target.read_rgb8();
    if (const char* dump = std::getenv("TARN_TEST_DUMP")) {
      (void)write_png_rgb8(std::string(dump) + "/march" + std::to_string(dumped_++) + ".png",
                           kWidth, kHeight, pixels);
    }
    return pixels;
  }

  // The frame here with a capture taken here this frame, and its water mask.
  std::vector<uint8_t> every_frame(ReflectionLookup lookup, std::vector<uint8_t>* water) {
    schedule_capturing(true);
    std::vector<uint8_t> pixels = render(here_, lookup);
    if (water) *water = scene_->read_water_mask();
    return pixels;
  }

  // The frame here showing the capture taken over there one frame before.
  std::vector<uint8_t> stale(ReflectionLookup lookup) {
    schedule_capturing(true);
    (void)render(there_, lookup);
    schedule_capturing(false);
    return render(here_, lookup);
  }

  testing::PoolScene pool_;
  const Level& level_ = pool_.level;
  std::unique_ptr<world::World>& world_ = pool_.world;
  std::unique_ptr<SceneRenderer>& scene_ = pool_.scene;
  CameraState here_, there_;
  double time_s_ = 0.0;
  int dumped_ = 0;
};

TEST_F(ReflectionMarch, StaleCaptureMarchedIsCloserToTheEveryFrameImageThanProjected) {
  std::vector<uint8_t> water;
  const std::vector<uint8_t> reference_plain = every_frame(ReflectionLookup::kPlain, &water);
  const std::vector<uint8_t> reference_march = every_frame(ReflectionLookup::kMarch, nullptr);
  const std::vector<uint8_t> stale_plain = stale(ReflectionLookup::kPlain);
  const std::vector<uint8_t> stale_march = stale(ReflectionLookup::kMarch);

  const double plain_db =
      testing::water_psnr_db(stale_plain, reference_plain, water, kWidth, 0, kWidth, 10000);
  const double march_db =
      testing::water_psnr_db(stale_march, reference_march, water, kWidth, 0, kWidth, 10000);
  // Against one reference for both, so the lookups' own small differences count too.
  const double march_vs_plain_reference_db =
      testing::water_psnr_db(stale_march, reference_plain, water, kWidth, 0, kWidth, 10000);
  std::printf(
      "stale capture (5 m aside, 2 m up): plain %.2f dB, march %.2f dB "
      "(%.2f dB against the plain every-frame image)\n",
      plain_db, march_db, march_vs_plain_reference_db);
  // Measured on llvmpipe: plain 24.1 dB, march 33.0 dB (33.5 against the plain reference).
  EXPECT_GT(march_db, plain_db + 5.0);
  EXPECT_GT(march_vs_plain_reference_db, plain_db + 5.0);
  // The stale capture must really have been stale: the plain lookup of it is visibly off.
  EXPECT_LT(plain_db, 35.0);
}

TEST_F(ReflectionMarch, CaptureFromThisEyeLooksTheSameMarchedOrProjected) {
  std::vector<uint8_t> water;
  const std::vector<uint8_t> plain = every_frame(ReflectionLookup::kPlain, &water);
  const std::vector<uint8_t> march = every_frame(ReflectionLookup::kMarch, nullptr);
  const double db = testing::water_psnr_db(march, plain, water, kWidth, 0, kWidth, 10000);
  std::printf("capture from this eye: march against plain %.2f dB\n", db);
  EXPECT_GT(db, 40.0);
}

}  // namespace
}  // namespace tarn::render
