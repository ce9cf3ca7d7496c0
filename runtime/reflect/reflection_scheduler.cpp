#include "reflect/reflection_scheduler.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <map>
#include <numeric>

#include "reflect/capture_sharing.h"
#include "reflect/view_geometry.h"

namespace tarn::reflect {

namespace {

constexpr int kIntervalHistory = 4;  // recent capture intervals, the shortest predicts the next

// What the scheduler remembers about a group from frame to frame.
struct GroupState {
  glm::vec4 plane{0.0f};
  double priority = 0.0;
  std::optional<Capture> a;
  std::optional<Capture> b;
  bool b_alone = false;  // b was made with nothing to blend from (header: Blend)
  bool out_of_view_since_b = false;
  bool scene_changed_since_b = false;
  double capture_px = 0.0;     // of the last plan, to learn a cost per pixel from reports
  glm::vec3 eye_at_a_m{0.0f};  // camera when a was captured, for the blend's parallax
  glm::vec3 eye_at_b_m{0.0f};  // camera when b was captured, for the motion term
  glm::vec3 forward_at_b{0.0f};
  std::array<double, kIntervalHistory> intervals_s{};  // ring of recent capture intervals
  int interval_count = 0;
  int next_interval = 0;

  // Whether what the group would show now is not this scene as it was lately seen: no capture,
  // the scene rebuilt since b, or b older than blend_max_age_s of a group out of view since.
  // Such a group is urgent (header: Selection) and its next capture is shown at once.
  bool shows_nothing_recent(double now_s, double blend_max_age_s) const {
    if (!b || scene_changed_since_b) return true;
    return out_of_view_since_b && now_s - b->time_s > blend_max_age_s;
  }

  // Whether a capture made now has nothing to blend from (see the header's Blend).
  bool nothing_to_blend_from(double now_s, double blend_max_age_s) const {
    // The clock has not moved: a blend would never start.
    return shows_nothing_recent(now_s, blend_max_age_s) || now_s <= b->time_s;
  }

  void record_capture(const CameraState& camera, glm::vec3 forward, double now_s, uint64_t sequence,
                      double blend_max_age_s) {
    b_alone = nothing_to_blend_from(now_s, blend_max_age_s);
    const bool clock_moved = !b || now_s > b->time_s;
    a = b;
    b = Capture{now_s, camera.view_projection(), sequence};
    out_of_view_since_b = false;
    scene_changed_since_b = false;
    // A paused clock's captures are no interval: zeros would make T = 0 (no blending) for the
    // next four captures once the clock runs again.
    if (a && clock_moved) {
      intervals_s[static_cast<size_t>(next_interval)] = b->time_s - a->time_s;
      next_interval = (next_interval + 1) % kIntervalHistory;
      interval_count = std::min(interval_count + 1, kIntervalHistory);
    }
    eye_at_a_m = eye_at_b_m;
    eye_at_b_m = camera.position_m;
    forward_at_b = forward;
    priority = 0.0;
  }

