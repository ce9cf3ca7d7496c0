// The reflection scheduler: coplanar groups, visibility, budgets, the four policies, priority
// growth and reset, starvation, blend weights and repeatability. Time is passed in as a value
// and every test drives the scheduler frame by frame, one behaviour per test.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "core/camera.h"
#include "reflect/reflection_scheduler.h"
#include "reflect/view_geometry.h"

namespace tarn::reflect {
namespace {

constexpr double kDt = 1.0 / 64.0;  // exact in binary, so frame times and intervals are too

// A square pond of half-size `half_m` centred at (x, z), its still surface at `level_m`.
ReflectiveSurface pond(int id, float level_m, float x_m, float z_m, float half_m = 5.0f,
                       float importance = 1.0f) {
  ReflectiveSurface s;
  s.id = id;
  s.plane = {0.0f, 1.0f, 0.0f, -level_m};
  s.bounds_min_m = {x_m - half_m, level_m, z_m - half_m};
  s.bounds_max_m = {x_m + half_m, level_m, z_m + half_m};
  s.importance = importance;
  return s;
}

CameraState camera_at(glm::vec3 eye, glm::vec3 target) {
  return look_at(eye, target, 55.0f, 16.0f / 9.0f);
}

// Looking down the -z axis from 20 m up, over the ponds the tests lay out in front.
CameraState default_camera() {
  return camera_at({0.0f, 20.0f, 10.0f}, {0.0f, 0.0f, -60.0f});
}

ScheduleOptions options(SchedulePolicy policy, int captures_per_frame, double budget_ms = 0.0) {
  ScheduleOptions o;
  o.policy = policy;
  o.budget.captures_per_frame = captures_per_frame;
  o.budget.budget_ms = budget_ms;
  return o;
}

// Five ponds in view, each at its own level, so five groups with ids 1..5.
std::vector<ReflectiveSurface> five_ponds() {
  return {pond(1, 0.5f, -20.0f, -40.0f), pond(2, 1.0f, 0.0f, -40.0f), pond(3, 1.5f, 20.0f, -40.0f),
          pond(4, 2.0f, -10.0f, -70.0f), pond(5, 2.5f, 10.0f, -70.0f)};
}

// A scheduler driven one frame at a time at kDt.
struct FrameLoop {
  ReflectionScheduler scheduler;
  std::vector<ReflectiveSurface> surfaces;
  ScheduleOptions opts;
  CameraState camera = default_camera();
  int frame = 0;
  glm::ivec2 view_px{0, 0};  // unknown: no sharing, no parallax term in the blend

