#pragma once
// Lighting shared by every pass of a frame (the values behind shaders/common/lighting.glsl).

#include <glm/glm.hpp>

namespace tarn::render {

struct SceneLighting {
  glm::vec3 sun_direction = glm::normalize(glm::vec3(-0.45f, 0.62f, -0.35f));  // towards the sun
  float haze_per_m = 0.0004f;
  float exposure = 1.0f;  // multiplies the HDR scene before tone mapping  // aerial perspective: 1
                          // - exp(-distance * haze)
};

}  // namespace tarn::render
