#version 450 core
// A flat quad over one surface's footprint at its level; the fragment shader keeps only the
// painted part. Stands in for the water renderer.
layout(location = 0) in vec2 a_xz_m;

uniform mat4 u_view_proj;
uniform float u_level_m;
out vec3 v_world_pos;

void main() {
  v_world_pos = vec3(a_xz_m.x, u_level_m, a_xz_m.y);
  gl_Position = u_view_proj * vec4(v_world_pos, 1.0);
}