  FrameLoop(std::vector<ReflectiveSurface> s, ScheduleOptions o)
      : surfaces(std::move(s)), opts(o) {}
  double now_s() const { return frame * kDt; }
  CapturePlan step() {
    CapturePlan plan = scheduler.plan(camera, surfaces, opts, now_s(), view_px);
    ++frame;
    return plan;
  }
};

const GroupPlan& group(const CapturePlan& plan, int id) {
  auto it = std::find_if(plan.groups.begin(), plan.groups.end(),
                         [&](const GroupPlan& g) { return g.id == id; });
  if (it != plan.groups.end()) return *it;
  ADD_FAILURE() << "no group " << id;
  static const GroupPlan none;
  return none;
}

bool captured(const CapturePlan& plan, int id) {
  return std::find(plan.captured_groups.begin(), plan.captured_groups.end(), id) !=
         plan.captured_groups.end();
}

// --- Coplanar groups ---------------------------------------------------------------------------

TEST(ReflectGroups, CoplanarSurfacesShareOneGroupNamedByTheSmallestId) {
  std::vector<ReflectiveSurface> surfaces = {pond(3, 10.0f, 0, -40), pond(1, 10.02f, -20, -40),
                                             pond(2, 12.0f, 20, -40), pond(4, 10.0f, 0, -70)};
  ReflectionScheduler scheduler;
  const CapturePlan plan = scheduler.plan(default_camera(), surfaces, {}, 0.0);
  ASSERT_EQ(plan.groups.size(), 2u);
  EXPECT_EQ(plan.groups[0].id, 1);
  EXPECT_EQ(plan.groups[0].surface_ids, (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(plan.groups[1].id, 2);
  EXPECT_EQ(plan.groups[1].surface_ids, (std::vector<int>{2}));
  ASSERT_EQ(plan.surfaces.size(), 4u);  // in input order
  EXPECT_EQ(plan.surfaces[0].id, 3);
  EXPECT_EQ(plan.surfaces[0].group, 1);
  EXPECT_EQ(plan.surfaces[2].group, 2);
}

TEST(ReflectGroups, GroupingDoesNotDependOnInputOrder) {
  std::vector<ReflectiveSurface> surfaces = {pond(3, 10.0f, 0, -40), pond(1, 10.02f, -20, -40),
                                             pond(2, 12.0f, 20, -40), pond(4, 10.0f, 0, -70)};
  ReflectionScheduler scheduler;
  const CapturePlan first = scheduler.plan(default_camera(), surfaces, {}, 0.0);
  std::reverse(surfaces.begin(), surfaces.end());
  const CapturePlan second = scheduler.plan(default_camera(), surfaces, {}, kDt);
  ASSERT_EQ(first.groups.size(), second.groups.size());
  for (size_t i = 0; i < first.groups.size(); ++i) {
    EXPECT_EQ(first.groups[i].id, second.groups[i].id);
    EXPECT_EQ(first.groups[i].surface_ids, second.groups[i].surface_ids);
  }
}

TEST(ReflectGroups, DifferentLevelsDoNotShare) {
  std::vector<ReflectiveSurface> surfaces = {pond(1, 10.0f, -20, -40), pond(2, 10.1f, 20, -40)};
  ReflectionScheduler scheduler;
  const CapturePlan plan = scheduler.plan(default_camera(), surfaces, {}, 0.0);
  ASSERT_EQ(plan.groups.size(), 2u);
  EXPECT_EQ(plan.surfaces[0].group, 1);
  EXPECT_EQ(plan.surfaces[1].group, 2);
}

TEST(ReflectGroups, TiltedPlanesDoNotShare) {
  std::vector<ReflectiveSurface> surfaces = {pond(1, 0.0f, -20, -40), pond(2, 0.0f, 20, -40)};
  const float tilt = glm::radians(5.0f);
  surfaces[1].plane = {std::sin(tilt), std::cos(tilt), 0.0f, 0.0f};
  ReflectionScheduler scheduler;
  EXPECT_EQ(scheduler.plan(default_camera(), surfaces, {}, 0.0).groups.size(), 2u);
}

// --- Visibility --------------------------------------------------------------------------------

TEST(ReflectVisibility, SurfaceBehindTheCameraIsInvisibleAndNeverCaptured) {
  FrameLoop run({pond(1, 0.0f, 0, -40), pond(2, 1.0f, 0, 60)},
                options(SchedulePolicy::kEveryFrame, 2));
  for (int i = 0; i < 20; ++i) {
    const CapturePlan plan = run.step();
    EXPECT_TRUE(group(plan, 1).visible);
    EXPECT_FALSE(group(plan, 2).visible);
    EXPECT_FALSE(plan.surfaces[1].visible);
    EXPECT_FALSE(captured(plan, 2));
    EXPECT_EQ(group(plan, 2).grade, 0.0);
    EXPECT_FALSE(group(plan, 2).blend.b.has_value());
  }
}

TEST(ReflectVisibility, SurfaceOutsideTheFrustumIsInvisible) {
  FrameLoop run({pond(1, 0.0f, 0, -40), pond(2, 1.0f, 500, -40)},
                options(SchedulePolicy::kGraded, 2));
  for (int i = 0; i < 20; ++i) {
    const CapturePlan plan = run.step();
    EXPECT_FALSE(group(plan, 2).visible);
    EXPECT_FALSE(captured(plan, 2));
  }
}

TEST(ReflectVisibility, CameraBelowThePlaneMakesItInvisible) {
  // The pond is in the frustum either way; only the side of its plane the eye is on changes.
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 30.0f, 0, -60)};
  ReflectionScheduler below;
  const CapturePlan from_below = below.plan(camera_at({0, 20, 0}, {0, 30, -60}), surfaces,
                                            options(SchedulePolicy::kEveryFrame, 1), 0.0);
  EXPECT_FALSE(from_below.groups[0].visible);
  EXPECT_TRUE(from_below.captured_groups.empty());
  ReflectionScheduler above;
  const CapturePlan from_above = above.plan(camera_at({0, 40, 0}, {0, 30, -60}), surfaces,
                                            options(SchedulePolicy::kEveryFrame, 1), 0.0);
  EXPECT_TRUE(from_above.groups[0].visible);
  EXPECT_EQ(from_above.captured_groups, (std::vector<int>{1}));
}

TEST(ReflectVisibility, GroupIsVisibleThroughAnyOfItsSurfaces) {
  FrameLoop run({pond(1, 0.0f, 0, 60), pond(2, 0.0f, 0, -40)}, options(SchedulePolicy::kGraded, 1));
  const CapturePlan plan = run.step();
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_TRUE(plan.groups[0].visible);
  EXPECT_FALSE(plan.surfaces[0].visible);
  EXPECT_TRUE(plan.surfaces[1].visible);
  EXPECT_EQ(plan.captured_groups, (std::vector<int>{1}));
}

TEST(ReflectVisibility, InvisibleGroupsAccumulateNothing) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 1));
  CapturePlan plan;
  for (int i = 0; i < 3; ++i)
    plan = run.step();
  std::vector<double> before;
  for (const GroupPlan& g : plan.groups)
    before.push_back(g.priority);
  run.camera = camera_at({0, 20, 10}, {0, 20, 100});  // turned round: all ponds behind
  for (int i = 0; i < 10; ++i) {
    plan = run.step();
    EXPECT_TRUE(plan.captured_groups.empty());
    for (size_t g = 0; g < plan.groups.size(); ++g) {
      EXPECT_FALSE(plan.groups[g].visible);
      EXPECT_EQ(plan.groups[g].grade, 0.0);
      EXPECT_EQ(plan.groups[g].priority, before[g]);
    }
  }
}

// --- Budgets -----------------------------------------------------------------------------------

// Sixteen ponds over a 300 m square at four levels, so some groups hold several ponds.
std::vector<ReflectiveSurface> pond_field() {
  std::vector<ReflectiveSurface> surfaces;
  for (int i = 0; i < 16; ++i) {
    const float x = -120.0f + 80.0f * static_cast<float>(i % 4);
    const float z = -120.0f + 80.0f * static_cast<float>(i / 4);
    surfaces.push_back(pond(i + 1, 2.0f * static_cast<float>(i % 4), x, z,
                            4.0f + static_cast<float>(i % 3) * 6.0f,
                            1.0f + 0.25f * static_cast<float>(i % 5)));
  }
  return surfaces;
}

// A seeded random walk of camera poses over the pond field, some below the higher ponds.
class SeededFlight {
 public:
  explicit SeededFlight(unsigned seed) : rng_(seed) {}
  CameraState next() {
    std::uniform_real_distribution<float> xz(-160.0f, 160.0f);
    std::uniform_real_distribution<float> height(1.0f, 60.0f);
    std::uniform_real_distribution<float> jump(0.0f, 1.0f);
    if (jump(rng_) < 0.05f) eye_ = {xz(rng_), height(rng_), xz(rng_)};
    if (jump(rng_) < 0.1f) target_ = {xz(rng_), 0.0f, xz(rng_)};
    std::uniform_real_distribution<float> step(-2.0f, 2.0f);
    eye_ += glm::vec3(step(rng_), 0.25f * step(rng_), step(rng_));
    eye_.y = std::clamp(eye_.y, 1.0f, 60.0f);
    return camera_at(eye_, target_);
  }
  double cost_ms() { return std::uniform_real_distribution<double>(0.2, 6.0)(rng_); }

