// Picking (world/picking.h): rays through pixels, their first hit on the terrain, on painted
// water (hidden behind higher ground), and where something put down lands.

#include <gtest/gtest.h>

#include "level_fixture.h"
#include "world/picking.h"

namespace tarn::world {
namespace {

using tarn::testing::grid_level;

TEST(Picking, StraightDownThroughTheCentreHitsTheTerrainBelow) {
  const Level level = grid_level(101, 101, 1.0, 0.125f);  // flat at 12.5 m
  const CameraState camera = look_at({50.0f, 100.0f, 50.0f}, {50.0f, 0.0f, 50.0f}, 55.0f, 1.0f);
  const Ray ray = ray_through_pixel(camera, {200.0, 200.0}, {400.0, 400.0});
  EXPECT_NEAR(ray.direction.y, -1.0, 1e-6);
  const auto hit = pick_terrain(level.terrain, ray);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->point_m.x, 50.0, 1e-3);
  EXPECT_NEAR(hit->point_m.y, 12.5, 1e-3);
  EXPECT_NEAR(hit->point_m.z, 50.0, 1e-3);
}

TEST(Picking, HitOnASlopeLiesOnTheTerrainAndProjectsBackToThePixel) {
  Level level = grid_level(65, 65, 2.0);
  level.terrain.heightmap.format = SampleFormat::kFloat;  // values below 0 are allowed
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i)
      level.terrain.heightmap.values[static_cast<size_t>(j) * 65 + i] =
          0.3f * static_cast<float>(i) / 64.0f + 0.1f * std::sin(static_cast<float>(j) * 0.3f);
  const CameraState camera = look_at({-40.0f, 90.0f, 150.0f}, {70.0f, 10.0f, 60.0f}, 55.0f, 1.5f);
  const glm::dvec2 viewport{900.0, 600.0};
  for (const glm::dvec2 pixel :
       {glm::dvec2{450.0, 300.0}, glm::dvec2{300.5, 400.5}, glm::dvec2{600.0, 250.0}}) {
    const auto hit = pick_terrain(level.terrain, ray_through_pixel(camera, pixel, viewport));
    ASSERT_TRUE(hit.has_value()) << pixel.x << ", " << pixel.y;
    EXPECT_NEAR(hit->point_m.y, level.terrain.height_at_m(hit->point_m.x, hit->point_m.z), 1e-3);
    const glm::dvec4 clip = glm::dmat4(camera.view_projection()) * glm::dvec4(hit->point_m, 1.0);
    const double px = (clip.x / clip.w + 1.0) * 0.5 * viewport.x;
    const double py = (1.0 - clip.y / clip.w) * 0.5 * viewport.y;
    EXPECT_NEAR(px, pixel.x, 0.01);
    EXPECT_NEAR(py, pixel.y, 0.01);
  }
}

TEST(Picking, RaysThatMissTheTerrainHitNothing) {
  const Level level = grid_level(33, 33, 1.0, 0.125f);
  EXPECT_FALSE(pick_terrain(level.terrain, Ray{{16.0, 50.0, 16.0}, {0.0, 1.0, 0.0}}));
  EXPECT_FALSE(pick_terrain(level.terrain, Ray{{100.0, 50.0, 16.0}, {0.0, -1.0, 0.0}}));
  EXPECT_FALSE(pick_terrain(level.terrain, Ray{{-10.0, 50.0, 16.0}, {-1.0, 0.0, 0.0}}));
}

TEST(Picking, WaterIsPickedWherePaintedAndHiddenBehindHigherTerrain) {
  Level level = grid_level(41, 41, 1.0, 0.05f);  // flat at 5 m; A at 10 m, B at 20 m
  for (int j = 10; j <= 20; ++j)
    for (int i = 10; i <= 20; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 41 + i] = 1;
  const Ray down_on_a{{15.0, 50.0, 15.0}, {0.0, -1.0, 0.0}};
  const auto hit = pick_water(level, down_on_a);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->surface_id, 1);
  EXPECT_NEAR(hit->point_m.y, 10.0, 1e-9);
  EXPECT_NEAR(hit->distance_m, 40.0, 1e-9);
  EXPECT_FALSE(pick_water(level, Ray{{30.0, 50.0, 30.0}, {0.0, -1.0, 0.0}}));  // dry there
  // Raise the terrain above the water: the shore hides it.
  for (float& v : level.terrain.heightmap.values)
    v = 0.15f;
  EXPECT_FALSE(pick_water(level, down_on_a));
}

TEST(Picking, PlacementLandsOnWaterFirstElseOnTheGround) {
  Level level = grid_level(41, 41, 1.0, 0.05f);  // flat at 5 m; surface 1 at 10 m
  for (int j = 10; j <= 20; ++j)
    for (int i = 10; i <= 20; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 41 + i] = 1;
  const auto on_water = pick_placement(level, Ray{{15.0, 50.0, 15.0}, {0.0, -1.0, 0.0}});
  ASSERT_TRUE(on_water.has_value());
  EXPECT_TRUE(on_water->on_water);
  EXPECT_NEAR(on_water->point_m.y, 10.0, 1e-9);
  const auto on_ground = pick_placement(level, Ray{{30.0, 50.0, 30.0}, {0.0, -1.0, 0.0}});
  ASSERT_TRUE(on_ground.has_value());
  EXPECT_FALSE(on_ground->on_water);
  EXPECT_NEAR(on_ground->point_m.y, 5.0, 1e-3);
  EXPECT_FALSE(pick_placement(level, Ray{{30.0, 50.0, 30.0}, {0.0, 1.0, 0.0}}));
}

}  // namespace
}  // namespace tarn::world