  double shortest_interval_s() const {
    double shortest = intervals_s[0];
    for (int i = 1; i < interval_count; ++i)
      shortest = std::min(shortest, intervals_s[static_cast<size_t>(i)]);
    return shortest;
  }
};

// One group of this frame, while the plan is worked out.
struct FrameGroup {
  int id = 0;
  glm::vec4 plane{0.0f};
  std::vector<size_t> members;  // indices into the input surfaces, ascending surface id
  bool visible = false;
  double distance_m = 0.0;  // to the nearest visible surface
  double area = 0.0;        // screen fraction of its visible surfaces' bounds, at most 1
  double terms = 0.0;       // importance times the weighted distance, angle, staleness, motion
  double grade = 0.0;
  double predicted_ms = 0.0;
  bool captured = false;
  GroupState* state = nullptr;
};

glm::vec4 normalised_plane(const glm::vec4& plane) {
  const float length = glm::length(glm::vec3(plane));
  assert(length > 0.0f && "reflective surface plane needs a non-zero normal");
  return plane / length;
}

glm::vec3 unit_or(glm::vec3 v, glm::vec3 fallback) {
  const float length = glm::length(v);
  return length > 0.0f ? v / length : fallback;
}

double clamp01(double x) {
  return std::clamp(x, 0.0, 1.0);
}

// Takes groups in `order` while they fit the budget; see the header for the rules.
std::vector<size_t> fit_budget(const std::vector<size_t>& order,
                               const std::vector<FrameGroup>& groups, const Budget& budget) {
  std::vector<size_t> chosen;
  double spent_ms = 0.0;
  for (size_t index : order) {
    if (static_cast<int>(chosen.size()) >= budget.captures_per_frame) break;
    const double cost_ms = groups[index].predicted_ms;
    if (budget.budget_ms > 0.0 && !chosen.empty() && spent_ms + cost_ms > budget.budget_ms) break;
    chosen.push_back(index);
    spent_ms += cost_ms;
  }
  return chosen;
}

// Near-level sharing (header: Sharing): per group, the index of the group whose capture it
// shows. Sharers are served this frame: their priority is reset as a capture would.
std::vector<size_t> share_captures(std::vector<FrameGroup>& groups, const CameraState& camera,
                                   glm::ivec2 view_px, const ScheduleOptions& options,
                                   const SchedulerTuning& tuning) {
  std::vector<SharingCandidate> candidates;
  std::vector<size_t> candidate_group;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    if (!groups[gi].visible) continue;
    candidates.push_back(
        {groups[gi].id, groups[gi].plane, groups[gi].distance_m, groups[gi].state->b.has_value()});
    candidate_group.push_back(gi);
  }
  const std::vector<size_t> chosen = choose_capture_sources(
      candidates, options.share_px, focal_length_px(camera.projection(), view_px.y),
      tuning.coplanar_angle_deg);
  std::vector<size_t> source(groups.size());
  std::iota(source.begin(), source.end(), size_t{0});
  for (size_t k = 0; k < chosen.size(); ++k) {
    if (chosen[k] == k) continue;
    source[candidate_group[k]] = candidate_group[chosen[k]];
    groups[candidate_group[k]].state->priority = 0.0;
  }
  return source;
}

}  // namespace

ScheduleOptions options_from(const ScheduleSettings& settings) {
  ScheduleOptions options;
  options.policy = settings.policy;
  options.budget.captures_per_frame = settings.captures_per_frame;
  options.budget.budget_ms = settings.budget_ms;
  options.weights.distance = settings.weights.distance;
  options.weights.angle = settings.weights.angle;
  options.weights.area = settings.weights.area;
  options.weights.staleness = settings.weights.staleness;
  options.interpolate = settings.interpolate;
  options.share_px = settings.share_px;
  return options;
}

struct ReflectionScheduler::State {
  SchedulerTuning tuning;
  std::map<int, GroupState> groups;  // by group id
  std::map<int, double> cost_ms;     // moving average of measured capture ms, by group id
  std::optional<double> last_now_s;
  std::optional<int> round_robin_last;     // group id round-robin captured last
  std::optional<double> ms_per_px;         // moving average over measured captures of ms / pixels
  std::map<int, uint32_t> outside_frames;  // by surface id: bit k = failed frustum/plane k+1 ago
  uint64_t last_sequence = 0;              // of the latest capture made
};

ReflectionScheduler::ReflectionScheduler(SchedulerTuning tuning)
    : state_(std::make_unique<State>()) {
  state_->tuning = tuning;
}

ReflectionScheduler::~ReflectionScheduler() = default;
ReflectionScheduler::ReflectionScheduler(ReflectionScheduler&&) noexcept = default;
ReflectionScheduler& ReflectionScheduler::operator=(ReflectionScheduler&&) noexcept = default;

void ReflectionScheduler::report_capture_ms(int group, double ms) {
  if (!std::isfinite(ms) || ms < 0.0) return;
  State& s = *state_;
  auto [it, inserted] = s.cost_ms.try_emplace(group, ms);
  if (!inserted) it->second += s.tuning.cost_smoothing * (ms - it->second);
  const auto g = s.groups.find(group);
  if (g == s.groups.end() || g->second.capture_px <= 0.0) return;
  const double rate = ms / g->second.capture_px;
  if (!s.ms_per_px) {
    s.ms_per_px = rate;
  } else {
    *s.ms_per_px += s.tuning.cost_smoothing * (rate - *s.ms_per_px);
  }
}

void ReflectionScheduler::scene_changed() {
  for (auto& [id, group] : state_->groups)
    group.scene_changed_since_b = true;
}