 private:
  std::mt19937 rng_;
  glm::vec3 eye_{0.0f, 30.0f, 0.0f};
  glm::vec3 target_{10.0f, 0.0f, -10.0f};
};

TEST(ReflectBudget, NeverExceededOverASeededFlight) {
  const std::vector<ReflectiveSurface> surfaces = pond_field();
  for (SchedulePolicy policy :
       {SchedulePolicy::kGraded, SchedulePolicy::kRoundRobin, SchedulePolicy::kNearest}) {
    for (int k : {1, 2, 3}) {
      for (double budget_ms : {0.0, 5.0}) {
        SCOPED_TRACE(std::string(to_string(policy)) + " k=" + std::to_string(k) +
                     " budget_ms=" + std::to_string(budget_ms));
        ReflectionScheduler scheduler;
        SeededFlight flight(1234u);
        int total = 0;
        for (int frame = 0; frame < 1500; ++frame) {
          const CapturePlan plan =
              scheduler.plan(flight.next(), surfaces, options(policy, k, budget_ms), frame * kDt);
          ASSERT_LE(static_cast<int>(plan.captured_groups.size()), k);
          if (budget_ms > 0.0 && plan.captured_groups.size() > 1) {
            ASSERT_LE(plan.predicted_ms, budget_ms);
          }
          std::set<int> unique(plan.captured_groups.begin(), plan.captured_groups.end());
          ASSERT_EQ(unique.size(), plan.captured_groups.size());
          for (int id : plan.captured_groups) {
            ASSERT_TRUE(group(plan, id).visible) << "frame " << frame << " group " << id;
            scheduler.report_capture_ms(id, flight.cost_ms());
          }
          total += static_cast<int>(plan.captured_groups.size());
        }
        EXPECT_GT(total, 0);
      }
    }
  }
}

TEST(ReflectBudget, MillisecondBudgetLimitsCapturesUsingReportedCosts) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 5, 10.0));
  EXPECT_EQ(run.step().captured_groups.size(), 5u);  // unmeasured: 1 ms each
  for (int id = 1; id <= 5; ++id)
    run.scheduler.report_capture_ms(id, 4.0);
  for (int i = 0; i < 20; ++i) {
    const CapturePlan plan = run.step();
    EXPECT_EQ(plan.captured_groups.size(), 2u);  // 4 + 4 fits in 10, a third does not
    EXPECT_DOUBLE_EQ(plan.predicted_ms, 8.0);
  }
}

TEST(ReflectBudget, CostModelIsAMovingAverageOfReports) {
  SchedulerTuning tuning;
  tuning.cost_smoothing = 0.5;
  ReflectionScheduler scheduler(tuning);
  scheduler.report_capture_ms(1, 2.0);
  scheduler.report_capture_ms(1, 4.0);
  scheduler.report_capture_ms(1, -1.0);  // ignored
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.0f, 0, -40)};
  const CapturePlan plan = scheduler.plan(default_camera(), surfaces, {}, 0.0);
  EXPECT_DOUBLE_EQ(plan.groups[0].predicted_ms, 3.0);
}

TEST(ReflectBudget, PixelCountsPriceTheFirstFrame) {
  // 0.1 Mpx captures at the default 30 ms per megapixel: 3 ms each, so a 10 ms budget takes
  // three on the first frame, before anything is measured.
  std::vector<ReflectiveSurface> surfaces = five_ponds();
  for (ReflectiveSurface& s : surfaces)
    s.capture_px = 1e5;
  FrameLoop run(surfaces, options(SchedulePolicy::kGraded, 5, 10.0));
  const CapturePlan first = run.step();
  EXPECT_EQ(first.captured_groups.size(), 3u);
  EXPECT_DOUBLE_EQ(group(first, 1).predicted_ms, 3.0);
  // A measured capture teaches the cost per pixel: 5 ms for 0.1 Mpx prices the groups not
  // measured yet at 50 ms per megapixel.
  run.scheduler.report_capture_ms(first.captured_groups[0], 5.0);
  run.surfaces[4].capture_px = 2e4;
  const CapturePlan second = run.step();
  EXPECT_DOUBLE_EQ(group(second, first.captured_groups[0]).predicted_ms, 5.0);
  EXPECT_DOUBLE_EQ(group(second, 5).predicted_ms, 1.0);
}

TEST(ReflectBudget, AGroupDearerThanTheWholeBudgetIsStillCapturedAlone) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 2, 10.0));
  for (int id = 1; id <= 5; ++id)
    run.scheduler.report_capture_ms(id, 50.0);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(run.step().captured_groups.size(), 1u);
}

TEST(ReflectBudget, ZeroCapturesPerFrameCapturesNothing) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 0));
  for (int i = 0; i < 10; ++i)
    EXPECT_TRUE(run.step().captured_groups.empty());
}

// --- Policies ----------------------------------------------------------------------------------

TEST(ReflectPolicy, EveryFrameCapturesAllVisibleGroupsWhateverTheBudget) {
  std::vector<ReflectiveSurface> surfaces = five_ponds();
  surfaces.push_back(pond(6, 3.0f, 0, 80));  // behind the camera
  FrameLoop run(surfaces, options(SchedulePolicy::kEveryFrame, 1, 0.5));
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(run.step().captured_groups, (std::vector<int>{1, 2, 3, 4, 5}));
}

TEST(ReflectPolicy, RoundRobinRotatesByGroupId) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kRoundRobin, 2));
  const std::vector<std::vector<int>> expected = {{1, 2}, {3, 4}, {5, 1}, {2, 3}, {4, 5}, {1, 2}};
  for (const std::vector<int>& want : expected)
    EXPECT_EQ(run.step().captured_groups, want);
}

