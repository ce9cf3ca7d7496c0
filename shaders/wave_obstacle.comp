#version 450 core
// An obstacle prop drawn into a GPU surface's interaction texture: the cells under its box
// (the same test as sim::pin_obstacle, runtime/sim/surface_domain.cpp) get r = 1, and the
// step holds them at zero as pinned cells.
layout(local_size_x = 8, local_size_y = 8) in;

layout(rg32f, binding = 5) uniform image2D u_interaction;  // r obstacle, g displacement (m)

uniform ivec2 u_size;        // grid width, height in cells
uniform vec2 u_origin_m;     // world x, z of cell (0, 0)
uniform float u_cell_m;
uniform vec2 u_centre_m;
uniform vec2 u_half_size_m;
uniform vec2 u_cos_sin_yaw;

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  precise vec2 d = u_origin_m + vec2(cell) * u_cell_m - u_centre_m;
  precise vec2 q = vec2(u_cos_sin_yaw.x * d.x + u_cos_sin_yaw.y * d.y,
                        -u_cos_sin_yaw.y * d.x + u_cos_sin_yaw.x * d.y);
  if (abs(q.x) > u_half_size_m.x || abs(q.y) > u_half_size_m.y) return;
  vec4 interaction = imageLoad(u_interaction, cell);
  interaction.r = 1.0;
  imageStore(u_interaction, cell, interaction);
}
