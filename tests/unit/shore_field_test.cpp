// compute_shore_field against a brute-force nearest wet sample (random masks, samples not
// square), and its rules: painted ground above the level is shore, each sample takes the level
// of the surface nearest to it, no water leaves every distance at kNoShoreM.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "level/shore_field.h"
#include "level_fixture.h"

namespace tarn {
namespace {

using testing::grid_level;

void paint(Level& level, int i, int j, uint16_t id) {
  level.water.mask.ids[static_cast<size_t>(j) * level.water.mask.width + i] = id;
}

TEST(ShoreField, MatchesBruteForceNearestWetSampleOnRandomMasks) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 6; ++trial) {
    Level level = grid_level(23 + trial, 17 + 2 * trial, 1.0);
    level.terrain.size_m = {3.0 * (level.terrain.heightmap.width - 1),
                            1.25 * (level.terrain.heightmap.height - 1)};  // 3 m by 1.25 m
    const int w = level.terrain.heightmap.width, h = level.terrain.heightmap.height;
    std::bernoulli_distribution wet(0.04);
    std::bernoulli_distribution second(0.5);
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        if (wet(random)) paint(level, i, j, second(random) ? 2 : 1);
    const ShoreField field = compute_shore_field(level.terrain, level.water);
    ASSERT_EQ(field.width, w);
    ASSERT_EQ(field.height, h);
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        double best = INFINITY;
        for (int q = 0; q < h; ++q)
          for (int p = 0; p < w; ++p)
            if (level.water.mask.at(p, q) != 0)
              best = std::min(best, std::hypot(3.0 * (p - i), 1.25 * (q - j)));
        if (!std::isfinite(best)) {
          EXPECT_EQ(field.distance_at(i, j), kNoShoreM);
          continue;
        }
        ASSERT_NEAR(field.distance_at(i, j), best, 1e-4) << "sample " << i << ", " << j;
        // The level is that of a wet sample at the nearest distance (ties may pick either).
        bool level_of_a_nearest = false;
        for (int q = 0; q < h; ++q)
          for (int p = 0; p < w; ++p) {
            const uint16_t id = level.water.mask.at(p, q);
            if (id != 0 && std::abs(std::hypot(3.0 * (p - i), 1.25 * (q - j)) - best) < 1e-4 &&
                field.level_at(i, j) == static_cast<float>(level.water.find(id)->level_m))
              level_of_a_nearest = true;
          }
        EXPECT_TRUE(level_of_a_nearest) << "sample " << i << ", " << j;
      }
    }
  }
}

TEST(ShoreField, EachSampleTakesTheNearestSurfacesLevel) {
  Level level = grid_level(21, 5, 1.0);  // 1 m samples, ground at 0 m
  for (int j = 0; j < 5; ++j) {
    paint(level, 0, j, 1);   // A, 10 m, along x = 0
    paint(level, 20, j, 2);  // B, 20 m, along x = 20
  }
  const ShoreField field = compute_shore_field(level.terrain, level.water);
  EXPECT_EQ(field.distance_at(0, 2), 0.0f);
  EXPECT_EQ(field.level_at(0, 2), 10.0f);
  EXPECT_FLOAT_EQ(field.distance_at(6, 2), 6.0f);
  EXPECT_EQ(field.level_at(6, 2), 10.0f);
  EXPECT_FLOAT_EQ(field.distance_at(14, 2), 6.0f);
  EXPECT_EQ(field.level_at(14, 2), 20.0f);
}

TEST(ShoreField, PaintedGroundAboveTheLevelIsShore) {
  Level level = grid_level(9, 3, 1.0);
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 3; ++j)
      paint(level, i, j, 1);  // all painted with A (10 m)
  // Ground rising through A's plane from sample 5 on: 20 m of 0..100 m.
  for (int j = 0; j < 3; ++j)
    for (int i = 5; i < 9; ++i)
      level.terrain.heightmap.values[static_cast<size_t>(j) * 9 + i] = 0.2f;
  const ShoreField field = compute_shore_field(level.terrain, level.water);
  EXPECT_EQ(field.distance_at(4, 1), 0.0f);
  EXPECT_FLOAT_EQ(field.distance_at(5, 1), 1.0f);
  EXPECT_FLOAT_EQ(field.distance_at(8, 1), 4.0f);
}

TEST(ShoreField, WithoutWaterEverySampleIsFarFromAnyShore) {
  const Level level = grid_level(6, 4, 2.0);
  const ShoreField field = compute_shore_field(level.terrain, level.water);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(field.distance_at(i, j), kNoShoreM);
      EXPECT_LT(field.level_at(i, j), -1.0e8f);
    }
}

}  // namespace
}  // namespace tarn
