#version 450 core
#include "common/lighting.glsl"

uniform mat4 u_inverse_view_proj;
in vec2 v_ndc;
out vec4 o_color;

void main() {
  vec4 far_point = u_inverse_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far_point.xyz / far_point.w - u_camera_pos);
  o_color = vec4(sky_color(dir), 1.0);  // linear HDR
}