TEST(ReflectPolicy, RoundRobinSkipsInvisibleGroups) {
  std::vector<ReflectiveSurface> surfaces = five_ponds();
  surfaces[2] = pond(3, 1.5f, 0, 80);  // behind the camera
  FrameLoop run(surfaces, options(SchedulePolicy::kRoundRobin, 1));
  const std::vector<int> expected = {1, 2, 4, 5, 1, 2, 4};
  for (int want : expected)
    EXPECT_EQ(run.step().captured_groups, (std::vector<int>{want}));
}

TEST(ReflectPolicy, NearestPicksTheNearestVisibleGroups) {
  const std::vector<ReflectiveSurface> surfaces = {
      pond(1, 0.5f, 0, -120), pond(2, 1.0f, 0, -40), pond(3, 1.5f, 30, -90), pond(4, 2.0f, -5, -60),
      pond(5, 2.5f, 0, 40)};  // 5 is nearest but behind the camera
  FrameLoop run(surfaces, options(SchedulePolicy::kNearest, 2));
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(run.step().captured_groups, (std::vector<int>{2, 4}));
}

// --- Priority ----------------------------------------------------------------------------------

TEST(ReflectPriority, AccumulatesTheGradeWhileWaiting) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 0));
  std::map<int, double> sum;
  for (int i = 0; i < 10; ++i) {
    const CapturePlan plan = run.step();
    for (const GroupPlan& g : plan.groups) {
      EXPECT_GT(g.grade, 0.0);
      sum[g.id] += g.grade;
      EXPECT_DOUBLE_EQ(g.priority, sum[g.id]);
    }
  }
}

TEST(ReflectPriority, ResetsToZeroOnCapture) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 1));
  CapturePlan previous = run.step();
  for (int i = 0; i < 20; ++i) {
    const CapturePlan plan = run.step();
    ASSERT_EQ(plan.captured_groups.size(), 1u);
    for (const GroupPlan& g : plan.groups) {
      if (g.captured) {
        EXPECT_EQ(g.priority, 0.0);
      } else {
        EXPECT_DOUBLE_EQ(g.priority, group(previous, g.id).priority + g.grade);
      }
    }
    previous = plan;
  }
}

TEST(ReflectPriority, CapturesTheHighestPrioritiesFirst) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 2));
  CapturePlan previous = run.step();
  for (int i = 0; i < 20; ++i) {
    const CapturePlan plan = run.step();
    ASSERT_EQ(plan.captured_groups.size(), 2u);
    // Priorities before this frame's reset: the previous ones plus this frame's grade.
    double lowest_captured = 1e300;
    double highest_waiting = 0.0;
    for (const GroupPlan& g : plan.groups) {
      const double before_reset = group(previous, g.id).priority + g.grade;
      if (g.captured) {
        lowest_captured = std::min(lowest_captured, before_reset);
      } else {
        highest_waiting = std::max(highest_waiting, before_reset);
      }
    }
    EXPECT_GE(lowest_captured, highest_waiting);
    previous = plan;
  }
}

TEST(ReflectPriority, TiesBreakTowardsTheSmallerGroupId) {
  ScheduleOptions o = options(SchedulePolicy::kGraded, 1);
  o.weights = {0.0, 0.0, 0.0, 0.0, 0.0};  // every grade 0: priorities grow by the floor alone
  FrameLoop run(five_ponds(), o);
  for (int want : {1, 2, 3, 4, 5, 1, 2})
    EXPECT_EQ(run.step().captured_groups, (std::vector<int>{want}));
}

// --- Graded: fairness --------------------------------------------------------------------------

// Longest run of frames between two captures of each group (or since the start).
std::map<int, int> longest_waits(FrameLoop& run, int frames) {
  std::map<int, int> last;
  std::map<int, int> longest;
  for (int f = 0; f < frames; ++f) {
    const CapturePlan plan = run.step();
    for (const GroupPlan& g : plan.groups) {
      if (!g.visible) continue;
      if (g.captured) {
        const int since = last.count(g.id) != 0 ? last[g.id] : -1;
        longest[g.id] = std::max(longest[g.id], f - since);
        last[g.id] = f;
      }
    }
  }
  for (const auto& [id, f] : last)
    longest[id] = std::max(longest[id], frames - f);
  return longest;
}

TEST(ReflectGraded, AVisibleGroupWaitsABoundedNumberOfFrames) {
  // One big pond close by, four small ones far away; one capture per frame.
  const std::vector<ReflectiveSurface> surfaces = {
      pond(1, 0.5f, 0, -30, 25.0f, 3.0f), pond(2, 1.0f, -60, -150, 2.0f),
      pond(3, 1.5f, 60, -150, 2.0f), pond(4, 2.0f, -30, -200, 2.0f), pond(5, 2.5f, 30, -200, 2.0f)};
  FrameLoop run(surfaces, options(SchedulePolicy::kGraded, 1));
  const std::map<int, int> waits = longest_waits(run, 600);
  ASSERT_EQ(waits.size(), 5u);
  // The far ponds' area factor sits at its floor (min_area_factor = 0.1), so each grows
  // about a tenth as fast as the near pond and waits about 10 near-pond captures plus the
  // other far ponds' turns: bounded, near 30 frames (0.5 s at 60 fps), never starved.
  for (const auto& [id, wait] : waits)
    EXPECT_LE(wait, 40) << "group " << id;
  // The big near pond is captured most frames; its longest wait is at the start, where every
  // group in view is urgent until its first capture (so the four far ponds take frames 1-4).
  EXPECT_LE(waits.at(1), 5) << "the big near pond is captured most frames";
}

