#pragma once
// The view geometry the reflection scheduler grades with: frustum planes from a view-projection,
// box-in-frustum tests, the screen fraction a box covers, and plane agreement for coplanar
// groups. Plain functions on glm values; metres, OpenGL clip space (depth in [-1, 1]).

#include <array>

#include <glm/glm.hpp>

namespace tarn::reflect {

// An axis-aligned box in world space; min <= max on every axis (flat boxes are fine).
struct Box {
  glm::vec3 min_m{0.0f};
  glm::vec3 max_m{0.0f};
};

// The six planes (n, d) of the frustum of `view_projection`, pointing inwards: a point p is
// inside when dot(n, p) + d >= 0 for all six. Order: left, right, bottom, top, near, far.
// Not normalised (only signs are used).
std::array<glm::vec4, 6> frustum_planes(const glm::mat4& view_projection);

// Conservative: false only when the box lies wholly outside one of the planes.
bool box_intersects_frustum(const std::array<glm::vec4, 6>& planes, const Box& box);

// Fraction of the screen, in [0, 1], covered by the screen-space bounding rectangle of the box
// after clipping it against the near plane. 0 when it lies behind the near plane or off screen.
float screen_fraction(const glm::mat4& view_projection, const Box& box);

// Distance in metres from `point_m` to the nearest point of the box (0 inside it).
float distance_to_box_m(glm::vec3 point_m, const Box& box);

// Signed distance of a point above the plane (n, d), n unit: dot(n, p) + d.
inline float height_above_plane_m(const glm::vec4& plane, glm::vec3 point_m) {
  return glm::dot(glm::vec3(plane), point_m) + plane.w;
}

// Whether two planes (unit normals) agree: normals within `max_angle_deg` and offsets d within
// `max_offset_m`. Planes with opposite normals never agree: they reflect opposite half-spaces.
bool planes_agree(const glm::vec4& a, const glm::vec4& b, float max_angle_deg, float max_offset_m);

}  // namespace tarn::reflect
