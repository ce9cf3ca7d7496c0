#pragma once
// Which water surfaces are stepped: the sleeping rule of docs/simulation.md ("Sleeping
// surfaces"), as a pure function of the surfaces' boxes, their previous state, a camera and
// the time, all passed in as values. A sleeping surface keeps its state (heights, velocities,
// ripples) and is not stepped; it is drawn as still water with detail normals only, and wakes
// where it left off.

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "level/level.h"

namespace tarn::world {

// An awake surface sleeps only once it is this much farther than the wake distance, so a
// camera at the boundary does not make it toggle every frame.
inline constexpr double kSleepDistanceFactor = 1.25;
// An awake surface that leaves the view sleeps only after this long out of it, so turning
// the camera round and back does not freeze the water behind it.
inline constexpr double kOutOfViewGraceS = 2.0;

struct SleepCandidate {
  glm::vec4 outer_m{0.0f};      // world x0, z0, x1, z1 of the drawn grid
  float level_m = 0.0f;         // its still level
  long long cells = 0;          // cells of its simulation grid (what a step costs)
  bool awake = true;            // its state before this decision
  double last_in_view_s = 0.0;  // when it was last in view (or woken)
};

struct SleepDecision {
  std::vector<bool> awake;             // per candidate
  std::vector<double> last_in_view_s;  // per candidate, to pass back in next time
  long long awake_cells = 0;           // cells the awake surfaces step together
};

// The rule, in order:
// 1. distance d from the camera to the surface's box (its grid's extent, a few metres of wave
//    height up and down; 0 inside it); in view when the box meets the camera's frustum;
// 2. a surface wants to be awake when d <= wake_distance_m (kSleepDistanceFactor times that
//    for one already awake) and it is in view, or was within the last kOutOfViewGraceS;
// 3. the budget: of those, nearest first, surfaces are woken while their cells fit in
//    max_cells_per_step (0 = no budget); the nearest one is always awake, whatever its size,
//    so the water in front of the camera never freezes.
SleepDecision decide_sleep(std::span<const SleepCandidate> surfaces, const CameraState& camera,
                           double time_s, const SimulationSettings& settings);

}  // namespace tarn::world