TEST(ReflectGraded, NoVisibleGroupStarvesEvenWithZeroWeights) {
  ScheduleOptions o = options(SchedulePolicy::kGraded, 1);
  o.weights = {0.0, 0.0, 0.0, 0.0, 0.0};
  FrameLoop run(five_ponds(), o);
  for (const auto& [id, wait] : longest_waits(run, 100))
    EXPECT_LE(wait, 5) << "group " << id;
}

TEST(ReflectGraded, AHigherGradeIsCapturedAtLeastAsOften) {
  // Mirror images about the camera's path, except that the right pond matters twice as much;
  // it has the larger id, so ties do not help it.
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, -25, -60, 8.0f, 1.0f),
                                                   pond(2, 1.0f, 25, -60, 8.0f, 2.0f),
                                                   pond(3, 1.5f, 0, -120, 8.0f, 1.0f)};
  FrameLoop run(surfaces, options(SchedulePolicy::kGraded, 1));
  std::map<int, int> count;
  for (int f = 0; f < 600; ++f) {
    run.camera = camera_at({0.0f, 20.0f, 10.0f - 0.05f * static_cast<float>(f)}, {0, 0, -150});
    for (int id : run.step().captured_groups)
      ++count[id];
  }
  EXPECT_GE(count[2], count[1]);
  EXPECT_GT(count[1], 0);
}

// --- Grade terms -------------------------------------------------------------------------------

double grade_with(GradeWeights weights, const std::vector<ReflectiveSurface>& surfaces, int id,
                  CameraState camera = default_camera()) {
  ReflectionScheduler scheduler;
  ScheduleOptions o = options(SchedulePolicy::kGraded, 0);
  o.weights = weights;
  return group(scheduler.plan(camera, surfaces, o, 0.0), id).grade;
}

TEST(ReflectGrade, CloserScoresHigherOnDistance) {
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, 0, -40), pond(2, 1.0f, 0, -140)};
  const GradeWeights w{1.0, 0.0, 0.0, 0.0, 0.0};
  EXPECT_GT(grade_with(w, surfaces, 1), grade_with(w, surfaces, 2));
  EXPECT_LE(grade_with(w, surfaces, 1), 1.0);
}

TEST(ReflectGrade, AreaScalesTheGradeRelativeToTheLargestVisibleGroup) {
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.5f, -20, -60, 15.0f),
                                                   pond(2, 1.0f, 20, -60, 3.0f)};
  // Staleness alone is the same for both (never captured); area then makes the difference.
  const GradeWeights with_area{0.0, 0.0, 1.0, 1.0, 0.0};
  const GradeWeights without_area{0.0, 0.0, 0.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(grade_with(with_area, surfaces, 1), 1.0);  // the largest: factor 1
  EXPECT_GT(grade_with(with_area, surfaces, 1), grade_with(with_area, surfaces, 2));
  EXPECT_GE(grade_with(with_area, surfaces, 2), SchedulerTuning{}.min_area_factor);
  EXPECT_DOUBLE_EQ(grade_with(without_area, surfaces, 1), grade_with(without_area, surfaces, 2));
  // Area only scales: with nothing else weighted there is no grade.
  EXPECT_EQ(grade_with({0.0, 0.0, 1.0, 0.0, 0.0}, surfaces, 1), 0.0);
}

TEST(ReflectGrade, GrazingViewScoresHigherOnAngle) {
  const std::vector<ReflectiveSurface> surfaces = {pond(1, 0.0f, 0, -40)};
  const GradeWeights w{0.0, 1.0, 0.0, 0.0, 0.0};
  const double steep = grade_with(w, surfaces, 1, camera_at({0, 80, -35}, {0, 0, -40}));
  const double grazing = grade_with(w, surfaces, 1, camera_at({0, 3, 20}, {0, 0, -40}));
  EXPECT_GT(grazing, steep);
  EXPECT_LT(steep, 0.1);
  EXPECT_GT(grazing, 0.9);
}

TEST(ReflectGrade, ImportanceMultipliesTheGrade) {
  std::vector<ReflectiveSurface> surfaces = {pond(1, 0.0f, 0, -40)};
  const double base = grade_with({}, surfaces, 1);
  surfaces[0].importance = 2.5f;
  EXPECT_DOUBLE_EQ(grade_with({}, surfaces, 1), 2.5 * base);
}

TEST(ReflectGrade, StalenessGrowsWithTimeSinceTheLastCapture) {
  ScheduleOptions o = options(SchedulePolicy::kGraded, 1);
  o.weights = {0.0, 0.0, 0.0, 1.0, 0.0};
  FrameLoop run({pond(1, 0.0f, 0, -40)}, o);
  EXPECT_EQ(run.step().groups[0].grade, 1.0);  // never captured: as stale as can be
  run.opts.budget.captures_per_frame = 0;
  for (int n = 1; n <= 10; ++n)
    EXPECT_DOUBLE_EQ(run.step().groups[0].grade, n * kDt);  // staleness_scale_s = 1
}

TEST(ReflectGrade, MotionGrowsWithCameraMovementSinceTheLastCapture) {
  ScheduleOptions o = options(SchedulePolicy::kGraded, 1);
  o.weights = {0.0, 0.0, 0.0, 0.0, 1.0};
  FrameLoop run({pond(1, 0.0f, 0, -40)}, o);
  EXPECT_EQ(run.step().groups[0].grade, 1.0);  // never captured
  run.opts.budget.captures_per_frame = 0;
  EXPECT_EQ(run.step().groups[0].grade, 0.0);  // not moved
  const CameraState start = run.camera;
  run.camera.position_m += glm::vec3(1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(run.step().groups[0].grade, 1.0 / 5.0, 1e-6);  // motion_scale_m = 5
  run.camera = start;
  const glm::mat4 turn =
      glm::mat4(glm::mat3(glm::vec3(std::cos(0.25f), 0, -std::sin(0.25f)), glm::vec3(0, 1, 0),
                          glm::vec3(std::sin(0.25f), 0, std::cos(0.25f))));
  run.camera.forward = glm::vec3(turn * glm::vec4(start.forward, 0.0f));
  const double turned_rad =
      std::acos(static_cast<double>(glm::dot(start.forward, run.camera.forward)));
  EXPECT_GT(turned_rad, 0.1);
  EXPECT_NEAR(run.step().groups[0].grade, turned_rad / 0.5, 1e-4);  // motion_scale_rad = 0.5
  run.camera = start;
  run.camera.position_m += glm::vec3(0.0f, 0.0f, -10.0f);
  EXPECT_EQ(run.step().groups[0].grade, 1.0);  // saturated
}

// --- Blend state -------------------------------------------------------------------------------

TEST(ReflectBlend, WithoutACaptureTheSkyFallbackShows) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 0));
  for (int i = 0; i < 5; ++i) {
    for (const SurfacePlan& s : run.step().surfaces) {
      EXPECT_FALSE(s.blend.b.has_value());
      EXPECT_FALSE(s.blend.a.has_value());
      EXPECT_EQ(s.blend.w, 0.0);
    }
  }
}

