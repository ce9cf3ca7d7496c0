#version 450 core
// The LOD patches' colour, lit with the full-resolution normal at each pixel, so a coarse
// patch far away is shaded like the full mesh and no shading pops when patches morph.
#include "common/terrain_shading.glsl"

in vec3 v_world_pos;
in vec2 v_sample;
out vec4 o_color;

uniform sampler2D u_normals;  // RG16_SNORM: the normal's x and z per sample (y is up, > 0)

void main() {
  vec2 nxz = texture(u_normals, (v_sample + 0.5) / vec2(textureSize(u_normals, 0))).rg;
  vec3 n = normalize(vec3(nxz.x, sqrt(max(1.0 - dot(nxz, nxz), 0.0)), nxz.y));
  o_color = shade_terrain(v_world_pos, n);
}
