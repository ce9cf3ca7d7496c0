#pragma once
// The reflection scheduler: which planar reflections to re-render this frame, and how the water
// shader blends the two latest captures of each surface. Pure data in, plain data out (in the
// spirit of ImGui's ImDrawData): camera, surfaces, budget and time come in as values, a
// CapturePlan goes out, the renderer draws it and decides nothing. No clocks, no randomness, no
// hash-order iteration: the same sequence of calls gives the same plans, bit for bit.
//
// Using it from a renderer (installed as tarn::reflect, find_package(tarn); a whole loop is
// examples/embed-scheduler/main.cpp). One ReflectionScheduler per view, kept across frames
// (it holds each group's priority, captures and cost history). Each frame:
//   1. Report in: call plan(camera, surfaces, options, now_s) with
//      - camera: the view's CameraState this frame (position, direction, fov, aspect, near, far);
//      - surfaces: every reflective surface as it is now, a ReflectiveSurface each: a unique
//        id, its plane (n, d), its axis-aligned bounds in metres, importance, capture_px (the
//        pixels of its capture target, so captures not measured yet are priced) and, when the
//        renderer measures it, visible_px (its water pixels that passed the depth test);
//        reflective_surfaces() makes them from a tarn level;
//      - options: the policy and the budget (captures per frame, predicted ms per frame);
//      - now_s: the frame's time in seconds, never decreasing.
//   2. Get back a CapturePlan: captured_groups, the groups to re-render now, most urgent
//      first, within the budget; per group (groups) its surfaces, the plane to mirror in, its
//      grade and priority, and its BlendState; per input surface (surfaces, same order) its
//      group and BlendState. Render each captured group's reflection (the main camera
//      mirrored in the group's plane) into the slot of its blend.b's sequence number, keep
//      the slot of blend.a, and draw each surface's water as mix(capture a, capture b,
//      blend.w) (no a: the sky; no b: no reflection yet).
//   3. Report back: report_capture_ms(group, ms) with each capture's measured GPU time,
//      whenever it arrives (a timer query a few frames late is fine), so the cost model's
//      predictions, and with them the ms budget, follow the real costs. After a change that
//      makes old captures wrong (a new level), call scene_changed().
//
// The model (2008 thesis §3.1.1 and §2.7, extended):
// - Groups. Surfaces whose planes agree (normals within coplanar_angle_deg, d within
//   coplanar_offset_m) share one capture. Surfaces are taken in id order; each joins the first
//   group whose first (smallest-id) surface's plane it agrees with, or starts a new group. A
//   group's id is its smallest surface id. Comparing with the first surface, not with any
//   member, keeps near-coplanar chains from drifting.
// - Visibility. A surface is visible when its bounds meet the view frustum, the eye is above
//   its plane (n·eye + d > 0), the eye is in no surface's water (holds_eye: from under a
//   surface the eye sees out only upwards through it, from below, so no view ray meets the
//   upper side of any surface and no planar capture would be shown; 2008 thesis §5.1 assumed
//   the eye above every plane), and, when its visible_px is given (occlusion: the water pixels
//   that pass the depth test, measured by GPU queries or estimated from the heightmap,
//   reflect/occlusion.h), visible_px > 0. Re-test: measurements made occlusion_lag_frames
//   late cannot see water that has just come into the frustum, so a surface that failed the
//   frustum or plane test in one of the last occlusion_lag_frames frames counts as visible
//   whatever its visible_px (0 lag, the CPU estimate of this very frame, needs none). A group
//   is visible when any of its surfaces is. Invisible groups get grade 0, keep their priority
//   unchanged and are never captured.
// - Grade of a visible group, over its visible surfaces, each term in [0, 1]:
//     distance  = 1 / (1 + r / distance_scale_m), r = eye to the nearest point of the bounds
//     angle     = 1 - |cos θ|, θ between the plane normal and the ray from the eye to the bounds'
//                 centre: grazing views get more (Fresnel makes water mostly reflection there,
//                 mostly refraction at steep views); linear rather than Schlick's fifth power so
//                 steep views keep a useful share
//     area      = screen fraction of the bounds' projected rectangle, summed, at most 1,
//                 relative to the largest visible group's; with visible_px given, the summed
//                 visible_px instead (relative too; give it for every surface or none)
//     staleness = min(1, (now - t_last_capture) / staleness_scale_s); 1 before any capture
//     motion    = min(1, moved_m / motion_scale_m + turned_rad / motion_scale_rad), the camera's
//                 change since the group's last capture; 1 before any capture
//   grade = importance * (w_distance*distance + w_angle*angle + w_staleness*staleness
//                         + w_motion*motion) * max(area^(0.75 * w_area), min_area_factor)
//   Area scales the rest rather than adding to it: a group is captured about as often as its
//   grade, and capture rates close to the square-root rule in screen area minimise the error
//   over the water's pixels (0.75 measured best on terraces, see the .cpp). The floor keeps
//   tiny far water refreshing within a bounded number of frames.
//   distance and angle take the best visible surface, importance the largest one.
// - Priority. Each frame a visible group's priority grows by max(grade, min_grade) (the floor
//   keeps every visible group from starving whatever the weights); the groups chosen for capture
//   are reset to 0. Reported priorities are after this frame's growth and reset.
// - Selection. graded: visible groups by priority, highest first, ties to the smaller id,
//   except that urgent groups go before all others (by priority among themselves). Urgent: a
//   visible group that has no capture, whose scene changed since its last capture
//   (scene_changed()), or that was out of view since its last capture and that capture is older
//   than blend_max_age_s: water that comes into view showing the sky or a long-stale view. So
//   water coming into view (visible_px turning > 0 after a second or more hidden) is captured
//   in the frame it appears, or, when more groups than captures_per_frame appear at once, as
//   soon as the budget allows; water back in view after a short absence keeps its recent
//   capture and its priority. nearest and round-robin have no urgency.
//   nearest: by distance, ties to the smaller id. round-robin: by id, starting after the group
//   it captured last, wrapping. All three take groups in that order while the count stays within
//   captures_per_frame and, if budget_ms > 0, the predicted cost sum within budget_ms; they stop
//   at the first group that does not fit (no skipping ahead, so an expensive urgent group is not
//   overtaken for ever). The first capture of a frame is always allowed when
//   captures_per_frame >= 1, so a group dearer than the whole budget still gets captured; the ms
//   budget is then exceeded by that one capture. every-frame: every visible group, budgets
//   ignored (the baseline: what engines do).
// - Cost model. Per group: an exponential moving average of the measured capture times given to
//   report_capture_ms (the first report seeds it). A group not measured yet is priced by its
//   capture's pixel count (ReflectiveSurface::capture_px, the largest of its surfaces'): times
//   a cost per pixel learned from every measured capture (the same moving average over
//   ms / capture_px, the first report seeds it), or before any measurement
//   default_capture_ms_per_megapixel. So the ms budget holds from the first frame: a level's
//   first plan does not take every group at a guessed 1 ms each. With no pixel count
//   (capture_px = 0) an unmeasured group costs unmeasured_capture_ms.
// - Blend. Each group keeps its two latest captures, A (older) and B (newer), each with a
//   sequence number (monotonic per scheduler, what the renderer keys its slots by: two captures
//   at one time are still told apart). The water shader shows mix(A, B, w) with
//   w = clamp((now - t_B) / T, 0, 1), T = the shortest of the group's last four capture
//   intervals, or, before it has one, frame time * visible groups / captures per frame. With
//   interpolate off w = 1 once B exists (newest only). The plan describes the state after this
//   frame's captures: a group captured now has t_B = now and w = 0, showing A, which it then
//   leaves for B over T, so a new capture never pops in (at the cost of showing each capture
//   about one interval late). T is the shortest interval, not the mean: a capture that comes
//   before the blend has reached B jumps by (1 - w)(B - A), and with the shortest the blend
//   has usually finished by then (pop_p99 in tarn-bench reflections 0.467 -> 0.380 on terraces).
//   A moving eye cuts the blend short: A seen from the eye now is off by about
//   focal_px * |eye - A's eye| / distance pixels (the group's nearest visible point), and
//   w = max(w, clamp(that / blend_parallax_px - 1, 0, 1)), so the blend starts leaving A at
//   blend_parallax_px of parallax and shows B alone at twice it (no view size: time alone).
//   Shown one interval late, a capture taken from an eye metres away is worse than the pop the
//   blend hides (docs/reflections.md: +10 dB on the many-pond drive), and so is one taken a
//   frame ago by a walking eye: at the default quarter pixel a capture made while the eye
//   moves is shown at once (w = 1 on its frame), and the time blend is left to a still or
//   nearly still eye, where A and B differ by what moved in the scene (props, the sky), not
//   by where they were seen from. The blend is for staleness, not for delaying fresh captures:
//   on terraces' walk, groups refreshed every frame or two showed each capture a frame late at
//   2 px (7.7 dB under no blend, popping 3.9x). blend_start_w (default 0) starts the time
//   blend part of the way to B: w = start + (1 - start) * clamp((now - t_B) / T, 0, 1).
//   Shown at once: a capture made when there is nothing to blend from shows B alone (w = 1,
//   b_alone) until the group's next capture. Nothing to blend from is: no earlier capture (the
//   group's first, or its state was lost: the plane moved, the group left the input); the
//   clock has not moved since B (a paused clock: a blend over time would never start, and
//   zero-length intervals are not recorded); the group was out of view since B and B is older
//   than blend_max_age_s (back in view after long: B shows another view, and nothing of the
//   group was on screen to keep continuous); or the scene changed since B (scene_changed(): a
//   rebuilt level). With no capture at all the sky fallback shows (w = 0, no A, no B).
// - Sharing (near-level surfaces, 2008 thesis §5.2; reflect/capture_sharing.h). A group whose
//   plane is parallel to another's (normals within coplanar_angle_deg) but at another height
//   may show that group's capture instead of its own. The error: with the plain lookup the
//   water at height h2 projects through a capture mirrored in the plane at h1, in which the
//   mirror image of everything reflected lies 2|h1 - h2| further along the normal; seen from
//   distance r that is about 2|h1 - h2| / r radians, times the projection's focal length in
//   pixels (projection[1][1] * view height / 2) on screen. r is the eye's distance to the
//   nearest point of the group's visible surfaces' bounds (the largest error over its water).
//   Each frame, after the grades: visible groups by that distance (nearest first, ties to the
//   smaller id) each show the first host (a group showing its own capture, taken in that order)
//   that is parallel, already has a capture and lies within options.share_px of it; otherwise
//   it is a host. A group showing another's capture (a sharer) is not captured this frame, its
//   priority is reset to 0 as if it were (it is served), and its surfaces' plans name the host
//   as their source and carry the host's blend state. The view's pixel height comes with the
//   plan (view_px); without it, or with share_px = 0, nothing is shared. A sharer that stops
//   sharing (the camera came near) shows its own captures again, old ones until the grade
//   picks it.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "level/level.h"