TEST(ReflectBlend, ACaptureBecomesBAndPushesTheOldBIntoA) {
  FrameLoop run({pond(1, 0.0f, 0, -40)}, options(SchedulePolicy::kGraded, 1));
  const CapturePlan first = run.step();
  const BlendState& b1 = first.groups[0].blend;
  ASSERT_TRUE(b1.b.has_value());
  EXPECT_FALSE(b1.a.has_value());  // A is the sky until a second capture
  EXPECT_EQ(b1.b->time_s, 0.0);
  EXPECT_EQ(b1.b->view_projection, run.camera.view_projection());
  const CameraState first_camera = run.camera;
  run.camera = camera_at({5, 22, 10}, {0, 0, -60});
  const CapturePlan second = run.step();
  const BlendState& b2 = second.groups[0].blend;
  ASSERT_TRUE(b2.a.has_value() && b2.b.has_value());
  EXPECT_EQ(b2.a->time_s, 0.0);
  EXPECT_EQ(b2.a->view_projection, first_camera.view_projection());
  EXPECT_EQ(b2.b->time_s, kDt);
  EXPECT_EQ(b2.b->view_projection, run.camera.view_projection());
}

TEST(ReflectBlend, WeightRisesFromZeroToOneBetweenCaptures) {
  // Four groups, one capture per frame in rotation: every group every fourth frame, T = 4 dt.
  std::vector<ReflectiveSurface> surfaces = five_ponds();
  surfaces.pop_back();
  FrameLoop run(surfaces, options(SchedulePolicy::kRoundRobin, 1));
  for (int i = 0; i < 20; ++i)
    run.step();  // five rotations: every group has four intervals behind it
  const std::vector<double> expected = {0.0, 0.25, 0.5, 0.75, 0.0, 0.25};
  for (double w : expected) {
    const GroupPlan g = group(run.step(), 1);
    EXPECT_DOUBLE_EQ(g.blend.interval_s, 4 * kDt);
    EXPECT_DOUBLE_EQ(g.blend.w, w);
  }
  run.opts.budget.captures_per_frame = 0;  // no more captures: w climbs to 1 and stays
  double w = 0.0;
  for (int i = 0; i < 8; ++i) {
    const double next = group(run.step(), 1).blend.w;
    EXPECT_GE(next, w);
    w = next;
  }
  EXPECT_EQ(w, 1.0);
}

// The blend leaves A as fast as the eye leaves A's eye: past blend_parallax_px (a quarter
// pixel) of parallax at the group's distance A is worse than the pop the blend hides.
TEST(ReflectBlend, AnEyeThatMovedFarFromAsEyeShowsBSooner) {
  const auto blend_after_moving = [](float metres_per_frame) {
    FrameLoop run({pond(1, 0.0f, 0, -40)}, options(SchedulePolicy::kGraded, 1));
    run.view_px = {640, 360};
    std::vector<double> w;
    for (int i = 0; i < 4; ++i) {
      run.camera.position_m.x += metres_per_frame;
      w.push_back(group(run.step(), 1).blend.w);
    }
    return w;
  };
  // Captured every frame: T = dt, so a still eye shows A (w = 0) on each capture's frame.
  const std::vector<double> still = blend_after_moving(0.0f);
  EXPECT_EQ(still[2], 0.0);
  EXPECT_EQ(still[3], 0.0);
  // 1 cm a frame, about 0.08 px at 40 m: the time blend alone.
  const std::vector<double> slow = blend_after_moving(0.01f);
  EXPECT_EQ(slow[3], 0.0);
  // 1 m a frame, about 8 px at 40 m (focal length 312 px): B at once.
  const std::vector<double> fast = blend_after_moving(1.0f);
  EXPECT_EQ(fast[2], 1.0);
  EXPECT_EQ(fast[3], 1.0);
}

// A group captured every frame by a walking eye: each capture is shown on its own frame, not
// one frame late (the blend is for staleness, not for delaying fresh captures).
TEST(ReflectBlend, ACaptureMadeWhileTheEyeWalksIsShownAtOnce) {
  FrameLoop run({pond(1, 0.0f, 0, -40)}, options(SchedulePolicy::kGraded, 1));
  run.view_px = {640, 360};
  for (int i = 0; i < 6; ++i) {
    // 10 cm a frame (3 m/s at 30 frames a second): A is off by about 0.7 px at the pond's
    // nearest point, 49 m away (focal length 346 px).
    run.camera.position_m.x += 0.1f;
    const GroupPlan g = group(run.step(), 1);
    ASSERT_TRUE(g.captured);
    EXPECT_EQ(g.blend.w, 1.0) << "frame " << i;
  }
}

