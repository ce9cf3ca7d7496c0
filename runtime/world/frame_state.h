#pragma once
// What one view of the world looks like this frame, as plain data for the renderer to draw:
// the camera and time, the reflection plan with the captures to make (each group's plane and
// capture scale), the water surfaces with their heights, the props' poses and the GPU water's
// due work. The renderer draws it and decides nothing; it hands back what it measured
// (FrameReport) for the world's scheduler.

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "level/level.h"
#include "reflect/reflection_scheduler.h"
#include "world/water_simulation.h"

namespace tarn::world {

// Views are told apart by a number the caller picks (the viewer's window, the editor's
// viewport, one per policy in a benchmark): each has its own scheduler state, and the renderer
// keeps each one's captures apart.
using ViewId = int;

// A reflection capture to make now: render the view mirrored in `plane`, at `scale` times the
// view's resolution (the finest any of the group's surfaces asks for).
struct CaptureRequest {
  int group = 0;
  uint64_t sequence = 0;  // the capture's number in the plan (Capture::sequence)
  glm::vec4 plane{0.0f, 1.0f, 0.0f, 0.0f};
  double scale = 0.5;
};

struct FrameState {
  ViewId view = 0;
  uint64_t frame_index =
      0;  // 0, 1, 2, ... per view: what measurements of this frame are tagged with
  // Count each surface's water pixels that pass the depth test (GPU occlusion queries) and hand
  // them back in a later FrameReport: the world plans with them (World::set_measured_occlusion).
  bool measure_visible_px = false;
  CameraState camera;
  double time_s =
      0.0;  // the frame's time: captures are stamped with it, the shading animates by it
  RenderSettings render;
  // The surface whose water holds the eye (level/underwater.h), if any: it is drawn from
  // below and the scene fogged with its fog when render.effects.underwater is on.
  std::optional<int> eye_surface;
  reflect::CapturePlan plan;             // this frame's plan (what traces and overlays show)
  std::vector<CaptureRequest> captures;  // plan.captured_groups to render, none with reflection off
  // The water: surfaces(), and for each its heights through display_heights / heights_version.
  // Non-const: heights with wake ripples are computed when first asked for.
  WaterSimulation* water = nullptr;
  const WaterMask* mask = nullptr;    // the level's water mask (the shader cuts water to it)
  uint64_t mask_version = 0;          // changes whenever the mask does
  const FlowMap* flow = nullptr;      // the level's flow map (empty: all water still)
  uint64_t flow_version = 0;          // changes whenever the flow map does
  GpuWork gpu_work;                   // for wave surfaces simulated on the GPU
  std::vector<glm::mat4> prop_poses;  // per level prop: asset frame to world, scale included
};

// One frame's occlusion measurement: per surface id, its water pixels that passed the depth
// test in the main pass (a surface the renderer culled from the view is absent: none).
struct MeasuredVisiblePx {
  uint64_t frame_index = 0;  // the frame measured (FrameState::frame_index)
  std::map<int, double> px_by_surface;
};

// What the renderer measured while drawing frames, for the world's scheduler.
struct FrameReport {
  std::vector<std::pair<int, double>> capture_gpu_ms;  // (group, GPU ms) of finished captures
  // The visible water pixels of an earlier frame (the one before this, read without waiting
  // unless the renderer is told to), if they were asked for and have arrived.
  std::optional<MeasuredVisiblePx> visible_px;
};

}  // namespace tarn::world
