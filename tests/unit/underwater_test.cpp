// The view from under a surface as pure rules: which surface's water holds the eye, the fog's
// transmittance, Snell's window, the scheduler capturing nothing while the eye is in water,
// and the trace saying so.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/camera.h"
#include "level/underwater.h"
#include "level_fixture.h"
#include "reflect/level_surfaces.h"
#include "reflect/reflection_scheduler.h"
#include "reflect/trace.h"

namespace tarn {
namespace {

// 21 x 21 samples 1 m apart, the ground at 5 m; surface A (level 10 m) painted over
// x, z in [5, 15], B (level 20 m) nowhere.
Level basin_level() {
  Level level = testing::grid_level(21, 21, 1.0, 0.05f);
  for (int j = 5; j <= 15; ++j) {
    for (int i = 5; i <= 15; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 21 + i] = 1;
  }
  return level;
}

TEST(Underwater, EyeBelowTheLevelInsideThePaintedWaterIsHeldByThatSurface) {
  const Level level = basin_level();
  EXPECT_EQ(surface_holding_eye(level, {10.0, 8.0, 10.0}), 1);
  EXPECT_EQ(surface_holding_eye(level, {5.2, 5.5, 14.8}), 1);  // just over the bed, at the edge
}

TEST(Underwater, EyeAboveTheLevelOutsideTheWaterOrUnderTheGroundIsHeldByNone) {
  const Level level = basin_level();
  EXPECT_FALSE(surface_holding_eye(level, {10.0, 10.5, 10.0}).has_value());  // in the air
  EXPECT_FALSE(surface_holding_eye(level, {2.0, 8.0, 10.0}).has_value());    // beside the water
  EXPECT_FALSE(surface_holding_eye(level, {10.0, 4.0, 10.0}).has_value());   // under the ground
  EXPECT_FALSE(surface_holding_eye(level, {-3.0, 8.0, 10.0}).has_value());   // off the terrain
  EXPECT_FALSE(surface_holding_eye(level, {10.0, NAN, 10.0}).has_value());
}

TEST(Underwater, TransmittanceIsExpOfMinusDensityTimesDistance) {
  EXPECT_DOUBLE_EQ(underwater_transmittance(0.35, 0.0), 1.0);
  EXPECT_NEAR(underwater_transmittance(0.35, 4.0), std::exp(-1.4), 1e-15);
  EXPECT_NEAR(underwater_transmittance(0.1, 10.0), 1.0 / std::exp(1.0), 1e-15);
}

TEST(Underwater, SnellsWindowEndsAtTheCriticalAngle) {
  EXPECT_NEAR(critical_angle_rad() * 180.0 / M_PI, 48.61, 0.01);
  const glm::dvec3 up(0, 1, 0);
  const auto at_deg = [](double deg) {
    const double a = deg * M_PI / 180.0;
    return glm::dvec3(std::sin(a), std::cos(a), 0.0);
  };
  EXPECT_TRUE(inside_snell_window(at_deg(0.0), up));
  EXPECT_TRUE(inside_snell_window(at_deg(48.5), up));
  EXPECT_FALSE(inside_snell_window(at_deg(48.7), up));
  EXPECT_FALSE(inside_snell_window(at_deg(80.0), up));
  EXPECT_FALSE(inside_snell_window({0, 0, 0}, up));
}

// Two ponds: the upper (id 1, level 10 m) the eye dives into, a lower one (id 2, level 2 m)
// ahead of it, in view from both eyes.
std::vector<reflect::ReflectiveSurface> two_ponds() {
  reflect::ReflectiveSurface upper, lower;
  upper.id = 1;
  upper.plane = {0, 1, 0, -10};
  upper.bounds_min_m = {-10, 10, -10};
  upper.bounds_max_m = {10, 10, 10};
  lower.id = 2;
  lower.plane = {0, 1, 0, -2};
  lower.bounds_min_m = {-10, 2, -60};
  lower.bounds_max_m = {10, 2, -40};
  return {upper, lower};
}

reflect::ScheduleOptions every_frame() {
  reflect::ScheduleOptions o;
  o.policy = SchedulePolicy::kEveryFrame;
  return o;
}

TEST(UnderwaterSchedule, AnEyeInASurfacesWaterCapturesNothing) {
  reflect::ReflectionScheduler scheduler;
  std::vector<reflect::ReflectiveSurface> ponds = two_ponds();
  // Just under the upper pond's surface looking ahead and down at the lower pond.
  const CameraState under = look_at({0, 9.5f, 5}, {0, 2, -50}, 55.0f, 16.0f / 9.0f);
  ponds[0].holds_eye = true;
  const reflect::CapturePlan plan = scheduler.plan(under, ponds, every_frame(), 0.0);
  EXPECT_TRUE(plan.captured_groups.empty());
  EXPECT_FALSE(plan.surfaces[0].visible);
  EXPECT_FALSE(plan.surfaces[1].visible);
  EXPECT_TRUE(plan.surfaces[0].holds_eye);
  // The same eye told it is in the air would capture the lower pond: it lies in view below.
  ponds[0].holds_eye = false;
  reflect::ReflectionScheduler in_air;
  const reflect::CapturePlan air = in_air.plan(under, ponds, every_frame(), 0.0);
  EXPECT_EQ(air.captured_groups, std::vector<int>{2});
}

TEST(UnderwaterSchedule, SurfacingCapturesTheSurfaceAtOnce) {
  reflect::ReflectionScheduler scheduler;
  std::vector<reflect::ReflectiveSurface> ponds = two_ponds();
  const CameraState under = look_at({0, 9.5f, 5}, {0, 9.5f, -5}, 55.0f, 16.0f / 9.0f);
  const CameraState above = look_at({0, 11.0f, 5}, {0, 10.0f, -5}, 55.0f, 16.0f / 9.0f);
  ponds[0].holds_eye = true;
  for (int frame = 0; frame < 10; ++frame)
    EXPECT_TRUE(scheduler.plan(under, ponds, every_frame(), frame / 60.0).captured_groups.empty());
  ponds[0].holds_eye = false;
  const reflect::CapturePlan plan = scheduler.plan(above, ponds, every_frame(), 10 / 60.0);
  EXPECT_NE(std::find(plan.captured_groups.begin(), plan.captured_groups.end(), 1),
            plan.captured_groups.end());
}

TEST(UnderwaterSchedule, MarkingFollowsTheLevelsRule) {
  const Level level = basin_level();
  std::vector<reflect::ReflectiveSurface> surfaces = reflect::reflective_surfaces(level);
  ASSERT_EQ(surfaces.size(), 1u);
  reflect::mark_surface_holding_eye(surfaces, level, {10.0, 8.0, 10.0});
  EXPECT_TRUE(surfaces[0].holds_eye);
  reflect::mark_surface_holding_eye(surfaces, level, {10.0, 12.0, 10.0});
  EXPECT_FALSE(surfaces[0].holds_eye);
}

TEST(UnderwaterSchedule, TheTraceSaysUnderwaterOnlyForTheSurfaceHoldingTheEye) {
  reflect::ReflectionScheduler scheduler;
  std::vector<reflect::ReflectiveSurface> ponds = two_ponds();
  ponds[0].holds_eye = true;
  const CameraState under = look_at({0, 9.5f, 5}, {0, 2, -50}, 55.0f, 16.0f / 9.0f);
  const auto line = nlohmann::json::parse(
      reflect::trace_line(0, 0.0, scheduler.plan(under, ponds, every_frame(), 0.0)));
  EXPECT_EQ(line["surfaces"][0]["underwater"], true);
  EXPECT_FALSE(line["surfaces"][1].contains("underwater"));
  // In the air the key is left out, so traces of levels where the eye never dives keep their
  // bytes.
  ponds[0].holds_eye = false;
  reflect::ReflectionScheduler in_air;
  const std::string air =
      reflect::trace_line(0, 0.0, in_air.plan(under, ponds, every_frame(), 0.0));
  EXPECT_EQ(air.find("underwater"), std::string::npos);
}

}  // namespace
}  // namespace tarn