// blend_start_w starts the time blend part of the way to B (a still eye: no parallax term).
TEST(ReflectBlend, BlendStartWeightStartsTheTimeBlendPartWay) {
  // Four groups, one capture per frame in rotation: T = 4 dt, as in WeightRisesFromZeroToOne.
  std::vector<ReflectiveSurface> surfaces = five_ponds();
  surfaces.pop_back();
  FrameLoop run(surfaces, options(SchedulePolicy::kRoundRobin, 1));
  run.scheduler = ReflectionScheduler(SchedulerTuning{.blend_start_w = 0.5});
  for (int i = 0; i < 20; ++i)
    run.step();
  for (double w : {0.5, 0.625, 0.75, 0.875, 0.5})
    EXPECT_DOUBLE_EQ(group(run.step(), 1).blend.w, w);
}

TEST(ReflectBlend, TheBlendTimeIsTheShortestRecentInterval) {
  // One pond, captured when the budget allows: at frames 0, 3 and 4 (intervals 3 dt and dt).
  FrameLoop run({pond(1, 0.5f, 0.0f, -40.0f)}, options(SchedulePolicy::kGraded, 1));
  const std::vector<bool> allowed = {true, false, false, true, true, false, false};
  std::vector<GroupPlan> plans;
  for (const bool allow : allowed) {
    run.opts.budget.captures_per_frame = allow ? 1 : 0;
    plans.push_back(group(run.step(), 1));
    EXPECT_EQ(plans.back().captured, allow);
  }
  // After the dt interval, T = dt: a blend is complete by the time the next capture can come
  // as soon as the last one did, so showing the new capture starts from what was on screen.
  EXPECT_DOUBLE_EQ(plans[4].blend.interval_s, kDt);
  EXPECT_DOUBLE_EQ(plans[4].blend.w, 0.0);
  EXPECT_DOUBLE_EQ(plans[5].blend.w, 1.0);
  EXPECT_DOUBLE_EQ(plans[3].blend.interval_s, 3 * kDt);  // only the 3 dt interval known then
}

TEST(ReflectBlend, FirstCaptureIsShownAtOnce) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kRoundRobin, 1));
  const CapturePlan first = run.step();
  const GroupPlan& g = group(first, 1);
  ASSERT_TRUE(g.captured);
  EXPECT_FALSE(g.blend.a.has_value());
  EXPECT_TRUE(g.blend.b_alone);
  EXPECT_EQ(g.blend.w, 1.0);  // nothing to blend from: B alone, not the sky
  // Before any interval is known, T = frame time * visible groups / captures per frame.
  EXPECT_DOUBLE_EQ(g.blend.interval_s, 5.0 / 60.0);
  EXPECT_EQ(group(run.step(), 1).blend.w, 1.0);  // still alone until the next capture
  for (int i = 0; i < 3; ++i)
    run.step();
  const GroupPlan second = group(run.step(), 1);  // frame 5: round-robin is back at group 1
  ASSERT_TRUE(second.captured);
  EXPECT_FALSE(second.blend.b_alone);  // now there is an A on screen: blend from it
  EXPECT_EQ(second.blend.w, 0.0);
  EXPECT_DOUBLE_EQ(second.blend.interval_s, 5 * kDt);
}

TEST(ReflectBlend, APausedClockShowsEachCaptureAtOnce) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 2));
  std::set<uint64_t> sequences;
  for (int i = 0; i < 10; ++i) {
    const CapturePlan plan = run.scheduler.plan(run.camera, run.surfaces, run.opts, 3.0);
    for (const GroupPlan& g : plan.groups) {
      ASSERT_TRUE(!g.captured || g.blend.b.has_value());
      if (!g.blend.b) continue;
      EXPECT_EQ(g.blend.w, 1.0) << "group " << g.id;
      if (g.captured) {
        EXPECT_TRUE(g.blend.b_alone);
        // Captures at one time are still told apart by their sequence numbers.
        EXPECT_TRUE(sequences.insert(g.blend.b->sequence).second);
      }
    }
  }
  EXPECT_EQ(sequences.size(), 20u);
  // The paused captures recorded no zero-length intervals: once the clock runs, the blend
  // takes the default T, not T = 0.
  const CapturePlan running = run.scheduler.plan(run.camera, run.surfaces, run.opts, 3.0 + kDt);
  for (const GroupPlan& g : running.groups) {
    if (!g.captured) continue;
    EXPECT_FALSE(g.blend.b_alone);
    EXPECT_EQ(g.blend.w, 0.0);
    EXPECT_GT(g.blend.interval_s, 0.0);
  }
}

TEST(ReflectBlend, AGroupBackInViewAfterLongIsShownAtOnce) {
  FrameLoop run({pond(1, 0.5f, 0.0f, -40.0f)}, options(SchedulePolicy::kGraded, 1));
  ASSERT_TRUE(group(run.step(), 1).captured);
  run.step();  // a second capture: there is a blend history now
  const CameraState ahead = run.camera;
  run.camera = camera_at({0.0f, 20.0f, 10.0f}, {0.0f, 0.0f, 60.0f});  // looking away
  for (int i = 0; i < 80; ++i)  // 1.25 s, past blend_max_age_s
    ASSERT_FALSE(group(run.step(), 1).visible);
  run.camera = ahead;
  const GroupPlan back = group(run.step(), 1);
  ASSERT_TRUE(back.captured);
  EXPECT_TRUE(back.blend.b_alone);
  EXPECT_EQ(back.blend.w, 1.0);
  // Out of view briefly, the old capture is recent enough to blend from.
  run.camera = camera_at({0.0f, 20.0f, 10.0f}, {0.0f, 0.0f, 60.0f});
  for (int i = 0; i < 10; ++i)
    run.step();
  run.camera = ahead;
  const GroupPlan soon = group(run.step(), 1);
  ASSERT_TRUE(soon.captured);
  EXPECT_FALSE(soon.blend.b_alone);
  EXPECT_EQ(soon.blend.w, 0.0);
}

