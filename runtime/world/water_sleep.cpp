#include "world/water_sleep.h"

#include <algorithm>
#include <numeric>

#include "reflect/view_geometry.h"

namespace tarn::world {

namespace {
// How far waves stand above and below the still level in the box that is tested against the
// view: a surface whose crests might show is counted in view.
constexpr float kWaveHeadroomM = 5.0f;
}  // namespace

SleepDecision decide_sleep(std::span<const SleepCandidate> surfaces, const CameraState& camera,
                           double time_s, const SimulationSettings& settings) {
  const size_t n = surfaces.size();
  SleepDecision decision;
  decision.awake.assign(n, false);
  decision.last_in_view_s.resize(n);
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(camera.view_projection());
  std::vector<float> distance_m(n);
  std::vector<size_t> wanted;
  for (size_t k = 0; k < n; ++k) {
    const SleepCandidate& s = surfaces[k];
    const reflect::Box box{{s.outer_m.x, s.level_m - kWaveHeadroomM, s.outer_m.y},
                           {s.outer_m.z, s.level_m + kWaveHeadroomM, s.outer_m.w}};
    distance_m[k] = reflect::distance_to_box_m(camera.position_m, box);
    const bool in_view = reflect::box_intersects_frustum(planes, box);
    decision.last_in_view_s[k] = in_view ? time_s : s.last_in_view_s;
    const double reach_m = settings.wake_distance_m * (s.awake ? kSleepDistanceFactor : 1.0);
    const bool recently_in_view =
        in_view || (s.awake && time_s - s.last_in_view_s <= kOutOfViewGraceS);
    if (distance_m[k] <= reach_m && recently_in_view) wanted.push_back(k);
  }
  // Nearest first; ties by index, so the decision does not depend on the sort.
  std::stable_sort(wanted.begin(), wanted.end(),
                   [&](size_t a, size_t b) { return distance_m[a] < distance_m[b]; });
  const long long budget = settings.max_cells_per_step;
  for (const size_t k : wanted) {
    const long long cells = surfaces[k].cells;
    if (budget > 0 && decision.awake_cells > 0 && decision.awake_cells + cells > budget)
      continue;  // a smaller one further away may still fit
    decision.awake[k] = true;
    decision.awake_cells += cells;
  }
  return decision;
}

}  // namespace tarn::world
