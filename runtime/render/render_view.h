#pragma once
// What one pass renders with: the matrices and the eye, decoupled from CameraState so that a
// reflection capture (mirrored, with an oblique near plane) and the main view go through the
// same draw calls.

#include <glm/glm.hpp>

#include "core/camera.h"

namespace tarn::render {

struct RenderView {
  glm::mat4 view_projection{1.0f};
  // Turns pixels back into sky directions; differs from inverse(view_projection) when the
  // near plane is oblique.
  glm::mat4 sky_inverse_view_projection{1.0f};
  glm::vec3 eye_m{0.0f};  // for lighting and haze
  bool mirrored = false;  // the view matrix is a reflection: front faces wind clockwise

  static RenderView of(const CameraState& camera) {
    RenderView view;
    view.view_projection = camera.view_projection();
    view.sky_inverse_view_projection = glm::inverse(view.view_projection);
    view.eye_m = camera.position_m;
    return view;
  }
};

}  // namespace tarn::render
