// embed-scheduler [LEVEL]: a renderer's frame loop around tarn's reflection scheduler, with
// no renderer. Each frame it tells the scheduler the camera and its water surfaces, gets back
// the plan (which reflection groups to capture now, each group's grade, priority and blend),
// "renders" the captures and reports what each cost, so the next plan's budget holds.
//
// Its own scene, four ponds (two of them coplanar, so they share one capture), unless LEVEL
// names a tarn level folder, whose surfaces it then takes (reflect::reflective_surfaces).
// Capture times are simulated (0.5 ms + 40 ms per megapixel); a real renderer reports GPU
// timer queries, usually a few frames late, which the scheduler takes just as well.

#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/version.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "reflect/level_surfaces.h"
#include "reflect/reflection_scheduler.h"

namespace {

constexpr glm::ivec2 kViewPx{1280, 720};
constexpr float kAspect = float(kViewPx.x) / float(kViewPx.y);
constexpr double kFrameS = 1.0 / 60.0;
constexpr int kFrames = 90;
constexpr double kCaptureScale = 0.35;  // a capture's sides are 0.35 of the view's

// What this pretend renderer's capture of `px` pixels costs, in ms.
double simulated_capture_ms(double px) {
  return 0.5 + 40.0 * px / 1e6;
}

// A water surface at height level_m over the rectangle [x0, x1] x [z0, z1] (metres).
tarn::reflect::ReflectiveSurface pond(int id, float level_m, float x0, float z0, float x1, float z1,
                                      float importance = 1.0f) {
  tarn::reflect::ReflectiveSurface surface;
  surface.id = id;
  surface.plane = {0.0f, 1.0f, 0.0f, -level_m};  // n·x + d = 0 with n up
  surface.bounds_min_m = {x0, level_m, z0};
  surface.bounds_max_m = {x1, level_m, z1};
  surface.importance = importance;
  surface.capture_px = tarn::reflect::capture_px(kViewPx, kCaptureScale);
  return surface;
}

std::string joined(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids)
    text += (text.empty() ? "" : ",") + std::to_string(id);
  return text.empty() ? "-" : text;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<tarn::reflect::ReflectiveSurface> surfaces;
  tarn::OrbitRig rig;  // the camera circles the scene once every 6 s
  float far_m = 1000.0f;
  if (argc > 2) {
    std::fprintf(stderr, "error: usage: embed-scheduler [LEVEL]\n");
    return 1;
  }
  if (argc == 2) {
    auto loaded = tarn::load_level(argv[1]);
    if (!loaded) {
      std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
      return 1;
    }
    const tarn::Level& level = loaded->level;
    surfaces = tarn::reflect::reflective_surfaces(level, kViewPx);
    rig = tarn::frame_whole_terrain(level.terrain, tarn::kDefaultFovYDeg, kAspect);
    far_m = tarn::far_plane_for(level.terrain);
  } else {
    surfaces = {pond(1, 2.0f, -40, -10, -20, 10), pond(2, 2.0f, 20, -10, 40, 10),
                pond(3, 6.0f, -10, 30, 10, 50), pond(4, 0.5f, -60, -60, -45, -45, 0.5f)};
    rig.target_m = {0.0f, 2.0f, 0.0f};
    rig.pitch_rad = 0.35f;
    rig.distance_m = 80.0f;
  }

  // The schedule: graded, two captures a frame and 12 ms of predicted capture time at most.
  tarn::reflect::ScheduleOptions options;
  options.policy = tarn::SchedulePolicy::kGraded;
  options.budget = {.captures_per_frame = 2, .budget_ms = 12.0};
  tarn::reflect::ReflectionScheduler scheduler;

  std::printf(
      "embed-scheduler with tarn %s: %zu surfaces, %d frames of %.4f s, %d captures and "
      "%.1f ms a frame\n",
      tarn::kVersion, surfaces.size(), kFrames, kFrameS, options.budget.captures_per_frame,
      options.budget.budget_ms);
  std::map<int, int> captures_per_group;
  const float start_yaw_rad = rig.yaw_rad;
  for (int frame = 0; frame < kFrames; ++frame) {
    const double now_s = frame * kFrameS;
    // 1. This frame's camera (a renderer's input handling would move it).
    rig.yaw_rad = start_yaw_rad + float(now_s * 2.0 * 3.14159265358979 / 6.0);
    const tarn::CameraState camera = rig.camera(tarn::kDefaultFovYDeg, kAspect, far_m);

    // 2. The plan: the camera, the surfaces as they are now (bounds, planes, importance,
    //    capture sizes; visible_px too when the renderer measures it), the options, the time.
    const tarn::reflect::CapturePlan plan =
        scheduler.plan(camera, std::span(surfaces), options, now_s);

    // 3. Render the captures it chose (mirrored in each group's plane) and report their cost.
    double reported_ms = 0.0;
    for (int group_id : plan.captured_groups) {
      double px = 0.0;
      for (const tarn::reflect::GroupPlan& group : plan.groups) {
        if (group.id != group_id) continue;
        for (const tarn::reflect::ReflectiveSurface& surface : surfaces) {
          for (int id : group.surface_ids) {
            if (surface.id == id && surface.capture_px > px) px = surface.capture_px;
          }
        }
      }
      const double ms = simulated_capture_ms(px);
      scheduler.report_capture_ms(group_id, ms);
      reported_ms += ms;
      ++captures_per_group[group_id];
    }

    // 4. Draw the water: each surface blends its group's two latest captures by blend.w.
    std::printf("frame %d t=%.3f captured=%s predicted_ms=%.3f reported_ms=%.3f\n", frame, now_s,
                joined(plan.captured_groups).c_str(), plan.predicted_ms, reported_ms);
    for (const tarn::reflect::GroupPlan& group : plan.groups) {
      std::printf("  group %d surfaces=%s %s grade=%.3f priority=%.3f w=%.2f%s\n", group.id,
                  joined(group.surface_ids).c_str(), group.visible ? "visible" : "hidden",
                  group.grade, group.priority, group.blend.w, group.captured ? " captured" : "");
    }
  }
  std::printf("summary: %d frames, captures per group:", kFrames);
  for (const auto& [group, count] : captures_per_group)
    std::printf(" %d:%d", group, count);
  std::printf("\n");
  return 0;
}
