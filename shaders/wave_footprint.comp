#version 450 core
// One footprint push (the 2007 thesis's interaction image) drawn into a GPU surface's
// interaction texture: the displacement the object makes this step, which the next step adds
// to the heights before its stencil. The same rule as sim::apply_footprint on the CPU
// (runtime/sim/disturbances.cpp), read there for what each line means: water inside the
// rectangle that the object sweeps through is pushed down by at most its submerged depth,
// and the same volume raised on the cells just outside it on the side it moves towards (all
// round it when it only sinks, or its bow is shore). One work group walks the footprint's
// cells twice: first summing the volume removed and counting the cells that take it, then
// writing. Pushes on one surface are dispatched in order, each reading the heights with the
// displacement of those before it, as the CPU applies them one after another.
layout(local_size_x = 256) in;

layout(r32f, binding = 0) uniform readonly image2D u_height;     // u at step t, metres
layout(r32f, binding = 2) uniform readonly image2D u_free;       // 1 free, 0 pinned
layout(rg32f, binding = 5) uniform image2D u_interaction;        // r obstacle, g displacement (m)

uniform ivec2 u_first_cell;   // sim::footprint_cells
uniform ivec2 u_last_cell;    // inclusive
uniform vec2 u_origin_m;      // world x, z of cell (0, 0)
uniform float u_cell_m;
uniform vec2 u_centre_m;
uniform vec2 u_half_size_m;
uniform vec2 u_cos_sin_yaw;
uniform float u_bottom_m;     // relative to the still level
uniform float u_top_m;
uniform float u_speed_m_s;    // horizontal
uniform vec2 u_ahead;         // unit horizontal direction of motion (0 when still)
uniform float u_sweep_m;      // (speed + max(-vertical velocity, 0)) dt

shared float s_removed[256];
shared uint s_bow;
shared uint s_rim;

// 0 outside (or pinned), 1 inside the rectangle, 2 the rim, 3 the rim ahead (the bow).
int classify(ivec2 cell, out float dent) {
  dent = 0.0;
  vec4 interaction = imageLoad(u_interaction, cell);
  if (imageLoad(u_free, cell).r * (1.0 - interaction.r) == 0.0) return 0;
  precise vec2 p = u_origin_m + vec2(cell) * u_cell_m;
  precise vec2 d = p - u_centre_m;
  precise vec2 q = vec2(u_cos_sin_yaw.x * d.x + u_cos_sin_yaw.y * d.y,
                        -u_cos_sin_yaw.y * d.x + u_cos_sin_yaw.x * d.y);
  if (abs(q.x) <= u_half_size_m.x && abs(q.y) <= u_half_size_m.y) {
    precise float u = imageLoad(u_height, cell).r + interaction.g;
    precise float submerged = clamp(u - u_bottom_m, 0.0, u_top_m - u_bottom_m);
    if (submerged <= 0.0) return 0;
    precise float dent_m = min(submerged, 0.5 * u_sweep_m * submerged / max(u_cell_m, 1e-3));
    dent = dent_m;
    return 1;
  }
  vec2 edge = abs(q) - u_half_size_m;
  if (max(edge.x, edge.y) > 1.5 * u_cell_m) return 0;
  return (u_speed_m_s > 1e-4 && dot(d, u_ahead) > 0.0) ? 3 : 2;
}

void main() {
  uint me = gl_LocalInvocationIndex;
  ivec2 size = u_last_cell - u_first_cell + 1;
  int cells = size.x * size.y;
  if (me == 0u) {
    s_bow = 0u;
    s_rim = 0u;
  }
  barrier();
  float removed = 0.0;
  uint bow = 0u, rim = 0u;
  for (int n = int(me); n < cells; n += 256) {
    float dent;
    int kind = classify(u_first_cell + ivec2(n % size.x, n / size.x), dent);
    removed += dent;
    if (kind >= 2) ++rim;
    if (kind == 3) ++bow;
  }
  s_removed[me] = removed;
  atomicAdd(s_bow, bow);
  atomicAdd(s_rim, rim);
  barrier();
  for (uint half_count = 128u; half_count > 0u; half_count /= 2u) {
    if (me < half_count) s_removed[me] += s_removed[me + half_count];
    barrier();
  }
  float total = s_removed[0];
  uint raised = s_bow > 0u ? s_bow : s_rim;
  if (raised == 0u || total <= 0.0) return;
  precise float raise = total / float(raised);
  int raised_kind = s_bow > 0u ? 3 : 2;
  for (int n = int(me); n < cells; n += 256) {
    ivec2 cell = u_first_cell + ivec2(n % size.x, n / size.x);
    float dent;
    int kind = classify(cell, dent);
    vec4 interaction = imageLoad(u_interaction, cell);
    if (kind == 1) {
      interaction.g -= dent;
    } else if (kind == raised_kind || (raised_kind == 2 && kind == 3)) {
      interaction.g += raise;
    } else {
      continue;
    }
    imageStore(u_interaction, cell, interaction);
  }
}
