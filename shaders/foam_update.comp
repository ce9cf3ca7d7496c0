#version 450 core
// Excitement foam (2007 thesis), one update of a surface's foam per frame: the rule of
// sim/excitement_foam.h (keep the two the same). The
// node's vertical speed is its height change since the last update over the time between; its
// slope is the central difference of the heights.
layout(local_size_x = 8, local_size_y = 8) in;

uniform sampler2D u_heights;        // R32F, this frame's heights, metres (texel = cell)
uniform sampler2D u_foam_before;    // R32F, 0..1, the last update's foam (linear filter)
layout(r32f, binding = 0) uniform image2D u_previous_heights;  // read, then set to this frame's
layout(r32f, binding = 1) uniform writeonly image2D u_foam_after;

uniform ivec2 u_grid_size;  // cells
uniform float u_cell_m;
uniform float u_dt_s;       // simulated seconds since the last update, > 0
uniform float u_onset_speed_m_per_s;
uniform float u_onset_slope;
uniform float u_growth_per_s;
uniform float u_decay_per_s;

// Flow-map hook (issue 15 adds flow maps): where, in u_foam_before's texture coordinates, the
// foam that is at `cell` after this update was before it. Without flow, where it is: foam
// stays where it formed. With a flow map, trace back along the flow over u_dt_s
// (semi-Lagrangian advection); the before/after pair makes reading neighbours safe.
vec2 foam_source_uv(ivec2 cell) {
  return (vec2(cell) + 0.5) / vec2(u_grid_size);
}

float height_at(ivec2 cell) {
  return texelFetch(u_heights, clamp(cell, ivec2(0), u_grid_size - 1), 0).r;
}

void main() {
  ivec2 cell = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(cell, u_grid_size))) return;
  float now_m = height_at(cell);
  float velocity = (now_m - imageLoad(u_previous_heights, cell).r) / u_dt_s;
  vec2 gradient = vec2(height_at(cell + ivec2(1, 0)) - height_at(cell - ivec2(1, 0)),
                       height_at(cell + ivec2(0, 1)) - height_at(cell - ivec2(0, 1))) /
                  (2.0 * u_cell_m);
  float speed = velocity / u_onset_speed_m_per_s;
  float steepness = length(gradient) / u_onset_slope;
  float excitement = speed * speed + steepness * steepness;
  float kept = texture(u_foam_before, foam_source_uv(cell)).r * exp(-u_decay_per_s * u_dt_s);
  float grown = u_growth_per_s * max(excitement - 1.0, 0.0) * u_dt_s;
  imageStore(u_foam_after, cell, vec4(clamp(kept + grown, 0.0, 1.0)));
  imageStore(u_previous_heights, cell, vec4(now_m));
}
