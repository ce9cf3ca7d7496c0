// Whether a world point belongs to the surface being drawn, from the painted mask.
uniform usampler2D u_mask;  // surface id per terrain sample
uniform uint u_surface_id;
uniform vec2 u_terrain_size_m;

// The grid may extend past the painted samples by up to one sample: any painted sample among
// the four around the point keeps it, and the depth test against the terrain then draws the
// real shoreline where ground rises through the plane.
bool painted_here(vec2 xz_m) {
  ivec2 size = textureSize(u_mask, 0);
  vec2 sample_pos = xz_m / u_terrain_size_m * vec2(size - 1);
  ivec2 base = ivec2(floor(sample_pos));
  bool painted = false;
  for (int dz = 0; dz <= 1; ++dz) {
    for (int dx = 0; dx <= 1; ++dx) {
      ivec2 texel = clamp(base + ivec2(dx, dz), ivec2(0), size - 1);
      painted = painted || texelFetch(u_mask, texel, 0).r == u_surface_id;
    }
  }
  return painted;
}