namespace tarn::reflect {

struct ReflectiveSurface {
  int id = 1;                    // unique; the level's surface id
  glm::vec4 plane{0, 1, 0, 0};   // (n, d), n·x + d = 0; water at level_m: (0, 1, 0, -level_m)
  glm::vec3 bounds_min_m{0.0f};  // axis-aligned bounds of the surface (flat in y is fine)
  glm::vec3 bounds_max_m{0.0f};
  float importance = 1.0f;  // grade multiplier, >= 0
  // Pixels of this surface's reflection capture target (width x height, capture_size_px in
  // level_surfaces.h); 0 = unknown. Prices captures not measured yet (see the cost model).
  double capture_px = 0.0;
  // Occlusion: this surface's water pixels that passed the depth test in the main view (a GPU
  // query) or the CPU estimate of them (OcclusionEstimate); empty = not known, visibility and
  // area from the bounds alone. 0 = hidden: not visible, never captured (but see the re-test).
  std::optional<double> visible_px;
  // The eye is under this surface, inside its water (level/underwater.h's
  // surface_holding_eye, set by the caller each frame, mark_surface_holding_eye): the water is
  // seen from below, where it mirrors the water itself, not what its planar capture holds.
  // While any surface holds the eye no surface is visible or captured, whatever visible_px.
  bool holds_eye = false;
};

struct Budget {
  int captures_per_frame = 2;  // >= 0
  double budget_ms = 0.0;      // predicted capture ms per frame; 0 = no time budget
  bool operator==(const Budget&) const = default;
};

struct GradeWeights {
  double distance = 1.0;
  double angle = 1.0;
  double area = 1.0;
  double staleness = 1.0;
  double motion = 1.0;
  bool operator==(const GradeWeights&) const = default;
};

struct ScheduleOptions {
  SchedulePolicy policy = SchedulePolicy::kGraded;
  Budget budget;
  GradeWeights weights;
  bool interpolate = true;
  double share_px = 1.0;  // near-level sharing's error bound, pixels; 0 = no sharing
  bool operator==(const ScheduleOptions&) const = default;
};

// The level's schedule settings as options; the level format has no motion weight yet, so it
// keeps its default.
ScheduleOptions options_from(const ScheduleSettings& settings);

// What a command line may change of a level's schedule (tarn-schedule, tarn-viewer and
// tarn-bench take the same options); unset fields keep the level's.
struct ScheduleOverrides {
  std::optional<SchedulePolicy> policy;
  std::optional<int> captures_per_frame;
  std::optional<double> budget_ms;
  bool no_interp = false;
  std::optional<double> share_px;