CapturePlan ReflectionScheduler::plan(const CameraState& camera,
                                      std::span<const ReflectiveSurface> surfaces,
                                      const ScheduleOptions& options, double now_s,
                                      glm::ivec2 view_px) {
  State& s = *state_;
  const SchedulerTuning& tuning = s.tuning;
  assert(options.budget.captures_per_frame >= 0);

  double frame_s = tuning.default_frame_s;
  if (s.last_now_s && now_s > *s.last_now_s) frame_s = now_s - *s.last_now_s;
  s.last_now_s = now_s;

  // Coplanar groups, built in surface id order so the result does not depend on input order.
  std::vector<glm::vec4> planes(surfaces.size());
  std::vector<size_t> by_id(surfaces.size());
  for (size_t i = 0; i < surfaces.size(); ++i)
    planes[i] = normalised_plane(surfaces[i].plane);
  std::iota(by_id.begin(), by_id.end(), size_t{0});
  std::sort(by_id.begin(), by_id.end(),
            [&](size_t x, size_t y) { return surfaces[x].id < surfaces[y].id; });
  std::vector<FrameGroup> groups;
  std::vector<size_t> group_of(surfaces.size());
  for (size_t k = 0; k < by_id.size(); ++k) {
    const size_t i = by_id[k];
    assert((k == 0 || surfaces[by_id[k - 1]].id != surfaces[i].id) && "surface ids must be unique");
    auto joins = [&](const FrameGroup& g) {
      return planes_agree(g.plane, planes[i], tuning.coplanar_angle_deg, tuning.coplanar_offset_m);
    };
    auto found = std::find_if(groups.begin(), groups.end(), joins);
    if (found == groups.end()) {
      FrameGroup g;
      g.id = surfaces[i].id;
      g.plane = planes[i];
      groups.push_back(std::move(g));
      found = groups.end() - 1;
    }
    found->members.push_back(i);
    group_of[i] = static_cast<size_t>(found - groups.begin());
  }

  // Carry state over by group id; a group whose plane has moved starts afresh (its captures
  // mirror the old plane), and groups no longer present are forgotten.
  std::map<int, GroupState> kept;
  for (FrameGroup& g : groups) {
    auto old = s.groups.find(g.id);
    GroupState state;
    if (old != s.groups.end() && planes_agree(old->second.plane, g.plane, tuning.coplanar_angle_deg,
                                              tuning.coplanar_offset_m)) {
      state = old->second;
    }
    state.plane = g.plane;
    kept[g.id] = state;
  }
  s.groups = std::move(kept);
  for (FrameGroup& g : groups)
    g.state = &s.groups.at(g.id);

  // Visibility and grades.
  const glm::mat4 view_projection = camera.view_projection();
  const std::array<glm::vec4, 6> frustum = frustum_planes(view_projection);
  const glm::vec3 eye = camera.position_m;
  const glm::vec3 forward = unit_or(camera.forward, glm::vec3(0.0f, 0.0f, -1.0f));
  std::vector<bool> surface_visible(surfaces.size(), false);
  std::map<int, uint32_t> outside_frames;
  const int lag = std::clamp(tuning.occlusion_lag_frames, 0, 16);
  const uint32_t lag_mask = lag > 0 ? (uint32_t{1} << lag) - 1 : 0;
  const GradeWeights& weights = options.weights;
  const bool any_visible_px =
      std::any_of(surfaces.begin(), surfaces.end(),
                  [](const ReflectiveSurface& r) { return r.visible_px.has_value(); });
  // An eye in a surface's water sees out only upwards, through that surface from below: no
  // view ray meets the upper side of any surface, its own, a lower one or a higher one.
  const bool eye_in_water = std::any_of(surfaces.begin(), surfaces.end(),
                                        [](const ReflectiveSurface& r) { return r.holds_eye; });
  int visible_groups = 0;
  for (FrameGroup& g : groups) {
    double nearest_m = 0.0;
    double best_angle = 0.0;
    double area = 0.0;
    double importance = 0.0;
    for (size_t i : g.members) {
      const ReflectiveSurface& surface = surfaces[i];
      const Box box{glm::min(surface.bounds_min_m, surface.bounds_max_m),
                    glm::max(surface.bounds_min_m, surface.bounds_max_m)};
      const auto was_outside = s.outside_frames.find(surface.id);
      const uint32_t history = was_outside != s.outside_frames.end() ? was_outside->second : 0;
      const bool in_view = !eye_in_water && height_above_plane_m(planes[i], eye) > 0.0f &&
                           box_intersects_frustum(frustum, box);
      outside_frames[surface.id] = (history << 1) | (in_view ? 0u : 1u);
      if (!in_view) continue;
      const bool retest = (history & lag_mask) != 0;
      if (surface.visible_px && !(*surface.visible_px > 0.0) && !retest) continue;
      surface_visible[i] = true;
      const double r_m = distance_to_box_m(eye, box);
      const glm::vec3 to_centre = 0.5f * (box.min_m + box.max_m) - eye;
      const float to_centre_m = glm::length(to_centre);
      const double cos_theta = to_centre_m > 0.0f
                                   ? std::abs(glm::dot(glm::vec3(planes[i]), to_centre)) /
                                         static_cast<double>(to_centre_m)
                                   : 1.0;
      nearest_m = g.visible ? std::min(nearest_m, r_m) : r_m;
      best_angle = std::max(best_angle, clamp01(1.0 - cos_theta));
      area += surface.visible_px ? std::max(*surface.visible_px, 0.0)
                                 : static_cast<double>(screen_fraction(view_projection, box));
      importance = std::max(importance, static_cast<double>(surface.importance));
      g.visible = true;
    }
    double capture_px = 0.0;
    for (size_t i : g.members)
      capture_px = std::max(capture_px, surfaces[i].capture_px);
    g.state->capture_px = capture_px;
    auto cost = s.cost_ms.find(g.id);
    if (cost != s.cost_ms.end()) {
      g.predicted_ms = cost->second;
    } else if (capture_px > 0.0) {
      g.predicted_ms =
          capture_px * s.ms_per_px.value_or(tuning.default_capture_ms_per_megapixel * 1e-6);
    } else {
      g.predicted_ms = tuning.unmeasured_capture_ms;
    }
    if (!g.visible) {
      g.state->out_of_view_since_b = true;
      continue;
    }
    ++visible_groups;
    g.distance_m = nearest_m;

    const GroupState& state = *g.state;
    double staleness = 1.0;
    double motion = 1.0;
    if (state.b) {
      staleness = clamp01((now_s - state.b->time_s) / tuning.staleness_scale_s);
      const double moved_m = glm::length(eye - state.eye_at_b_m);
      const double turned_rad = std::acos(
          std::clamp(static_cast<double>(glm::dot(forward, state.forward_at_b)), -1.0, 1.0));
      motion = clamp01(moved_m / tuning.motion_scale_m + turned_rad / tuning.motion_scale_rad);
    }
    const double distance = 1.0 / (1.0 + nearest_m / tuning.distance_scale_m);
    g.area = any_visible_px ? area : std::min(1.0, area);
    g.terms = importance * (weights.distance * distance + weights.angle * best_angle +
                            weights.staleness * staleness + weights.motion * motion);
  }
  s.outside_frames = std::move(outside_frames);
  // Area scales the other terms, relative to the largest visible group, to the power
  // 0.75 * w_area: with priorities growing by the grade, a group is captured about as often as
  // its grade. An error that grows with age over N pixels is best traded at capture rates in
  // proportion to sqrt(N) (the square-root rule, power 0.5); near water also changes faster
  // as the camera moves, and on terraces 0.75 measured best (tarn-bench reflections: 1.2 dB
  // over the additive area term of before, popping still a third of no-interp's).
  // The floor keeps tiny far water from waiting for ever. w_area = 0 leaves area out.
  double largest_area = 0.0;
  for (const FrameGroup& g : groups) {
    if (g.visible) largest_area = std::max(largest_area, g.area);
  }
  for (FrameGroup& g : groups) {
    if (!g.visible) continue;
    const double relative_area = largest_area > 0.0 ? g.area / largest_area : 1.0;
    g.grade =
        g.terms * std::max(std::pow(relative_area, 0.75 * weights.area), tuning.min_area_factor);
    g.state->priority += std::max(g.grade, tuning.min_grade);
  }

  const std::vector<size_t> source = share_captures(groups, camera, view_px, options, tuning);

  // Selection, among the groups that show their own captures.
  std::vector<size_t> visible;  // indices into groups, ascending id
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    if (groups[gi].visible && source[gi] == gi) visible.push_back(gi);
  }
  std::vector<size_t> chosen;
  switch (options.policy) {
    case SchedulePolicy::kEveryFrame:
      chosen = visible;
      break;
    case SchedulePolicy::kGraded: {
      // Urgent groups (water in view showing the sky or a long-stale view) first, then by
      // priority; see the header's Selection.
      std::vector<size_t> order = visible;
      std::vector<char> urgent(groups.size(), 0);
      for (size_t gi : visible)
        urgent[gi] = groups[gi].state->shows_nothing_recent(now_s, tuning.blend_max_age_s);
      std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        if (urgent[x] != urgent[y]) return urgent[x] > urgent[y];
        return groups[x].state->priority > groups[y].state->priority;
      });
      chosen = fit_budget(order, groups, options.budget);
      break;
    }
    case SchedulePolicy::kNearest: {
      std::vector<size_t> order = visible;
      std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
        return groups[x].distance_m < groups[y].distance_m;
      });
      chosen = fit_budget(order, groups, options.budget);
      break;
    }
    case SchedulePolicy::kRoundRobin: {
      auto start = visible.begin();
      if (s.round_robin_last) {
        start = std::find_if(visible.begin(), visible.end(),
                             [&](size_t gi) { return groups[gi].id > *s.round_robin_last; });
      }
      std::vector<size_t> order(start, visible.end());
      order.insert(order.end(), visible.begin(), start);
      chosen = fit_budget(order, groups, options.budget);
      if (!chosen.empty()) s.round_robin_last = groups[chosen.back()].id;
      break;
    }
  }

  CapturePlan plan;
  for (size_t gi : chosen) {
    FrameGroup& g = groups[gi];
    g.captured = true;
    g.state->record_capture(camera, forward, now_s, ++s.last_sequence, tuning.blend_max_age_s);
    plan.captured_groups.push_back(g.id);
    plan.predicted_ms += g.predicted_ms;
  }

  // Blend states, after this frame's captures.
  int per_frame = options.policy == SchedulePolicy::kEveryFrame
                      ? visible_groups
                      : std::min(options.budget.captures_per_frame, visible_groups);
  per_frame = std::max(per_frame, 1);
  const double default_interval_s = frame_s * std::max(visible_groups, 1) / per_frame;
  const double focal_px = view_px.y > 0 ? focal_length_px(camera.projection(), view_px.y) : 0.0;
  std::vector<BlendState> blends(groups.size());
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const GroupState& state = *groups[gi].state;
    BlendState& blend = blends[gi];
    blend.a = state.a;
    blend.b = state.b;
    blend.interval_s = state.interval_count > 0 ? state.shortest_interval_s() : default_interval_s;
    blend.b_alone = state.b && state.b_alone;
    if (!state.b) {
      blend.w = 0.0;
    } else if (!options.interpolate || state.b_alone) {
      blend.w = 1.0;
    } else {
      const double ramp =
          blend.interval_s > 0.0 ? clamp01((now_s - state.b->time_s) / blend.interval_s) : 1.0;
      const double start_w = clamp01(tuning.blend_start_w);
      blend.w = start_w + (1.0 - start_w) * ramp;
      // A seen from here is off by the eye's move since it was taken, seen at the group's
      // distance: past blend_parallax_px that error is worse than the pop it would hide, so
      // the blend moves on to B as fast as the camera leaves A's eye.
      if (focal_px > 0.0 && tuning.blend_parallax_px > 0.0 && groups[gi].visible) {
        const double moved_m = glm::length(camera.position_m - state.eye_at_a_m);
        const double parallax_px = focal_px * moved_m / std::max(groups[gi].distance_m, 1.0);
        blend.w = std::max(blend.w, clamp01(parallax_px / tuning.blend_parallax_px - 1.0));
      }
    }
  }

  plan.groups.reserve(groups.size());
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const FrameGroup& g = groups[gi];
    GroupPlan out;
    out.id = g.id;
    out.source = groups[source[gi]].id;
    out.plane = g.plane;
    for (size_t i : g.members)
      out.surface_ids.push_back(surfaces[i].id);
    out.visible = g.visible;
    out.captured = g.captured;
    out.grade = g.grade;
    out.priority = g.state->priority;
    out.predicted_ms = g.predicted_ms;
    out.blend = blends[source[gi]];
    plan.groups.push_back(std::move(out));
  }
  plan.surfaces.reserve(surfaces.size());
  for (size_t i = 0; i < surfaces.size(); ++i) {
    const GroupPlan& g = plan.groups[group_of[i]];
    SurfacePlan out;
    out.id = surfaces[i].id;
    out.group = g.id;
    out.source = g.source;
    out.visible = surface_visible[i];
    out.grade = g.grade;
    out.priority = g.priority;
    out.blend = g.blend;
    out.visible_px = surfaces[i].visible_px;
    out.holds_eye = surfaces[i].holds_eye;
    plan.surfaces.push_back(std::move(out));
  }
  return plan;
}

}  // namespace tarn::reflect
