#version 450 core
// The heights a GPU surface is drawn with: its simulated heights plus the props' wake ripples
// (an analytic layer, as sim::RippleLayer::accumulate adds them on the CPU,
// runtime/sim/disturbances.cpp: a ring with a crest at speed * age and a trough either side,
// decaying as exp(-age / decay) and 1 / sqrt(1 + radius / width)). Pinned cells get none.
layout(local_size_x = 8, local_size_y = 8) in;

layout(r32f, binding = 0) uniform readonly image2D u_height;       // simulated u, metres
layout(r32f, binding = 2) uniform readonly image2D u_free;         // 1 free, 0 pinned
layout(rg32f, binding = 5) uniform readonly image2D u_interaction; // r obstacle
layout(r32f, binding = 6) uniform writeonly image2D u_display;     // u + ripples, metres

// Per ripple: (centre x, centre z, age s, amplitude m), (ring speed m/s, decay s, width m, 0).
layout(std430, binding = 0) readonly buffer Ripples { vec4 ripples[]; };

uniform ivec2 u_size;     // grid width, height in cells
uniform vec2 u_origin_m;  // world x, z of cell (0, 0)
uniform float u_cell_m;
uniform int u_ripple_count;

const float kPi = 3.14159265358979;

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (cell.x >= u_size.x || cell.y >= u_size.y) return;
  precise float u = imageLoad(u_height, cell).r;
  if (imageLoad(u_free, cell).r * (1.0 - imageLoad(u_interaction, cell).r) != 0.0) {
    precise vec2 p = u_origin_m + vec2(cell) * u_cell_m;
    for (int r = 0; r < u_ripple_count; ++r) {
      vec4 a = ripples[2 * r], b = ripples[2 * r + 1];
      float age = a.z;
      if (age < 0.0) continue;
      precise float radius = b.x * age;
      precise float offset = length(p - a.xy) - radius;
      if (abs(offset) >= b.z) continue;
      precise float amplitude = a.w * exp(-age / b.y) / sqrt(1.0 + radius / b.z);
      precise float window = 0.5 * (1.0 + cos(kPi * offset / b.z));
      u += amplitude * window * cos(2.0 * kPi * offset / b.z);
    }
  }
  imageStore(u_display, cell, vec4(u));
}
