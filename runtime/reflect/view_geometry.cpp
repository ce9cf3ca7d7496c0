#include "reflect/view_geometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tarn::reflect {

namespace {

glm::vec4 row(const glm::mat4& m, int i) {
  return {m[0][i], m[1][i], m[2][i], m[3][i]};  // glm is column-major: m[column][row]
}

// The box's corner with bit k of `index` picking max (1) or min (0) on axis k.
glm::vec3 corner(const Box& box, int index) {
  return {(index & 1) != 0 ? box.max_m.x : box.min_m.x,
          (index & 2) != 0 ? box.max_m.y : box.min_m.y,
          (index & 4) != 0 ? box.max_m.z : box.min_m.z};
}

}  // namespace

std::array<glm::vec4, 6> frustum_planes(const glm::mat4& view_projection) {
  // Gribb & Hartmann: the clip-space inequalities -w <= x, y, z <= w as world-space planes.
  const glm::vec4 r0 = row(view_projection, 0);
  const glm::vec4 r1 = row(view_projection, 1);
  const glm::vec4 r2 = row(view_projection, 2);
  const glm::vec4 r3 = row(view_projection, 3);
  return {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
}

bool box_intersects_frustum(const std::array<glm::vec4, 6>& planes, const Box& box) {
  for (const glm::vec4& plane : planes) {
    // The corner furthest along the plane's normal: if even it is outside, the box is.
    const glm::vec3 far_corner{plane.x >= 0.0f ? box.max_m.x : box.min_m.x,
                               plane.y >= 0.0f ? box.max_m.y : box.min_m.y,
                               plane.z >= 0.0f ? box.max_m.z : box.min_m.z};
    if (glm::dot(glm::vec3(plane), far_corner) + plane.w < 0.0f) return false;
  }
  return true;
}

float screen_fraction(const glm::mat4& view_projection, const Box& box) {
  // Clip the box's corners and edges against the near plane (z + w >= 0 in clip space), then
  // take the bounding rectangle of what is left in normalised device coordinates.
  std::array<glm::vec4, 8> clip{};
  for (int i = 0; i < 8; ++i)
    clip[static_cast<size_t>(i)] = view_projection * glm::vec4(corner(box, i), 1.0f);
  std::vector<glm::vec4> kept;
  kept.reserve(20);
  for (const glm::vec4& c : clip) {
    if (c.z + c.w >= 0.0f) kept.push_back(c);
  }
  for (int i = 0; i < 8; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      const int j = i | (1 << axis);
      if (j == i) continue;  // each edge once, from its min end
      const glm::vec4& a = clip[static_cast<size_t>(i)];
      const glm::vec4& b = clip[static_cast<size_t>(j)];
      const float fa = a.z + a.w;
      const float fb = b.z + b.w;
      if ((fa >= 0.0f) == (fb >= 0.0f)) continue;
      kept.push_back(a + (b - a) * (fa / (fa - fb)));
    }
  }
  if (kept.empty()) return 0.0f;
  glm::vec2 lo{1.0f};
  glm::vec2 hi{-1.0f};
  for (const glm::vec4& c : kept) {
    if (c.w <= 0.0f) continue;  // only for projections without a near plane in front of the eye
    const glm::vec2 ndc = glm::vec2(c) / c.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  lo = glm::max(lo, glm::vec2(-1.0f));
  hi = glm::min(hi, glm::vec2(1.0f));
  const glm::vec2 size = glm::max(hi - lo, glm::vec2(0.0f));
  return std::min(1.0f, size.x * size.y / 4.0f);
}

float distance_to_box_m(glm::vec3 point_m, const Box& box) {
  return glm::length(point_m - glm::clamp(point_m, box.min_m, box.max_m));
}

bool planes_agree(const glm::vec4& a, const glm::vec4& b, float max_angle_deg, float max_offset_m) {
  const float cos_angle = glm::dot(glm::vec3(a), glm::vec3(b));
  return cos_angle >= std::cos(glm::radians(max_angle_deg)) && std::abs(a.w - b.w) <= max_offset_m;
}

}  // namespace tarn::reflect