TEST(ReflectBlend, AChangedSceneShowsEachGroupsNextCaptureAtOnce) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kRoundRobin, 1));
  for (int i = 0; i < 10; ++i)
    run.step();  // every group captured twice
  run.scheduler.scene_changed();
  for (int i = 0; i < 5; ++i) {
    const CapturePlan plan = run.step();
    ASSERT_EQ(plan.captured_groups.size(), 1u);
    const GroupPlan& g = group(plan, plan.captured_groups[0]);
    EXPECT_TRUE(g.blend.b_alone) << "group " << g.id;
    EXPECT_EQ(g.blend.w, 1.0);
  }
  const CapturePlan after = run.step();  // each group's captures are of the new scene now
  EXPECT_FALSE(group(after, after.captured_groups[0]).blend.b_alone);
}

TEST(ReflectBlend, SequenceNumbersRiseByOnePerCapture) {
  FrameLoop run(five_ponds(), options(SchedulePolicy::kGraded, 2));
  uint64_t expected = 1;
  for (int i = 0; i < 10; ++i) {
    const CapturePlan plan = run.step();
    for (int id : plan.captured_groups)
      EXPECT_EQ(group(plan, id).blend.b->sequence, expected++);
  }
}

TEST(ReflectBlend, WithoutInterpolationTheNewestCaptureShows) {
  ScheduleOptions o = options(SchedulePolicy::kRoundRobin, 1);
  o.interpolate = false;
  FrameLoop run(five_ponds(), o);
  for (int i = 0; i < 12; ++i) {
    for (const GroupPlan& g : run.step().groups)
      EXPECT_EQ(g.blend.w, g.blend.b ? 1.0 : 0.0) << "group " << g.id;
  }
}

// --- Repeatability -----------------------------------------------------------------------------

TEST(ReflectDeterminism, SameInputsGiveIdenticalPlans) {
  const std::vector<ReflectiveSurface> surfaces = pond_field();
  for (SchedulePolicy policy : {SchedulePolicy::kGraded, SchedulePolicy::kEveryFrame,
                                SchedulePolicy::kRoundRobin, SchedulePolicy::kNearest}) {
    SCOPED_TRACE(to_string(policy));
    ReflectionScheduler one;
    ReflectionScheduler two;
    SeededFlight flight_one(99u);
    SeededFlight flight_two(99u);
    for (int frame = 0; frame < 400; ++frame) {
      const ScheduleOptions o = options(policy, 2, 4.0);
      const CapturePlan a = one.plan(flight_one.next(), surfaces, o, frame * kDt);
      const CapturePlan b = two.plan(flight_two.next(), surfaces, o, frame * kDt);
      ASSERT_TRUE(a == b) << "frame " << frame;
      for (int id : a.captured_groups) {
        one.report_capture_ms(id, flight_one.cost_ms());
        two.report_capture_ms(id, flight_two.cost_ms());
      }
    }
  }
}

TEST(ReflectOptions, TakesTheLevelsScheduleSettings) {
  ScheduleSettings settings;
  settings.policy = SchedulePolicy::kNearest;
  settings.captures_per_frame = 3;
  settings.budget_ms = 2.5;
  settings.weights = {0.5, 0.25, 2.0, 4.0};
  settings.interpolate = false;
  const ScheduleOptions o = options_from(settings);
  EXPECT_EQ(o.policy, SchedulePolicy::kNearest);
  EXPECT_EQ(o.budget, (Budget{3, 2.5}));
  EXPECT_EQ(o.weights, (GradeWeights{0.5, 0.25, 2.0, 4.0, 1.0}));
  EXPECT_FALSE(o.interpolate);
}

// --- View geometry -----------------------------------------------------------------------------

TEST(ReflectGeometry, ScreenFractionOfBoxesInFrontBesideAndBehind) {
  const CameraState camera = camera_at({0, 0, 0}, {0, 0, -1});
  const glm::mat4 vp = camera.view_projection();
  EXPECT_FLOAT_EQ(screen_fraction(vp, Box{{-1000, -1000, -20}, {1000, 1000, -10}}), 1.0f);
  EXPECT_EQ(screen_fraction(vp, Box{{-1, -1, 10}, {1, 1, 20}}), 0.0f);
  // Straddling the eye: clipped at the near plane, still covering the whole screen.
  EXPECT_FLOAT_EQ(screen_fraction(vp, Box{{-1000, -1000, -20}, {1000, 1000, 20}}), 1.0f);
  const float small = screen_fraction(vp, Box{{-1, -1, -50}, {1, 1, -50}});
  EXPECT_GT(small, 0.0f);
  EXPECT_LT(small, 0.01f);
}

TEST(ScheduleOverrides, ChangeOnlyWhatWasGiven) {
  ScheduleOptions level;
  level.policy = SchedulePolicy::kGraded;
  level.budget.captures_per_frame = 4;
  level.budget.budget_ms = 3.0;
  level.interpolate = true;
  EXPECT_EQ(ScheduleOverrides{}.applied_to(level), level);

  ScheduleOverrides some;
  some.captures_per_frame = 2;
  some.no_interp = true;
  const ScheduleOptions changed = some.applied_to(level);
  EXPECT_EQ(changed.budget.captures_per_frame, 2);
  EXPECT_FALSE(changed.interpolate);
  EXPECT_EQ(changed.policy, SchedulePolicy::kGraded);
  EXPECT_EQ(changed.budget.budget_ms, 3.0);

  ScheduleOverrides rest;
  rest.policy = SchedulePolicy::kNearest;
  rest.budget_ms = 0.0;
  const ScheduleOptions other = rest.applied_to(level);
  EXPECT_EQ(other.policy, SchedulePolicy::kNearest);
  EXPECT_EQ(other.budget.budget_ms, 0.0);
  EXPECT_EQ(other.budget.captures_per_frame, 4);
  EXPECT_TRUE(other.interpolate);
}

}  // namespace
}  // namespace tarn::reflect
