// Occlusion: the CPU estimate of each surface's visible water pixels from the heightmap, and
// the scheduler's use of visible_px (0 = hidden, never captured; the area term; the re-test for
// late measurements).

#include <gtest/gtest.h>

#include "level_fixture.h"
#include "reflect/level_surfaces.h"
#include "reflect/occlusion.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::reflect {
namespace {

constexpr glm::ivec2 kViewPx{640, 360};

// 65 x 65 samples 2 m apart, flat at 0 m: pond A (id 1, 10 m) far out at x 80..100, z 20..40;
// pond B (id 2, 20 m) near at x 80..100, z 92..104; with `ridge`, a 50 m wall at z = 60 between.
Level ridge_level(bool ridge) {
  Level level = testing::grid_level(65, 65, 2.0);
  WaterMask& mask = level.water.mask;
  auto paint = [&](int id, int i0, int i1, int j0, int j1) {
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i)
        mask.ids[static_cast<size_t>(j) * mask.width + i] = static_cast<uint16_t>(id);
    }
  };
  paint(1, 40, 50, 10, 20);
  paint(2, 40, 50, 46, 52);
  if (ridge) {
    for (int i = 0; i < 65; ++i)
      level.terrain.heightmap.values[static_cast<size_t>(30) * 65 + i] = 0.5f;
  }
  return level;
}

// From z = 124 m, 25 m up, looking at pond A across the ridge line.
CameraState towards_a() {
  return look_at({90.0f, 25.0f, 124.0f}, {90.0f, 10.0f, 30.0f}, 55.0f, 16.0f / 9.0f);
}

TEST(Occlusion, ARidgeHidesThePondBehindIt) {
  const Level open = ridge_level(false), walled = ridge_level(true);
  const std::vector<ReflectiveSurface> surfaces = reflective_surfaces(open);
  ASSERT_EQ(surfaces.size(), 2u);
  const std::vector<double> seen =
      OcclusionEstimate(open, surfaces).visible_px(towards_a(), kViewPx);
  const std::vector<double> hidden =
      OcclusionEstimate(walled, surfaces).visible_px(towards_a(), kViewPx);
  EXPECT_GT(seen[0], 100.0);
  EXPECT_EQ(hidden[0], 0.0);
  // B lies on the camera's side of the ridge: seen either way, as many pixels.
  EXPECT_GT(hidden[1], 0.0);
  EXPECT_EQ(hidden[1], seen[1]);
}

TEST(Occlusion, PixelsFollowTheProjectedArea) {
  const Level open = ridge_level(false);
  const std::vector<ReflectiveSurface> surfaces = reflective_surfaces(open);
  const OcclusionEstimate estimate(open, surfaces);
  const std::vector<double> px = estimate.visible_px(towards_a(), kViewPx);
  const Box a{surfaces[0].bounds_min_m, surfaces[0].bounds_max_m};
  const double box_px = screen_fraction(towards_a().view_projection(), a) * kViewPx.x * kViewPx.y;
  EXPECT_LE(px[0], box_px);
  EXPECT_GT(px[0], 0.5 * box_px);  // the pond fills its bounds, all of it in view
  // Twice the pixels, twice the count.
  const std::vector<double> px2 = estimate.visible_px(towards_a(), 2 * kViewPx);
  EXPECT_NEAR(px2[0], 4.0 * px[0], 1e-6 * px2[0]);
}

TEST(Occlusion, OffScreenOrSeenFromBelowIsZero) {
  const Level open = ridge_level(false);
  const std::vector<ReflectiveSurface> surfaces = reflective_surfaces(open);
  const OcclusionEstimate estimate(open, surfaces);
  const CameraState away = look_at({90.0f, 25.0f, 124.0f}, {90.0f, 25.0f, 300.0f}, 55.0f, 1.78f);
  EXPECT_EQ(estimate.visible_px(away, kViewPx), (std::vector<double>{0.0, 0.0}));
  // From 15 m, B's plane (20 m) is above the eye.
  const CameraState low = look_at({90.0f, 15.0f, 124.0f}, {90.0f, 10.0f, 90.0f}, 55.0f, 1.78f);
  EXPECT_EQ(estimate.visible_px(low, kViewPx)[1], 0.0);
}

