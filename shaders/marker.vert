#version 450 core
// A cube of 36 vertices from gl_VertexID: 6 faces of 2 triangles.
uniform mat4 u_view_proj;
uniform vec3 u_center_m;
uniform float u_half_size_m;

const ivec3 kFaceAxes[6] = ivec3[6](ivec3(0, 1, 2), ivec3(0, 1, 2), ivec3(1, 2, 0),
                                    ivec3(1, 2, 0), ivec3(2, 0, 1), ivec3(2, 0, 1));
const vec2 kCorners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1),
                                 vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  int face = gl_VertexID / 6;
  vec2 c = kCorners[gl_VertexID % 6];
  vec3 p;
  ivec3 axes = kFaceAxes[face];
  p[axes.x] = c.x;
  p[axes.y] = c.y;
  p[axes.z] = (face % 2 == 0) ? 1.0 : -1.0;
  gl_Position = u_view_proj * vec4(u_center_m + p * u_half_size_m, 1.0);
}
