#version 450 core
// A prop's mesh in its asset frame, placed by u_model. gl_ClipDistance[0] keeps the side of
// u_clip_plane_world (n, d: n.x + d >= 0) the pass asks for: a reflection capture clips at
// the water plane so nothing under the water shows in the mirror; (0, 0, 0, 0) clips nothing.
layout(location = 0) in vec3 a_position;  // metres, asset frame
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv0;

uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat4 u_normal_matrix;  // inverse transpose of u_model (its upper 3x3 is used)
uniform vec4 u_clip_plane_world;

out vec3 v_world_pos;
out vec3 v_normal;
out vec2 v_uv0;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world_pos = world.xyz;
  v_normal = mat3(u_normal_matrix) * a_normal;
  v_uv0 = a_uv0;
  gl_ClipDistance[0] = dot(u_clip_plane_world, world);
  gl_Position = u_view_proj * world;
}
