#version 450 core
// One surface's simulation grid, a vertex per cell (from gl_VertexID, no vertex buffer),
// raised by the cell's simulated height, with the normal of 2007 eq. 9:
// N = (h[x-1] - h[x+1], 2 cell, h[z-1] - h[z+1]).
uniform mat4 u_view_proj;
uniform float u_level_m;
uniform sampler2D u_heights;  // R32F, metres above u_level_m, texel (i, j) = cell (i, j)
uniform ivec2 u_grid_size;    // cells along x and z
uniform vec2 u_origin_m;      // world x, z of cell (0, 0)
uniform float u_cell_m;
uniform vec4 u_outer_m;       // x0, z0, x1, z1 of the outer ring (pinned, always still)
uniform bool u_displacement;  // off: a flat plane with an upright normal
out vec3 v_world_pos;         // displaced
out vec3 v_normal;
out float v_height_m;         // simulated, even with displacement off (the heights view)

float height_at(ivec2 cell) {
  if (!u_displacement) return 0.0;
  return texelFetch(u_heights, clamp(cell, ivec2(0), u_grid_size - 1), 0).r;
}

void main() {
  ivec2 cell = ivec2(gl_VertexID % u_grid_size.x, gl_VertexID / u_grid_size.x);
  vec2 xz = u_origin_m + vec2(cell) * u_cell_m;
  if (cell.x == 0) xz.x = u_outer_m.x;
  if (cell.y == 0) xz.y = u_outer_m.y;
  if (cell.x == u_grid_size.x - 1) xz.x = u_outer_m.z;
  if (cell.y == u_grid_size.y - 1) xz.y = u_outer_m.w;
  v_normal = normalize(vec3(height_at(cell - ivec2(1, 0)) - height_at(cell + ivec2(1, 0)),
                            2.0 * u_cell_m,
                            height_at(cell - ivec2(0, 1)) - height_at(cell + ivec2(0, 1))));
  v_height_m = texelFetch(u_heights, cell, 0).r;  // cell is in the grid: no clamp needed
  v_world_pos = vec3(xz.x, u_level_m + (u_displacement ? v_height_m : 0.0), xz.y);
  gl_Position = u_view_proj * vec4(v_world_pos, 1.0);
}
