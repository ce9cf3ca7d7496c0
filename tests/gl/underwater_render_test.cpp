// The view from under the pool's surface, measured in the linear HDR scene (before the tone
// map): the fog over a view ray's path under water lets exp(-density * d) of the bed through,
// within 1 %, and the surface seen from below shows the sky inside Snell's window
// (asin(1 / 1.333) from the vertical) and the water body, totally reflected, outside it.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "gl_test_context.h"
#include "level/framing.h"
#include "level/underwater.h"
#include "pool_level.h"
#include "render/scene_renderer.h"
#include "world/world.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr double kBedM = 1.0;  // the pool's flat bed in its far half (pool_level.h)

class UnderwaterRender : public testing::GlTest {
 protected:
  // The pool with black fog: the water body is black, so what the fog lets through is the
  // ratio of a pixel with the underwater effect to the same pixel without it.
  void SetUp() override {
    testing::GlTest::SetUp();
    level_ = testing::make_pool_level();
    level_.water.surfaces[0].fog.color = {0.0, 0.0, 0.0};
    auto world = world::World::create(level_, assets_);
    ASSERT_TRUE(world.ok()) << world.error().message();
    world_ = std::make_unique<world::World>(std::move(*world));
    auto scene = SceneRenderer::create(level_, assets_, ".");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    scene_ = std::make_unique<SceneRenderer>(std::move(*scene));
    scene_->set_terrain_error_px(0.0);  // the full mesh: the bed is exactly flat
  }

  // The linear scene (RGBA floats, bottom row first) seen by `camera`.
  std::vector<float> render(const CameraState& camera, bool underwater, bool detail_normals) {
    RenderSettings settings;
    settings.effects.underwater = underwater;
    settings.effects.detail_normals = detail_normals;
    world_->set_render_settings(settings);
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*world_, 0, camera, time_s_, *scene_, target);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;
    return scene_->read_linear_rgba();
  }

  CameraState camera_at(glm::vec3 eye, glm::vec3 target) const {
    return look_at(eye, target, 50.0f, float(kWidth) / kHeight);
  }

  // The unit view ray through the centre of pixel (x, y), bottom row first.
  static glm::dvec3 ray_of(const CameraState& view, int x, int y) {
    const glm::mat4 inverse = glm::inverse(view.view_projection());
    const glm::vec2 ndc((static_cast<float>(x) + 0.5f) / kWidth * 2.0f - 1.0f,
                        (static_cast<float>(y) + 0.5f) / kHeight * 2.0f - 1.0f);
    const glm::vec4 near = inverse * glm::vec4(ndc, -1.0f, 1.0f);
    const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    return glm::normalize(glm::dvec3(glm::vec3(far) / far.w - glm::vec3(near) / near.w));
  }

  static float green(const std::vector<float>& rgba, int x, int y) {
    return rgba[(static_cast<size_t>(y) * kWidth + x) * 4 + 1];
  }

  Level level_;
  world::PropAssets assets_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<SceneRenderer> scene_;
  double time_s_ = 0.0;
};

TEST_F(UnderwaterRender, FogLetsThroughExpOfMinusDensityTimesThePathWithinOnePercent) {
  // 2 m under the surface over the deep flat bed, looking down the pool at it.
  const glm::vec3 eye(32.0f, 3.0f, 22.0f);
  ASSERT_EQ(surface_holding_eye(level_, glm::dvec3(eye)), 1);
  const CameraState view = camera_at(eye, {32.0f, 1.0f, 27.0f});
  const std::vector<float> clear = render(view, false, true);
  const std::vector<float> fogged = render(view, true, true);
  const double density = level_.water.surfaces[0].fog.density;
  int measured = 0;
  double worst = 0.0;
  for (int y = 0; y < kHeight; y += 5) {
    for (int x = 0; x < kWidth; x += 5) {
      const glm::dvec3 ray = ray_of(view, x, y);
      if (ray.y > -0.05) continue;  // towards the bed only
      const double t_m = (kBedM - eye.y) / ray.y;
      const glm::dvec3 hit = glm::dvec3(eye) + t_m * ray;
      // Only the flat bed: the far half of the basin, away from its sloping rim.
      if (hit.z > 34.0 || std::hypot(hit.x - 32.0, hit.z - 30.0) > 16.0) continue;
      const double expected = underwater_transmittance(density, t_m);
      const double got = green(fogged, x, y) / green(clear, x, y);
      worst = std::max(worst, std::abs(got / expected - 1.0));
      ++measured;
    }
  }
  EXPECT_GT(measured, 100);
  EXPECT_LT(worst, 0.01) << "largest relative error of the fog factor over " << measured
                         << " pixels";
}

TEST_F(UnderwaterRender, WithoutTheEffectTheSceneUnderWaterIsNotFogged) {
  const glm::vec3 eye(32.0f, 3.0f, 22.0f);
  const CameraState view = camera_at(eye, {32.0f, 1.0f, 27.0f});
  const std::vector<float> clear = render(view, false, true);
  const std::vector<float> fogged = render(view, true, true);
  const int x = kWidth / 2, y = kHeight / 2;
  EXPECT_LT(green(fogged, x, y), 0.5f * green(clear, x, y));
}

TEST_F(UnderwaterRender, SurfaceFromBelowShowsTheSkyInsideSnellsWindowOnly) {
  // 2 m under the surface, looking up at it; still water, no detail normals: the window's
  // rim is the critical angle from the vertical.
  const glm::vec3 eye(32.0f, 3.0f, 26.0f);
  const CameraState view = camera_at(eye, {32.0f, 10.0f, 22.0f});
  const std::vector<float> image = render(view, true, false);
  const double critical_deg = critical_angle_rad() * 180.0 / M_PI;
  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; y += 3) {
    for (int x = 0; x < kWidth; x += 3) {
      const glm::dvec3 ray = ray_of(view, x, y);
      if (ray.y <= 0.05) continue;
      const glm::dvec3 hit = glm::dvec3(eye) + (testing::kPoolWaterLevelM - eye.y) / ray.y * ray;
      if (std::hypot(hit.x - 32.0, hit.z - 30.0) > 15.0) continue;  // over the water only
      const double from_vertical_deg = std::acos(ray.y) * 180.0 / M_PI;
      if (from_vertical_deg < critical_deg - 2.0) {
        EXPECT_GT(green(image, x, y), 0.05f) << "inside the window at " << from_vertical_deg;
        ++inside;
      } else if (from_vertical_deg > critical_deg + 2.0) {
        EXPECT_LT(green(image, x, y), 1e-3f) << "outside the window at " << from_vertical_deg;
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
}

}  // namespace
}  // namespace tarn::render
