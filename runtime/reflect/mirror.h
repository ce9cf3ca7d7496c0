#pragma once
// Planar-reflection camera math: the mirror matrix of a plane, Lengyel's oblique near plane,
// and the view a reflection capture renders with. Plain glm, OpenGL clip space (depth in
// [-1, 1]); no GL calls, so the math is unit-tested on its own.

#include <glm/glm.hpp>

#include "core/camera.h"

namespace tarn::reflect {

// The reflection through the plane (n, d) (n unit, n·x + d = 0), as a 4×4 affine matrix:
// x' = x − 2 (n·x + d) n, i.e. [I − 2nnᵀ | −2dn]. Its own inverse; determinant −1, so it
// flips triangle winding.
glm::mat4 mirror_matrix(const glm::vec4& plane);

// `projection` with its near plane replaced by `clip_plane_view` (a plane in view space whose
// positive side is kept; the eye must lie on its negative side), after Lengyel, "Oblique View
// Frustum Depth Projection and Clipping" (2005). Only the depth row changes, so x, y and w —
// where a point lands on screen — stay as they were.
glm::mat4 oblique_near_plane(const glm::mat4& projection, const glm::vec4& clip_plane_view);

struct ReflectionView {
  glm::mat4 view{1.0f};             // main view × mirror: improper, winding is flipped
  glm::mat4 projection{1.0f};       // widened by the fov margin, oblique near plane
  glm::mat4 view_projection{1.0f};  // what the capture is rasterised with
  // The same view without the oblique near plane: the sky pass turns pixels back into
  // directions with it (the oblique far plane can pass behind the eye).
  glm::mat4 sky_inverse_view_projection{1.0f};
  glm::vec3 eye_m{0.0f};  // the mirrored eye, below the plane
  float fov_y_deg = 0.0f;
};

struct ReflectionViewOptions {
  // Extra field of view around the main view, as a fraction of tan(fov/2): a capture stays
  // usable for a while as the camera turns, and waves that bend the lookup reach past the
  // edges of the screen.
  float fov_margin = 0.15f;
  // The clip plane sits this far below the water plane, so ground meeting the water at the
  // shore leaves no seam of sky in the reflection.
  float clip_offset_m = 0.05f;
};

// The capture view for `camera` mirrored in `plane` (n, d); n points to the reflected side,
// for water (0, 1, 0, −level_m). Only meaningful for an eye above the plane.
ReflectionView reflection_view(const CameraState& camera, const glm::vec4& plane,
                               const ReflectionViewOptions& options = {});

// The widened vertical field of view, in degrees, for a margin as above.
float widened_fov_y_deg(float fov_y_deg, float fov_margin);

}  // namespace tarn::reflect
