#version 450 core
// One LOD patch vertex (runtime/level/terrain_lod.h): the shared grid stretched over the
// patch's samples, its height read from the full-resolution height texture. Odd grid
// vertices slide onto their even neighbours as the vertex nears the patch level's outer
// ring, so that at the ring's edge the patch is exactly the next coarser level.
layout(location = 0) in vec2 a_grid;     // grid vertex, 0 .. kTerrainLodPatchQuads
layout(location = 1) in vec3 a_patch;    // origin sample (i, j), samples per grid quad
layout(location = 2) in vec2 a_morph_m;  // distances where morphing starts and ends

uniform mat4 u_view_proj;
uniform vec3 u_eye_m;
uniform vec2 u_sample_spacing_m;
uniform sampler2D u_heights_m;  // R32F, one texel per sample, metres

out vec3 v_world_pos;
out vec2 v_sample;  // sample coordinates, for the normal texture
invariant gl_Position;  // patches that share an edge must put its vertices on the same pixels

float height_m(vec2 sample_ij) {
  // Bilinear by hand: exact at whole samples, where neighbouring patches meet.
  ivec2 last = textureSize(u_heights_m, 0) - 1;
  ivec2 i0 = min(ivec2(floor(sample_ij)), last);
  ivec2 i1 = min(i0 + 1, last);
  vec2 f = sample_ij - vec2(i0);
  float h00 = texelFetch(u_heights_m, i0, 0).r, h10 = texelFetch(u_heights_m, ivec2(i1.x, i0.y), 0).r;
  float h01 = texelFetch(u_heights_m, ivec2(i0.x, i1.y), 0).r, h11 = texelFetch(u_heights_m, i1, 0).r;
  return mix(mix(h00, h10, f.x), mix(h01, h11, f.x), f.y);
}

vec3 world_at(vec2 grid) {
  vec2 last = vec2(textureSize(u_heights_m, 0) - 1);
  vec2 sample_ij = min(a_patch.xy + grid * a_patch.z, last);  // patches past the edge fold onto it
  return vec3(sample_ij.x * u_sample_spacing_m.x, height_m(sample_ij), sample_ij.y * u_sample_spacing_m.y);
}

void main() {
  float distance_m = distance(world_at(a_grid), u_eye_m);
  float morph = clamp((distance_m - a_morph_m.x) / (a_morph_m.y - a_morph_m.x), 0.0, 1.0);
  vec2 grid = a_grid - fract(a_grid * 0.5) * 2.0 * morph;
  v_world_pos = world_at(grid);
  v_sample = min(a_patch.xy + grid * a_patch.z, vec2(textureSize(u_heights_m, 0) - 1));
  gl_Position = u_view_proj * vec4(v_world_pos, 1.0);
}
