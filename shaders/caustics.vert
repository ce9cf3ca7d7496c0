#version 450 core
// The caustics splat (sim/caustics.h is its CPU reference): one surface's simulation grid, a
// vertex per cell, each moved to where the sunlight refracted through its normal (2007 eq. 9)
// lands on a flat bed u_depth_m below the still level, relative to where it lands through
// still water, in the light map's texels.
uniform sampler2D u_heights;   // R32F, metres above the still level, texel (i, j) = cell (i, j)
uniform ivec2 u_grid_size;     // cells
uniform float u_cell_m;
uniform int u_texels_per_cell;
uniform vec3 u_towards_sun;    // unit
uniform float u_depth_m;
uniform vec2 u_still_shift_per_m;  // the still-water ray's x, z per metre of depth
out vec2 v_still_texel;        // where the vertex lies in the map through still water

const float kEta = 1.0 / 1.333;  // air to water (sim::kWaterRefractiveIndex)

float grid_height(ivec2 cell) {
  return texelFetch(u_heights, clamp(cell, ivec2(0), u_grid_size - 1), 0).r;
}

void main() {
  ivec2 cell = ivec2(gl_VertexID % u_grid_size.x, gl_VertexID / u_grid_size.x);
  vec3 normal = normalize(vec3(grid_height(cell - ivec2(1, 0)) - grid_height(cell + ivec2(1, 0)),
                               2.0 * u_cell_m,
                               grid_height(cell - ivec2(0, 1)) - grid_height(cell + ivec2(0, 1))));
  vec3 t = refract(-u_towards_sun, normal, kEta);
  float down_m = max(grid_height(cell) + u_depth_m, 0.0);
  vec2 offset_m = t.xz * (down_m / max(-t.y, 1e-3)) - u_still_shift_per_m * u_depth_m;
  v_still_texel = (vec2(cell) + 0.5) * float(u_texels_per_cell);
  vec2 landed = v_still_texel + offset_m / u_cell_m * float(u_texels_per_cell);
  gl_Position = vec4(landed / vec2(u_grid_size * u_texels_per_cell) * 2.0 - 1.0, 0.0, 1.0);
}