  ScheduleOptions applied_to(ScheduleOptions options) const {
    if (policy) options.policy = *policy;
    if (captures_per_frame) options.budget.captures_per_frame = *captures_per_frame;
    if (budget_ms) options.budget.budget_ms = *budget_ms;
    if (no_interp) options.interpolate = false;
    if (share_px) options.share_px = *share_px;
    return options;
  }
};

// Scales that bring the grade terms to [0, 1], and the other constants of the model.
struct SchedulerTuning {
  float coplanar_angle_deg = 1.0f;
  float coplanar_offset_m = 0.05f;
  double distance_scale_m = 50.0;      // distance term is 0.5 at this distance
  double staleness_scale_s = 1.0;      // staleness term saturates after this long
  double motion_scale_m = 5.0;         // moving this far since the last capture saturates motion
  double motion_scale_rad = 0.5;       // ... as does turning this far
  double min_grade = 1e-3;             // least priority growth per visible frame
  double min_area_factor = 0.1;        // floor of the area factor: tiny far water is not starved
  double unmeasured_capture_ms = 1.0;  // a capture with no pixel count, before measurement
  // Before any capture is measured: llvmpipe's mirrored terrain pass is about 0.5 ms plus
  // 25 ms per megapixel (tarn-schedule's model, docs/reflections.md), i.e. about 30 ms per
  // megapixel for the 0.06-0.11 Mpx captures of a 1280x720 view at scales 0.25-0.35.
  double default_capture_ms_per_megapixel = 30.0;
  double cost_smoothing = 0.25;         // weight of a new measurement in the moving average
  double blend_max_age_s = 1.0;         // a capture older than this, of a group that was out of
                                        // view since, is not blended from
  double default_frame_s = 1.0 / 60.0;  // frame time until two plans have been made
  // A blend leaves A for B once the eye has moved from A's eye by more than this many pixels
  // of parallax at the group's distance, reaching B at twice it (0 = time alone, header: Blend).
  // A quarter pixel: a capture made while the eye walks or drives is shown at once (2 px showed
  // each capture of terraces' walk a frame late, 7.7 dB under no blend, docs/benchmarks.md).
  double blend_parallax_px = 0.25;
  // Where a blend starts on its capture's frame: w = blend_start_w + (1 - blend_start_w) * the
  // time ramp, in [0, 1] (0: show A first, 1: no time blend; header: Blend).
  double blend_start_w = 0.0;
  int occlusion_lag_frames = 0;  // how late visible_px arrives (re-test window), <= 16
};

// One capture of a group: when, the main camera's view-projection at that moment (the
// renderer derives the mirrored camera from it and the group's plane), and its sequence number
// (1, 2, 3, ... per scheduler in the order made; the renderer keys its slots by it).
struct Capture {
  double time_s = 0.0;
  glm::mat4 view_projection{1.0f};
  uint64_t sequence = 0;
  bool operator==(const Capture&) const = default;
};

struct BlendState {
  std::optional<Capture> a;  // older; empty = the sky fallback
  std::optional<Capture> b;  // newer; empty = no capture yet
  double w = 0.0;            // weight of b in mix(a, b, w), [0, 1]
  double interval_s = 0.0;   // T, the predicted capture interval
  bool b_alone = false;      // b was made with nothing to blend from: shown alone, w = 1
  bool operator==(const BlendState&) const = default;
};

struct GroupPlan {
  int id = 0;                    // smallest surface id in the group
  int source = 0;                // the group whose capture it shows: id, or a host's (Sharing)
  glm::vec4 plane{0, 1, 0, 0};   // the plane of that surface, the one captures mirror in
  std::vector<int> surface_ids;  // ascending
  bool visible = false;
  bool captured = false;  // captured this frame
  double grade = 0.0;
  double priority = 0.0;      // after this frame's growth and reset
  double predicted_ms = 0.0;  // cost model's capture time
  BlendState blend;           // of the source's captures: what the group shows
  bool operator==(const GroupPlan&) const = default;
};

struct SurfacePlan {
  int id = 0;
  int group = 0;
  int source = 0;        // the group whose capture it shows (its group's, or a host's)
  bool visible = false;  // this surface itself; its group may be visible through another one
  double grade = 0.0;    // the group's
  double priority = 0.0;
  BlendState blend;                  // of the source's captures
  std::optional<double> visible_px;  // as given
  bool holds_eye = false;            // as given: the eye is in this surface's water
  bool operator==(const SurfacePlan&) const = default;
};

struct CapturePlan {
  std::vector<int> captured_groups;   // in the order chosen, most urgent first
  double predicted_ms = 0.0;          // cost model's sum over captured_groups
  std::vector<GroupPlan> groups;      // ascending id
  std::vector<SurfacePlan> surfaces;  // in the order of the input surfaces
  bool operator==(const CapturePlan&) const = default;
};

class ReflectionScheduler {
 public:
  explicit ReflectionScheduler(SchedulerTuning tuning = {});
  ~ReflectionScheduler();
  ReflectionScheduler(ReflectionScheduler&&) noexcept;
  ReflectionScheduler& operator=(ReflectionScheduler&&) noexcept;

  // Plans one frame at time now_s (seconds, non-decreasing from call to call) and records the
  // captures it chooses as made. Surface ids must be unique; plane normals non-zero (they are
  // normalised). Groups that vanish from the input lose their state. view_px, the size the
  // view is drawn at, sizes sharing's error bound in pixels ({0, 0}: unknown, no sharing).
  CapturePlan plan(const CameraState& camera, std::span<const ReflectiveSurface> surfaces,
                   const ScheduleOptions& options, double now_s, glm::ivec2 view_px = {0, 0});

  // A measured GPU time for one capture of `group` (a group id from a plan). Values that are
  // negative or not finite are ignored.
  void report_capture_ms(int group, double ms);

  // The scene the captures show has changed (a rebuilt level): each group's next capture is
  // shown at once rather than blended from the old scene's.
  void scene_changed();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tarn::reflect
