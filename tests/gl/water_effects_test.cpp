// The water's caustics and excitement foam on the GPU (render/water_surface_effects.h): the
// caustics light map the pool's frame splats keeps the light still water lets through within
// 5 % (every texel exactly 1 over still water, the flat-bed value), while the ripple of a
// drop focuses and spreads it; the GPU splat of a field matches the CPU reference's sum; and
// foam forms where a drop excites the water, none on still water, and fades once it calms.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "gl_test_context.h"
#include "level/framing.h"
#include "pool_scene.h"
#include "sim/caustics.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr int kPoolSurface = 1;

class WaterEffectsTest : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    pool_.create();
  }

  // Steps the world by 1/60 s and renders the pool from its near shore.
  void frame() {
    pool_.world->step(1.0 / 60.0);
    time_s_ += 1.0 / 60.0;
    CameraPath path;
    path.fov_deg = 50.0;
    path.keys.push_back({0.0, {32.0, 11.0, 62.0}, {32.0, 5.0, 30.0}});
    const CameraState camera =
        camera_on_path(path, 0.0, float(kWidth) / kHeight, far_plane_for(pool_.level.terrain));
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*pool_.world, 0, camera, time_s_, *pool_.scene, target);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message();
  }

  const world::WaterSimulation::Surface& surface() const {
    return pool_.world->water().surfaces().at(*pool_.world->water().index_of(kPoolSurface));
  }
  double still_sum() const {
    return sim::still_light_sum(surface().width, surface().height,
                                WaterSurfaceEffects::kCausticsTexelsPerCell);
  }
  std::vector<float> light() const {
    return pool_.scene->water().surface_effects().read_caustics(kPoolSurface);
  }
  std::vector<float> foam() const {
    return pool_.scene->water().surface_effects().read_foam(kPoolSurface);
  }

  testing::PoolScene pool_;
  double time_s_ = 0.0;
};

double sum(const std::vector<float>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

TEST_F(WaterEffectsTest, StillWaterSplatsTheFlatBedValue) {
  frame();
  const std::vector<float> map = light();
  ASSERT_FALSE(map.empty());
  EXPECT_NEAR(sum(map) / still_sum(), 1.0, 1e-3);
  // Every texel 1, up to the rounding of the GPU's still-water offsets (about 1e-5).
  EXPECT_NEAR(*std::max_element(map.begin(), map.end()), 1.0f, 1e-3f);
}

TEST_F(WaterEffectsTest, CausticsOfARippleConserveTheLightWithinFivePercent) {
  ASSERT_TRUE(pool_.world->drop({28.0f, 38.0f}, 2.5f, 0.3f));
  for (int k = 0; k < 30; ++k)
    frame();
  const std::vector<float> map = light();
  ASSERT_FALSE(map.empty());
  EXPECT_NEAR(sum(map) / still_sum(), 1.0, 0.05);
  // The simulation's metre-long waves are gentle lenses: 1.15 here.
  EXPECT_GT(*std::max_element(map.begin(), map.end()), 1.05f) << "the ripple focuses no light";
  // The same heights splatted by the CPU reference land the same light.
  const world::WaterSimulation& water = pool_.world->water();
  const size_t index = *water.index_of(kPoolSurface);
  const sim::HeightField& field = water.field(index);
  RenderSettings defaults;
  const sim::LightMap cpu = sim::splat_caustics(
      field.heights(), field.width(), field.height(), field.params().cell_m,
      {SceneLighting{}.sun_direction, static_cast<float>(defaults.caustics_depth_m),
       WaterSurfaceEffects::kCausticsTexelsPerCell});
  EXPECT_NEAR(sum(map) / cpu.sum(), 1.0, 0.01);
}

TEST_F(WaterEffectsTest, FoamFormsWhereADropExcitesTheWaterAndFades) {
  for (int k = 0; k < 3; ++k)
    frame();
  std::vector<float> calm = foam();
  ASSERT_FALSE(calm.empty());
  EXPECT_EQ(*std::max_element(calm.begin(), calm.end()), 0.0f) << "foam on still water";
  ASSERT_TRUE(pool_.world->drop({28.0f, 38.0f}, 2.5f, 0.3f));
  for (int k = 0; k < 20; ++k)
    frame();
  const std::vector<float> excited = foam();
  const float most = *std::max_element(excited.begin(), excited.end());
  EXPECT_GT(most, 0.3f);
  // Once the ripple has spread out and calmed, what it left fades.
  for (int k = 0; k < 400; ++k)
    frame();
  const std::vector<float> later = foam();
  EXPECT_LT(*std::max_element(later.begin(), later.end()), 0.5f * most);
}

}  // namespace
}  // namespace tarn::render
