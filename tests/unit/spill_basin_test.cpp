// find_spill_basin on terrains whose passes are known exactly: a bowl with a notch in its rim,
// two basins joined by a saddle, a bowl cut by the terrain's edge; against the analytic pass
// height (within 1 cm) and the analytic set of filled samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <functional>
#include <random>
#include <set>

#include "level/spill_basin.h"

namespace tarn {
namespace {

constexpr int kSide = 65;  // samples per side; sample (i, j) at (i, j) metres

// A kSide² terrain of 64 x 64 m whose sample (i, j) is `height_m(i, j)` metres (float samples
// hold world heights directly with height_m = {0, 1}), and a dry mask.
struct TestGround {
  Terrain terrain;
  WaterMask mask;
};

TestGround make_ground(const std::function<double(int, int)>& height_m) {
  TestGround ground;
  ground.terrain.size_m = {kSide - 1.0, kSide - 1.0};
  ground.terrain.height_m = {0.0, 1.0};
  Heightmap& map = ground.terrain.heightmap;
  map.width = map.height = kSide;
  map.format = SampleFormat::kFloat;
  map.values.resize(static_cast<size_t>(kSide) * kSide);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      map.values[static_cast<size_t>(j) * kSide + i] = static_cast<float>(height_m(i, j));
  ground.mask.width = ground.mask.height = kSide;
  ground.mask.ids.assign(map.values.size(), 0);
  return ground;
}

std::set<uint32_t> samples_where(const std::function<bool(int, int)>& inside) {
  std::set<uint32_t> samples;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i)
      if (inside(i, j)) samples.insert(static_cast<uint32_t>(j * kSide + i));
  return samples;
}

std::set<uint32_t> as_set(const SpillBasin& basin) {
  return {basin.samples.begin(), basin.samples.end()};
}

double radius(int i, int j, double ci, double cj) {
  return std::hypot(i - ci, j - cj);
}

// A cone (0.5 m per metre from the centre) inside a rim 25 m high from r = 20 to 24, a plain at
// 5 m beyond; a notch cut through the rim along +x, three samples wide, its bottom at 12.345 m.
constexpr double kNotchM = 12.345;
bool in_notch(int i, int j) {
  return i > 32 && std::abs(j - 32) <= 1;
}
double notched_bowl(int i, int j) {
  const double r = radius(i, j, 32, 32);
  if (r < 20) return 0.5 * r;
  if (r <= 24) return in_notch(i, j) ? kNotchM : 25.0;
  return 5.0;
}

TEST(SpillBasin, ABowlFillsToTheBottomOfTheNotchInItsRim) {
  const TestGround ground = make_ground(notched_bowl);
  const auto basin = find_spill_basin(ground.terrain, ground.mask, {30.0, 33.0});
  ASSERT_TRUE(basin);
  EXPECT_NEAR(basin->spill_level_m, kNotchM, 0.01);
  EXPECT_FALSE(basin->spills_off_edge);
  EXPECT_TRUE(in_notch(basin->spill_sample.x, basin->spill_sample.y));
  // Every sample inside the rim is below the notch; nothing of the rim or the plain is filled.
  EXPECT_EQ(as_set(*basin), samples_where([](int i, int j) { return radius(i, j, 32, 32) < 20; }));
}

TEST(SpillBasin, TwoBasinsJoinedByASaddleFillEachToTheSaddleAndNoFurther) {
  // Along x: basin A (bottom 2 m at x = 16), a saddle at x = 32 whose top is 9.25 m, basin B
  // (bottom 4 m at x = 48); walls 30 m high along every edge band.
  constexpr double kSaddleM = 9.25;
  auto profile = [](int i) {
    if (i <= 32) return i <= 16 ? 2.0 + (16 - i) * 1.0 : 2.0 + (i - 16) * (kSaddleM - 2.0) / 16;
    return i >= 48 ? 4.0 + (i - 48) * 1.0 : 4.0 + (48 - i) * (kSaddleM - 4.0) / 16;
  };
  auto ground_height = [&](int i, int j) {
    if (i < 2 || j < 2 || i > kSide - 3 || j > kSide - 3) return 30.0;
    return profile(i);
  };
  const TestGround ground = make_ground(ground_height);
  for (const double seed_x : {12.0, 50.0}) {
    SCOPED_TRACE(seed_x);
    const auto basin = find_spill_basin(ground.terrain, ground.mask, {seed_x, 30.0});
    ASSERT_TRUE(basin);
    EXPECT_NEAR(basin->spill_level_m, kSaddleM, 0.01);
    EXPECT_EQ(basin->spill_sample.x, 32);
    const bool in_a = seed_x < 32;
    EXPECT_EQ(as_set(*basin), samples_where([&](int i, int j) {
                return ground_height(i, j) < kSaddleM && (i < 32) == in_a;
              }));
  }
  // From the saddle itself both basins fill together, to the 30 m walls, over the edge.
  const auto both = find_spill_basin(ground.terrain, ground.mask, {32.0, 30.0});
  ASSERT_TRUE(both);
  EXPECT_NEAR(both->spill_level_m, 30.0, 0.01);
  EXPECT_TRUE(both->spills_off_edge);
  EXPECT_EQ(as_set(*both), samples_where([&](int i, int j) { return ground_height(i, j) < 30.0; }));
}

TEST(SpillBasin, ABowlCutByTheTerrainsEdgeFillsOnlyToTheEdgeSample) {
  // A cone centred 10 m from the x = 0 edge: its lowest way out is over the edge at 5 m.
  auto cone = [](int i, int j) { return 0.5 * radius(i, j, 10, 32); };
  const TestGround ground = make_ground(cone);
  const auto basin = find_spill_basin(ground.terrain, ground.mask, {11.0, 31.0});
  ASSERT_TRUE(basin);
  EXPECT_NEAR(basin->spill_level_m, 5.0, 0.01);
  EXPECT_TRUE(basin->spills_off_edge);
  EXPECT_EQ(basin->spill_sample, glm::ivec2(0, 32));
  EXPECT_EQ(as_set(*basin), samples_where([&](int i, int j) { return cone(i, j) < 5.0; }));

  // On the slope above the brim no water can stand: the seed drains over the edge.
  const auto from_above = find_spill_basin(ground.terrain, ground.mask, {10.0, 47.0});
  ASSERT_TRUE(from_above);
  EXPECT_TRUE(from_above->empty());
  EXPECT_TRUE(from_above->spills_off_edge);
}

TEST(SpillBasin, TheSmallPitsOfARoughFlankAreFilledWithTheHollowNotAlone) {
  // The notched bowl with a gentler cone (0.2 m per metre) whose flank has a pit 0.4 m deep
  // every 4 samples (closed pits: deeper than the slope between neighbours). The water rising
  // from the floor meets a pit's rim first; the bowl still fills to the notch.
  auto rough = [](int i, int j) {
    const double r = std::hypot(i - 32.0, j - 32.0);
    if (r >= 20) return notched_bowl(i, j);
    const bool pit = i % 4 == 0 && j % 4 == 0 && r > 3 && r < 18;
    return 0.2 * r - (pit ? 0.4 : 0.0);
  };
  const TestGround ground = make_ground(rough);
  for (const glm::dvec2 seed : {glm::dvec2{33.0, 31.0}, glm::dvec2{36.0, 36.0}}) {
    const auto basin = find_spill_basin(ground.terrain, ground.mask, seed);
    ASSERT_TRUE(basin);
    EXPECT_NEAR(basin->spill_level_m, kNotchM, 0.01);
    EXPECT_EQ(as_set(*basin),
              samples_where([](int i, int j) { return std::hypot(i - 32.0, j - 32.0) < 20; }));
  }
  // Deeper than the tolerance, a pit on the flank is a basin of its own: the water spills in.
  SpillOptions strict;
  strict.pit_depth_tolerance_m = 0.1;
  const auto stopped = find_spill_basin(ground.terrain, ground.mask, {33.0, 31.0}, strict);
  ASSERT_TRUE(stopped);
  EXPECT_LT(stopped->spill_level_m, 2.0);
}

TEST(SpillBasin, APointOnASlopeDownToTheEdgeOrOnAPlainIsNoHollow) {
  const TestGround slope = make_ground([](int i, int j) { return 0.3 * i + 0.1 * j; });
  const auto on_slope = find_spill_basin(slope.terrain, slope.mask, {30.0, 30.0});
  ASSERT_TRUE(on_slope);
  EXPECT_TRUE(on_slope->empty());
  EXPECT_TRUE(on_slope->spills_off_edge);

  const TestGround plain = make_ground([](int, int) { return 7.0; });
  const auto on_plain = find_spill_basin(plain.terrain, plain.mask, {30.0, 30.0});
  ASSERT_TRUE(on_plain);
  EXPECT_TRUE(on_plain->empty());
}

TEST(SpillBasin, AnotherSurfaceIsAWallUnlessTheFillMayRunIntoIt) {
  TestGround ground = make_ground(notched_bowl);
  // Another lake (id 7) fills the notch: the bowl can now only rise to its 25 m rim.
  for (const uint32_t index : samples_where(in_notch))
    ground.mask.ids[index] = 7;
  const auto walled = find_spill_basin(ground.terrain, ground.mask, {30.0, 33.0});
  ASSERT_TRUE(walled);
  EXPECT_NEAR(walled->spill_level_m, 25.0, 0.01);
  for (const uint32_t index : walled->samples)
    EXPECT_NE(ground.mask.ids[index], 7);

  SpillOptions run_into_others;
  run_into_others.other_surfaces_are_walls = false;
  const auto open = find_spill_basin(ground.terrain, ground.mask, {30.0, 33.0}, run_into_others);
  ASSERT_TRUE(open);
  EXPECT_NEAR(open->spill_level_m, kNotchM, 0.01);

  // Growing surface 7 itself: its samples are open water.
  SpillOptions grow_seven;
  grow_seven.own_id = 7;
  const auto grown = find_spill_basin(ground.terrain, ground.mask, {30.0, 33.0}, grow_seven);
  ASSERT_TRUE(grown);
  EXPECT_NEAR(grown->spill_level_m, kNotchM, 0.01);
}

TEST(SpillBasin, NoBasinOffTheTerrainOrOnAnotherSurface) {
  TestGround ground = make_ground(notched_bowl);
  EXPECT_FALSE(find_spill_basin(ground.terrain, ground.mask, {-1.0, 10.0}));
  EXPECT_FALSE(find_spill_basin(ground.terrain, ground.mask, {10.0, std::nan("")}));
  ground.mask.ids[32 * kSide + 32] = 3;
  EXPECT_FALSE(find_spill_basin(ground.terrain, ground.mask, {32.0, 32.0}));
}

// A rough random terrain of side x side samples, 1 m apart: a few hollows and mounds under
// noise, on a 16-bit map (many equal heights, so ties decide) or a float one (world heights
// directly), with two other surfaces' patches as walls.
TestGround random_ground(std::mt19937& random, int side, SampleFormat format) {
  TestGround ground;
  ground.terrain.size_m = {side - 1.0, side - 1.0};
  ground.terrain.height_m =
      format == SampleFormat::kFloat ? glm::dvec2{0.0, 1.0} : glm::dvec2{-3.0, 37.0};
  Heightmap& map = ground.terrain.heightmap;
  map.width = map.height = side;
  map.format = format;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Bump {
    double x, z, radius, height_m;
  };
  std::vector<Bump> bumps;
  for (int k = 0; k < 12; ++k)
    bumps.push_back({unit(random) * side, unit(random) * side, 5.0 + unit(random) * side / 3,
                     (unit(random) - 0.6) * 20.0});
  const double noise_m = unit(random) * 0.8;
  map.values.resize(static_cast<size_t>(side) * side);
  for (int j = 0; j < side; ++j) {
    for (int i = 0; i < side; ++i) {
      double height_m = 15.0 + noise_m * unit(random);
      for (const Bump& b : bumps) {
        const double r = std::hypot(i - b.x, j - b.z) / b.radius;
        if (r < 1.0) height_m += b.height_m * 0.5 * (1.0 + std::cos(std::numbers::pi * r));
      }
      float& value = map.values[static_cast<size_t>(j) * side + i];
      if (format == SampleFormat::kFloat) {
        value = static_cast<float>(height_m);
      } else {
        const double unit_value = std::clamp((height_m + 3.0) / 40.0, 0.0, 1.0);
        value = static_cast<float>(std::round(unit_value * 65535.0) / 65535.0);
      }
    }
  }
  ground.mask.width = ground.mask.height = side;
  ground.mask.ids.assign(map.values.size(), 0);
  for (const uint16_t id : {uint16_t{4}, uint16_t{9}}) {
    const int i0 = static_cast<int>(unit(random) * (side - 12));
    const int j0 = static_cast<int>(unit(random) * (side - 12));
    for (int j = j0; j < j0 + 10; ++j)
      for (int i = i0; i < i0 + 10; ++i)
        ground.mask.ids[static_cast<size_t>(j) * side + i] = id;
  }
  return ground;
}

TEST(SpillBasin, TheBucketedQueueFloodsExactlyAsTheBinaryHeap) {
  std::mt19937 random(1515);
  int filled_basins = 0;
  for (int terrain = 0; terrain < 16; ++terrain) {
    const SampleFormat format = terrain % 2 == 0 ? SampleFormat::kUint16 : SampleFormat::kFloat;
    constexpr int kRandomSide = 97;
    const TestGround ground = random_ground(random, kRandomSide, format);
    std::uniform_real_distribution<double> coordinate(0.0, kRandomSide - 1.0);
    for (int seed = 0; seed < 24; ++seed) {
      const glm::dvec2 point{coordinate(random), coordinate(random)};
      SpillOptions buckets;
      buckets.own_id = seed % 3 == 0 ? 4 : 0;
      buckets.other_surfaces_are_walls = seed % 5 != 0;
      buckets.pit_depth_tolerance_m = seed % 2 == 0 ? 0.5 : 0.05;
      SpillOptions heap = buckets;
      buckets.frontier = SpillFrontier::kBuckets;
      heap.frontier = SpillFrontier::kBinaryHeap;
      SCOPED_TRACE(testing::Message() << "terrain " << terrain << ", seed " << seed << " at ("
                                      << point.x << ", " << point.y << ")");
      const auto from_buckets = find_spill_basin(ground.terrain, ground.mask, point, buckets);
      const auto from_heap = find_spill_basin(ground.terrain, ground.mask, point, heap);
      ASSERT_EQ(from_buckets.has_value(), from_heap.has_value());
      if (!from_heap) continue;
      EXPECT_NEAR(from_buckets->spill_level_m, from_heap->spill_level_m, 0.01);
      EXPECT_EQ(from_buckets->spill_level_m, from_heap->spill_level_m);
      EXPECT_EQ(from_buckets->spill_sample, from_heap->spill_sample);
      EXPECT_EQ(from_buckets->spills_off_edge, from_heap->spills_off_edge);
      EXPECT_EQ(from_buckets->samples, from_heap->samples);  // the same samples, in order
      if (!from_heap->empty()) ++filled_basins;
    }
  }
  EXPECT_GT(filled_basins, 100) << "the random terrains should hold hollows";
}

}  // namespace
}  // namespace tarn
