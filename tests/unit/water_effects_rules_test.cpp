// The pure rules behind the water's caustics and excitement foam (sim/caustics.h,
// sim/excitement_foam.h): the CPU reference of the caustics splat conserves the light over a
// flat bed and focuses it under a bulge; foam grows past the onset and decays by the second.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/caustics.h"
#include "sim/excitement_foam.h"
#include "sim/height_field.h"

namespace tarn::sim {
namespace {

constexpr float kCellM = 0.5f;
const glm::vec3 kSun = glm::normalize(glm::vec3(-0.45f, 0.62f, -0.35f));  // the levels' sun

// A 64 x 64 wave grid with a drop rippled outwards for `steps` frames.
std::vector<float> rippled_heights(int steps) {
  SimParams p;
  p.cell_m = kCellM;
  p.wave_speed = 3.0f;
  auto made = HeightField::create(64, 64, p);
  EXPECT_TRUE(made.ok());
  HeightField field = std::move(made).value();
  field.add_drop({16.0f, 15.0f}, 3.0f, 0.5f);
  for (int k = 0; k < steps; ++k)
    field.step(1.0 / 60.0);
  return {field.heights().begin(), field.heights().end()};
}

TEST(Caustics, RefractionFollowsSnellsLaw) {
  const glm::vec3 t = refract_into_water(-kSun, glm::vec3(0.0f, 1.0f, 0.0f));
  const float sin_in = std::sqrt(1.0f - kSun.y * kSun.y);
  const float sin_out = std::sqrt(1.0f - t.y * t.y);
  EXPECT_NEAR(sin_out, sin_in / kWaterRefractiveIndex, 1e-5f);
  EXPECT_LT(t.y, 0.0f);
  // Still water sends the light straight on to where it would land: no offset.
  const CausticsSplat splat{kSun, 2.0f, 2};
  EXPECT_NEAR(glm::length(caustic_offset_m(glm::vec3(0.0f, 1.0f, 0.0f), 0.0f, splat)), 0.0f, 1e-6f);
}

TEST(Caustics, StillWaterLightsEveryTexelOnce) {
  const std::vector<float> still(32 * 24, 0.0f);
  const LightMap map = splat_caustics(still, 32, 24, kCellM, {kSun, 2.0f, 2});
  ASSERT_EQ(map.width, 64);
  ASSERT_EQ(map.height, 48);
  EXPECT_DOUBLE_EQ(map.sum(), still_light_sum(32, 24, 2));
  // Inside the grid's vertices (texel centres 1.5 .. 2 (n - 1) - 0.5) every texel holds 1.
  for (int y = 1; y < map.height - 1; ++y)
    for (int x = 1; x < map.width - 1; ++x)
      ASSERT_FLOAT_EQ(map.texels[static_cast<size_t>(y) * map.width + x], 1.0f) << x << "," << y;
}

TEST(Caustics, RippledWaterConservesTheLightOverAFlatBed) {
  const std::vector<float> heights = rippled_heights(40);
  for (float depth_m : {0.5f, 2.0f, 5.0f}) {
    const LightMap map = splat_caustics(heights, 64, 64, kCellM, {kSun, depth_m, 2});
    const double ratio = map.sum() / still_light_sum(64, 64, 2);
    // The bound is 5 %; the splat keeps it within 0.1 % (the light lost is what lands
    // past the grid's edge, and texel-centre sampling of the landed triangles).
    EXPECT_NEAR(ratio, 1.0, 0.001) << "depth " << depth_m;
    // The ripples do make caustics: light focused and spread, not an even 1, the more so the
    // deeper the bed (the simulation's waves are metres long: gentle lenses).
    const auto [lo, hi] =
        std::minmax_element(map.texels.begin() + 2 * map.width, map.texels.end() - 2 * map.width);
    if (depth_m >= 2.0f) {
      EXPECT_GT(*hi, depth_m > 2.0f ? 1.15f : 1.05f) << "depth " << depth_m;
      EXPECT_LT(*lo, depth_m > 2.0f ? 0.9f : 0.97f) << "depth " << depth_m;
    }
  }
}

TEST(Caustics, ABulgeFocusesTheLightUnderIt) {
  // A smooth bump acts as a converging lens: with the sun overhead its light gathers under it
  // (0.2 m high, 1 m wide: curvature 0.2 /m, a focal length of about 20 m, so at 5 m the
  // light under it is about 1 / (1 - 5/20)^2 = 1.8 times still water's).
  std::vector<float> bump(33 * 33);
  for (int j = 0; j < 33; ++j)
    for (int i = 0; i < 33; ++i) {
      const float r2 = static_cast<float>((i - 16) * (i - 16) + (j - 16) * (j - 16));
      bump[static_cast<size_t>(j) * 33 + i] = 0.2f * std::exp(-r2 / 8.0f);
    }
  const LightMap map = splat_caustics(bump, 33, 33, kCellM, {{0.0f, 1.0f, 0.0f}, 5.0f, 2});
  const float centre = map.texels[static_cast<size_t>(33) * map.width + 33];
  EXPECT_GT(centre, 1.4f);
  EXPECT_NEAR(map.sum() / still_light_sum(33, 33, 2), 1.0, 0.001);
}

TEST(ExcitementFoam, ExcitementMeasuresSpeedAndSlopeAgainstTheOnset) {
  const FoamRule rule;
  EXPECT_FLOAT_EQ(excitement(0.0f, 0.0f, rule), 0.0f);
  EXPECT_FLOAT_EQ(excitement(rule.onset_speed_m_per_s, 0.0f, rule), 1.0f);
  EXPECT_FLOAT_EQ(excitement(-rule.onset_speed_m_per_s, 0.0f, rule), 1.0f);  // falling too
  EXPECT_FLOAT_EQ(excitement(0.0f, rule.onset_slope, rule), 1.0f);
  EXPECT_FLOAT_EQ(excitement(rule.onset_speed_m_per_s, rule.onset_slope, rule), 2.0f);
  EXPECT_FLOAT_EQ(excitement(2.0f * rule.onset_speed_m_per_s, 0.0f, rule), 4.0f);
}

TEST(ExcitementFoam, FoamGrowsOnlyPastTheOnset) {
  const FoamRule rule;
  EXPECT_FLOAT_EQ(foam_after(0.0f, 0.9f, 0.5f, rule), 0.0f);
  EXPECT_FLOAT_EQ(foam_after(0.0f, 1.0f, 0.5f, rule), 0.0f);
  EXPECT_NEAR(foam_after(0.0f, 2.0f, 0.1f, rule), rule.growth_per_s * 1.0f * 0.1f, 1e-6f);
  // Capped at full cover, never below none.
  EXPECT_FLOAT_EQ(foam_after(0.9f, 100.0f, 1.0f, rule), 1.0f);
  EXPECT_GE(foam_after(0.0f, 0.0f, 1.0f, rule), 0.0f);
}

TEST(ExcitementFoam, FoamDecaysPerSecondWhateverTheStep) {
  FoamRule rule;
  rule.decay_per_s = 0.8f;
  EXPECT_NEAR(foam_after(1.0f, 0.0f, 1.0f, rule), std::exp(-0.8f), 1e-6f);
  // Sixty steps of 1/60 s fade it as much as one step of 1 s.
  float foam = 1.0f;
  for (int k = 0; k < 60; ++k)
    foam = foam_after(foam, 0.0f, 1.0f / 60.0f, rule);
  EXPECT_NEAR(foam, std::exp(-0.8f), 1e-4f);
  // A faster rate fades it faster; no time, no change.
  rule.decay_per_s = 4.0f;
  EXPECT_NEAR(foam_after(0.5f, 0.0f, 0.25f, rule), 0.5f * std::exp(-1.0f), 1e-6f);
  EXPECT_FLOAT_EQ(foam_after(0.5f, 3.0f, 0.0f, rule), 0.5f);
}

}  // namespace
}  // namespace tarn::sim
