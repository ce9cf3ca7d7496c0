#version 450 core
// A drop on the GPU: adds a smooth bump (cosine profile) to the current heights, in place,
// over the cells of its bounding box, as sim::HeightField::add_drop does on the CPU.
layout(local_size_x = 8, local_size_y = 8) in;

layout(r32f, binding = 0) uniform image2D u_height;             // u, metres (read-write)
layout(r32f, binding = 2) uniform readonly image2D u_free;      // 1 free, 0 pinned

uniform ivec2 u_first_cell;   // lower corner of the bounding box, cells
uniform ivec2 u_last_cell;    // upper corner (inclusive)
uniform vec2 u_centre_cells;  // drop centre in grid coordinates
uniform float u_radius_cells;
uniform float u_amplitude_m;

const float kPi = 3.14159265358979;

void main() {
  ivec2 p = u_first_cell + ivec2(gl_GlobalInvocationID.xy);
  if (p.x > u_last_cell.x || p.y > u_last_cell.y) return;
  precise vec2 d = vec2(p) - u_centre_cells;
  precise float r = sqrt(d.x * d.x + d.y * d.y);
  if (r >= u_radius_cells) return;
  precise float profile = 0.5 * (1.0 + cos(kPi * r / u_radius_cells));
  precise float u = imageLoad(u_height, p).r + u_amplitude_m * profile * imageLoad(u_free, p).r;
  imageStore(u_height, p, vec4(u));
}
