// Sleeping water surfaces (world/water_sleep.h, WaterSimulation::plan_sleep): the rule as a
// pure function of boxes, camera and time (distance, view, hysteresis, budget), and the
// simulation keeping a sleeping surface's state and waking with it. No GL.

#include <gtest/gtest.h>

#include <vector>

#include "level/framing.h"
#include "level/level_io.h"
#include "water_fixture.h"
#include "world/water_simulation.h"
#include "world/water_sleep.h"

namespace tarn::world {
namespace {

// A camera 20 m up at the origin's south, looking north (-Z) and a little down.
CameraState camera_looking_north() {
  return look_at({0.0f, 20.0f, 50.0f}, {0.0f, 0.0f, 0.0f}, 60.0f, 16.0f / 9.0f);
}

// A 10 x 10 m surface at still level 0 whose near (south) edge is `distance_m` north of the
// camera's foot.
SleepCandidate surface_ahead(float distance_m, long long cells = 100, bool awake = true) {
  const float z1 = 50.0f - distance_m;
  return {{-5.0f, z1 - 10.0f, 5.0f, z1}, 0.0f, cells, awake, 0.0};
}

SimulationSettings settings(double wake_distance_m, int max_cells_per_step = 0) {
  SimulationSettings s;
  s.wake_distance_m = wake_distance_m;
  s.max_cells_per_step = max_cells_per_step;
  return s;
}

TEST(SleepRule, NearSurfacesInViewAreAwakeFarOnesSleep) {
  // The camera is 20 m up: a surface 30 m ahead is about 31 m away (its box's top 5 m up).
  const std::vector<SleepCandidate> surfaces = {surface_ahead(30.0f), surface_ahead(500.0f)};
  const SleepDecision d = decide_sleep(surfaces, camera_looking_north(), 0.0, settings(100.0));
  EXPECT_EQ(d.awake, (std::vector<bool>{true, false}));
  EXPECT_EQ(d.awake_cells, 100);
  // Far enough for both: both awake.
  EXPECT_EQ(decide_sleep(surfaces, camera_looking_north(), 0.0, settings(1000.0)).awake,
            (std::vector<bool>{true, true}));
}

TEST(SleepRule, DistanceHasHysteresis) {
  // ~111 m away with a wake distance of 100 m: within 1.25x, so an awake surface stays awake
  // and a sleeping one stays asleep; at ~141 m the awake one sleeps too.
  const CameraState camera = camera_looking_north();
  for (const bool was_awake : {true, false}) {
    const std::vector<SleepCandidate> at_111 = {surface_ahead(110.0f, 100, was_awake)};
    EXPECT_EQ(decide_sleep(at_111, camera, 0.0, settings(100.0)).awake[0], was_awake);
  }
  const std::vector<SleepCandidate> at_141 = {surface_ahead(140.0f, 100, true)};
  EXPECT_FALSE(decide_sleep(at_141, camera, 0.0, settings(100.0)).awake[0]);
}

TEST(SleepRule, OutOfViewSleepsAfterTheGraceAndWakesWhenSeen) {
  // 30 m behind the camera (it looks north; the surface is south of it).
  SleepCandidate behind{{-5.0f, 80.0f, 5.0f, 90.0f}, 0.0f, 100, true, 0.0};
  const CameraState camera = camera_looking_north();
  SleepDecision d = decide_sleep({&behind, 1}, camera, kOutOfViewGraceS - 0.5, settings(100.0));
  EXPECT_TRUE(d.awake[0]) << "out of view for less than the grace";
  EXPECT_DOUBLE_EQ(d.last_in_view_s[0], 0.0);
  d = decide_sleep({&behind, 1}, camera, kOutOfViewGraceS + 0.5, settings(100.0));
  EXPECT_FALSE(d.awake[0]) << "out of view for longer than the grace";
  // Asleep, it does not wake while out of view, however near...
  behind.awake = false;
  EXPECT_FALSE(decide_sleep({&behind, 1}, camera, 10.0, settings(100.0)).awake[0]);
  // ...and wakes once the camera turns to it, which restarts its grace.
  const CameraState turned = look_at({0.0f, 20.0f, 50.0f}, {0.0f, 0.0f, 85.0f}, 60.0f, 1.5f);
  d = decide_sleep({&behind, 1}, turned, 10.0, settings(100.0));
  EXPECT_TRUE(d.awake[0]);
  EXPECT_DOUBLE_EQ(d.last_in_view_s[0], 10.0);
}

TEST(SleepRule, TheBudgetWakesTheNearestFirstAndAlwaysTheNearest) {
  // 500, 800 and 300 cells at 10, 20 and 30 m; 1000 cells to spend.
  const std::vector<SleepCandidate> surfaces = {
      surface_ahead(20.0f, 800), surface_ahead(10.0f, 500), surface_ahead(30.0f, 300)};
  const CameraState camera = camera_looking_north();
  SleepDecision d = decide_sleep(surfaces, camera, 0.0, settings(100.0, 1000));
  EXPECT_EQ(d.awake, (std::vector<bool>{false, true, true})) << "800 does not fit after 500";
  EXPECT_EQ(d.awake_cells, 800);
  // A budget smaller than the nearest surface still steps that one.
  d = decide_sleep(surfaces, camera, 0.0, settings(100.0, 100));
  EXPECT_EQ(d.awake, (std::vector<bool>{false, true, false}));
  // No budget: all three.
  EXPECT_EQ(decide_sleep(surfaces, camera, 0.0, settings(100.0, 0)).awake_cells, 1600);
}

const Level& twin_lakes() {
  static const Level level = [] {
    auto loaded = load_level(std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes");
    EXPECT_TRUE(loaded.ok()) << loaded.error().message();
    return loaded.ok() ? loaded->level : Level{};
  }();
  return level;
}

WaterSimulation make_water(bool gpu = false) {
  auto water = WaterSimulation::create(twin_lakes(), {2, gpu});
  EXPECT_TRUE(water.ok()) << water.error().message();
  return std::move(water).value();
}

// Looking at the whole level, and 100 km away looking off it (beyond any wake distance).
CameraState camera_on_level() {
  return frame_whole_terrain(twin_lakes().terrain, 55.0f, 16.0f / 9.0f)
      .camera(55.0f, 16.0f / 9.0f, far_plane_for(twin_lakes().terrain));
}
CameraState camera_far_away() {
  return look_at({-1.0e5f, 50.0f, 0.0f}, {-2.0e5f, 0.0f, 0.0f}, 55.0f, 16.0f / 9.0f);
}

std::vector<float> heights(const WaterSimulation& water, size_t index) {
  const auto h = water.display_heights(index);
  return {h.begin(), h.end()};
}

TEST(WaterSleep, ASleepingSurfaceKeepsItsStateAndWakesWithIt) {
  constexpr double kDtS = 1.0 / 60.0;
  WaterSimulation slept = make_water(), awake = make_water();
  const glm::vec2 point = testing::free_point(slept, 0);
  ASSERT_TRUE(slept.drop(point, 3.0f, 0.3f));
  ASSERT_TRUE(awake.drop(point, 3.0f, 0.3f));
  for (int k = 0; k < 10; ++k) {
    slept.step(kDtS);
    awake.step(kDtS);
  }
  slept.plan_sleep(camera_far_away(), 0.2);
  for (size_t k = 0; k < slept.surfaces().size(); ++k)
    EXPECT_TRUE(slept.asleep(k)) << k;
  EXPECT_EQ(slept.awake_cells(), 0);
  const std::vector<float> before = heights(slept, 0);
  ASSERT_GT(testing::max_abs(before), 1e-3f);
  const uint64_t version = slept.heights_version(0);
  for (int k = 0; k < 30; ++k)
    slept.step(kDtS);
  EXPECT_EQ(heights(slept, 0), before) << "a sleeping surface is not stepped";
  EXPECT_EQ(slept.heights_version(0), version) << "nothing to upload while it sleeps";
  // Woken, it goes on from where it stopped: bit for bit the water that never slept.
  slept.plan_sleep(camera_on_level(), 0.7);
  EXPECT_FALSE(slept.asleep(0));
  for (int k = 0; k < 10; ++k) {
    slept.step(kDtS);
    awake.step(kDtS);
  }
  EXPECT_EQ(heights(slept, 0), heights(awake, 0));
}

TEST(WaterSleep, TheGpuIsToldWhichSurfacesSleep) {
  WaterSimulation water = make_water(true);
  water.step(1.0 / 60.0);
  EXPECT_TRUE(water.take_gpu_work().asleep_surface_ids.empty()) << "awake until planned";
  water.plan_sleep(camera_far_away(), 0.0);
  water.step(1.0 / 60.0);
  const GpuWork work = water.take_gpu_work();
  EXPECT_EQ(work.asleep_surface_ids.size(), water.surfaces().size());
}

TEST(WaterSleep, StateBytesCountTheField) {
  const WaterSimulation water = make_water();
  const WaterSimulation::Surface& s = water.surfaces()[0];
  // u, v, their next step and the free mask as floats, the pinned flags as bytes.
  const size_t cells = static_cast<size_t>(s.width) * s.height;
  EXPECT_GE(water.state_bytes(0), cells * (5 * sizeof(float) + 1));
}

}  // namespace
}  // namespace tarn::world
