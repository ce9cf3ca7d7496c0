#pragma once
// Near-level sharing (2008 thesis §5.2): reflection groups whose planes are parallel but at
// different heights may show one capture, when the error of showing a capture mirrored in
// another plane stays under a bound in screen pixels. The model, in
// reflection_scheduler.h's header comment (Sharing); this is its one implementation, pure.

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace tarn::reflect {

// Focal length in pixels of a perspective projection drawn view_height_px tall: a small angle
// of a radians spans about a × focal_px pixels on screen.
double focal_length_px(const glm::mat4& projection, int view_height_px);

// The screen error, in pixels, of looking up a capture mirrored in a plane height_difference_m
// away from the water's own (the plain lookup): the mirror image of everything the water
// reflects moves by 2 × height_difference_m along the normal, which seen from distance_m spans
// about 2 × height_difference_m / distance_m radians. Infinite at distance 0.
double sharing_error_px(double height_difference_m, double distance_m, double focal_px);

// One visible group, as the sharing decision sees it.
struct SharingCandidate {
  int id = 0;
  glm::vec4 plane{0, 1, 0, 0};  // unit normal
  double nearest_m = 0.0;       // eye to the nearest point of its visible surfaces' bounds
  bool has_capture = false;     // a capture of its own exists to be shown
};

// For each candidate, the index (into candidates) of the one whose capture it shows: itself,
// or a host. Deterministic greedy: candidates by nearest_m, ties to the smaller id; each one
// shows the first host (in that order) whose plane is parallel to its own (normals within
// parallel_angle_deg), that has a capture, and whose plane height is within share_px of its
// own at its nearest_m (sharing_error_px); otherwise it is a host itself. A host never shows
// another's capture, so sharing does not chain. share_px <= 0 or focal_px <= 0: no sharing.
std::vector<size_t> choose_capture_sources(std::span<const SharingCandidate> candidates,
                                           double share_px, double focal_px,
                                           float parallel_angle_deg);

}  // namespace tarn::reflect