TEST(Occlusion, TerrainHidesASegmentThatPassesUnderIt) {
  const Level walled = ridge_level(true);
  const OcclusionEstimate estimate(walled, reflective_surfaces(walled));
  EXPECT_TRUE(estimate.terrain_hides({90, 25, 124}, {90, 10, 30}));
  EXPECT_FALSE(estimate.terrain_hides({90, 200, 124}, {90, 10, 30}));  // over the wall
  EXPECT_FALSE(estimate.terrain_hides({90, 25, 124}, {90, 10, 70}));   // stops before it
}

// --- The scheduler's use of visible_px ----------------------------------------------------------

ReflectiveSurface pond(int id, float level_m, float x_m, float z_m, std::optional<double> px) {
  ReflectiveSurface s;
  s.id = id;
  s.plane = {0.0f, 1.0f, 0.0f, -level_m};
  s.bounds_min_m = {x_m - 5.0f, level_m, z_m - 5.0f};
  s.bounds_max_m = {x_m + 5.0f, level_m, z_m + 5.0f};
  s.visible_px = px;
  return s;
}

CameraState ahead() {
  return look_at({0.0f, 20.0f, 10.0f}, {0.0f, 0.0f, -60.0f}, 55.0f, 16.0f / 9.0f);
}

ScheduleOptions every_frame() {
  ScheduleOptions o;
  o.policy = SchedulePolicy::kEveryFrame;
  return o;
}

TEST(OcclusionSchedule, ZeroVisiblePixelsIsHiddenAndNeverCaptured) {
  ReflectionScheduler scheduler;
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, -10, -40, 0.0),
                                                   pond(2, 1.0f, 10, -40, 500.0),
                                                   pond(3, 1.5f, 0, -60, std::nullopt)};
  for (int frame = 0; frame < 5; ++frame) {
    const CapturePlan plan = scheduler.plan(ahead(), surfaces, every_frame(), frame / 60.0);
    EXPECT_FALSE(plan.groups[0].visible);
    EXPECT_TRUE(plan.groups[1].visible);
    EXPECT_TRUE(plan.groups[2].visible);  // not measured: by its bounds
    EXPECT_EQ(plan.captured_groups, (std::vector<int>{2, 3}));
    EXPECT_EQ(plan.surfaces[0].visible_px, 0.0);
  }
}

TEST(OcclusionSchedule, VisiblePixelsAreTheAreaTerm) {
  // Two ponds alike but for what is seen of them: the one with fewer visible pixels grades lower.
  ReflectionScheduler scheduler;
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, -10, -40, 100.0),
                                                   pond(2, 1.0f, 10, -40, 1600.0)};
  const CapturePlan plan = scheduler.plan(ahead(), surfaces, every_frame(), 0.0);
  ASSERT_GT(plan.groups[1].grade, 0.0);
  // Relative area 1/16, to the power 0.75: 1/8 of the other's grade (same other terms).
  EXPECT_NEAR(plan.groups[0].grade / plan.groups[1].grade, 0.125, 0.01);
}

TEST(OcclusionSchedule, LateMeasurementsAreRetestedWhenWaterComesIntoView) {
  SchedulerTuning tuning;
  tuning.occlusion_lag_frames = 2;
  ReflectionScheduler scheduler(tuning);
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, 0, -40, 0.0)};
  const CameraState away = look_at({0.0f, 20.0f, 10.0f}, {0.0f, 0.0f, 80.0f}, 55.0f, 1.78f);
  for (int frame = 0; frame < 3; ++frame)
    EXPECT_FALSE(scheduler.plan(away, surfaces, every_frame(), frame / 60.0).groups[0].visible);
  // Back in the frustum: its 0 was measured while it was outside, so it is taken as visible
  // (and captured) for the lag's two frames, then believed.
  std::vector<bool> visible;
  for (int frame = 3; frame < 7; ++frame)
    visible.push_back(
        scheduler.plan(ahead(), surfaces, every_frame(), frame / 60.0).groups[0].visible);
  EXPECT_EQ(visible, (std::vector<bool>{true, true, false, false}));
}

}  // namespace
}  // namespace tarn::reflect
