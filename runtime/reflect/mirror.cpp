#include "reflect/mirror.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tarn::reflect {

glm::mat4 mirror_matrix(const glm::vec4& plane) {
  const glm::vec3 n(plane);
  const float d = plane.w;
  glm::mat4 m(1.0f);  // column-major: m[column][row]
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r)
      m[c][r] -= 2.0f * n[r] * n[c];
  }
  m[3] = glm::vec4(-2.0f * d * n, 1.0f);
  return m;
}

glm::mat4 oblique_near_plane(const glm::mat4& projection, const glm::vec4& clip_plane_view) {
  // The clip-space corner of the frustum opposite the plane, taken back to view space; scaling
  // the plane so that corner lands on the far plane keeps as much depth range as possible.
  auto sign = [](float v) { return v > 0.0f ? 1.0f : (v < 0.0f ? -1.0f : 0.0f); };
  const glm::vec4 corner = glm::inverse(projection) *
                           glm::vec4(sign(clip_plane_view.x), sign(clip_plane_view.y), 1.0f, 1.0f);
  const glm::vec4 c = clip_plane_view * (2.0f / glm::dot(clip_plane_view, corner));
  glm::mat4 p = projection;
  for (int column = 0; column < 4; ++column)
    p[column][2] = c[column] - p[column][3];
  return p;
}

float widened_fov_y_deg(float fov_y_deg, float fov_margin) {
  const float half = std::tan(glm::radians(fov_y_deg) * 0.5f) * (1.0f + fov_margin);
  return glm::degrees(2.0f * std::atan(half));
}

ReflectionView reflection_view(const CameraState& camera, const glm::vec4& plane,
                               const ReflectionViewOptions& options) {
  const float length = glm::length(glm::vec3(plane));
  const glm::vec4 unit_plane = plane / length;
  const glm::mat4 mirror = mirror_matrix(unit_plane);

  ReflectionView out;
  out.fov_y_deg = widened_fov_y_deg(camera.fov_y_deg, options.fov_margin);
  out.view = camera.view() * mirror;
  out.eye_m = glm::vec3(mirror * glm::vec4(camera.position_m, 1.0f));
  const glm::mat4 wide =
      glm::perspective(glm::radians(out.fov_y_deg), camera.aspect, camera.near_m, camera.far_m);
  // Planes transform with the inverse transpose; keep what lies above the lowered plane.
  glm::vec4 clip_world = unit_plane;
  clip_world.w += options.clip_offset_m;
  const glm::vec4 clip_view = glm::transpose(glm::inverse(out.view)) * clip_world;
  out.projection = clip_view.w < 0.0f ? oblique_near_plane(wide, clip_view) : wide;
  out.view_projection = out.projection * out.view;
  out.sky_inverse_view_projection = glm::inverse(wide * out.view);
  return out;
}

}  // namespace tarn::reflect
