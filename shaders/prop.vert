#version 450 core
// A prop's mesh in its asset frame, placed by u_model. (A reflection capture needs no clip
// plane: its oblique near plane already cuts away what lies under the water.)
layout(location = 0) in vec3 a_position;  // metres, asset frame
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv0;

uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat4 u_normal_matrix;  // inverse transpose of u_model (its upper 3x3 is used)

out vec3 v_world_pos;
out vec3 v_normal;
out vec2 v_uv0;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world_pos = world.xyz;
  v_normal = mat3(u_normal_matrix) * a_normal;
  v_uv0 = a_uv0;
  gl_Position = u_view_proj * world;
}
