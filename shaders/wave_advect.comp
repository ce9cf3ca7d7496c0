#version 450 core
// The flow's semi-Lagrangian advection of the wave model's heights and velocities, after a
// step's sub-steps, exactly as sim::HeightField::advect_along_flow (runtime/sim/height_field.cpp):
// a free cell of non-zero flow takes u and v found bilinearly at its grid point minus
// flow * dt / h (sim::bilinear_cells: clamped to the grid, the same sums in the same order,
// `precise` so no multiply-add is fused); every other cell keeps its values. Cells under an
// obstacle this step are held at zero, as the step holds them.
layout(local_size_x = 8, local_size_y = 8) in;

layout(r32f, binding = 0) uniform readonly image2D u_height_in;     // u after the sub-steps, m
layout(r32f, binding = 1) uniform readonly image2D u_velocity_in;   // v after the sub-steps, m/s
layout(r32f, binding = 2) uniform readonly image2D u_free;          // 1 free, 0 pinned
layout(r32f, binding = 3) uniform writeonly image2D u_height_out;   // u advected
layout(r32f, binding = 4) uniform writeonly image2D u_velocity_out; // v advected
layout(rg32f, binding = 5) uniform readonly image2D u_interaction;  // r obstacle
layout(rg32f, binding = 7) uniform readonly image2D u_flow;         // m/s (x, z) per cell

uniform ivec2 u_size;               // grid width, height in cells
uniform float u_cells_per_m_s;      // dt / h: grid cells travelled at 1 m/s this step
uniform int u_read_obstacles;       // 1: the interaction texture holds this step's obstacles

float bilinear_cells(bool velocity, float gx, float gz) {
  gx = min(max(gx, 0.0), float(u_size.x - 1));
  gz = min(max(gz, 0.0), float(u_size.y - 1));
  int i = min(int(gx), u_size.x - 2);
  int j = min(int(gz), u_size.y - 2);
  precise float fx = gx - float(i);
  precise float fz = gz - float(j);
  float a, b, c, d;
  if (velocity) {
    a = imageLoad(u_velocity_in, ivec2(i, j)).r;
    b = imageLoad(u_velocity_in, ivec2(i + 1, j)).r;
    c = imageLoad(u_velocity_in, ivec2(i, j + 1)).r;
    d = imageLoad(u_velocity_in, ivec2(i + 1, j + 1)).r;
  } else {
    a = imageLoad(u_height_in, ivec2(i, j)).r;
    b = imageLoad(u_height_in, ivec2(i + 1, j)).r;
    c = imageLoad(u_height_in, ivec2(i, j + 1)).r;
    d = imageLoad(u_height_in, ivec2(i + 1, j + 1)).r;
  }
  precise float top = a + (b - a) * fx;
  precise float bottom = c + (d - c) * fx;
  precise float value = top + (bottom - top) * fz;
  return value;
}

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  float u = imageLoad(u_height_in, cell).r;
  float v = imageLoad(u_velocity_in, cell).r;
  vec2 flow = imageLoad(u_flow, cell).rg;
  bool free_cell = imageLoad(u_free, cell).r != 0.0;
  if (free_cell && (flow.x != 0.0 || flow.y != 0.0)) {
    precise float gx = float(cell.x) - flow.x * u_cells_per_m_s;
    precise float gz = float(cell.y) - flow.y * u_cells_per_m_s;
    u = bilinear_cells(false, gx, gz);
    v = bilinear_cells(true, gx, gz);
  }
  if (u_read_obstacles != 0 && imageLoad(u_interaction, cell).r != 0.0) {
    u = 0.0;
    v = 0.0;
  }
  imageStore(u_height_out, cell, vec4(u));
  imageStore(u_velocity_out, cell, vec4(v));
}
