// Flow-map water (level format version 2, docs/water-rendering.md "Flowing water"): the
// detail normals advected along the painted flow with two-phase flow-map blending, foam
// streaks drawn out along it, and a blend surface between still and flowing water (2008 §3:
// "interpolation between water states like flowing water and still water").
//
// Needs, declared by the including shader before this file: u_detail_slopes (the repeating
// slope tile), u_time_s, the layer constants kLayerTile, kLayerStrength, and lighting.glsl.
uniform sampler2D u_flow;   // RG32F, m/s (x, z) per terrain sample, linear filtering
uniform bool u_has_flow;    // false: the level has no flow map (all water still)
uniform vec2 u_flow_terrain_size_m;

// Each phase lasts kFlowPhaseS; the two phases are half a period apart and each fades out
// (weight 0) at the moment its offset jumps back, so no reset is ever seen. 1.6 s keeps the
// stretch of the pattern small at stream speeds (1 m/s moves it 1.6 m over a 3..13 m tile).
const float kFlowPhaseS = 1.6;
// The blend surface: below kStillBelowMPerS water is still (the planar layers as they are),
// above kFlowingAboveMPerS it is wholly flowing; between, both states mix by smoothstep.
const float kStillBelowMPerS = 0.03;
const float kFlowingAboveMPerS = 0.4;
// Foam streaks: how much longer they are along the flow than across, and the speed at which
// they reach full strength.
const float kStreakStretch = 9.0;
const float kStreakFullMPerS = 2.0;

// The flow at a world point, bilinear between the samples around it.
vec2 flow_at(vec2 xz_m) {
  if (!u_has_flow) return vec2(0.0);
  vec2 size = vec2(textureSize(u_flow, 0));
  vec2 uv = (xz_m / u_flow_terrain_size_m * (size - 1.0) + 0.5) / size;
  return texture(u_flow, uv).rg;
}

// 0 for still water, 1 for flowing: the blend surface's weight.
float flowing_weight(vec2 flow_m_s) {
  return smoothstep(kStillBelowMPerS, kFlowingAboveMPerS, length(flow_m_s));
}

// The detail layers' slope carried along `flow_m_s`: two copies of the layers, each offset by
// the distance the flow moved them since its phase began, cross-faded with triangle weights.
vec2 advected_detail_slope(vec2 xz_m, vec2 flow_m_s) {
  float phase0 = fract(u_time_s / kFlowPhaseS);
  float phase1 = fract(phase0 + 0.5);
  float weight0 = 1.0 - abs(2.0 * phase0 - 1.0);  // 0 at the jump, 1 half way
  vec2 slope = vec2(0.0);
  for (int k = 0; k < 3; ++k) {
    // The second copy is shifted by half a tile, so the fades do not pulse in one place.
    vec2 uv0 = (xz_m - flow_m_s * (phase0 * kFlowPhaseS)) / kLayerTile[k];
    vec2 uv1 = (xz_m - flow_m_s * (phase1 * kFlowPhaseS)) / kLayerTile[k] + 0.5;
    vec2 s = texture(u_detail_slopes, uv0).rg * weight0 +
             texture(u_detail_slopes, uv1).rg * (1.0 - weight0);
    slope += s * kLayerStrength[k];
  }
  // Cross-fading two uncorrelated copies lowers the slope's RMS by up to sqrt(2) half way
  // between: brought back so flowing water is as rough as still water at every phase.
  return slope * inversesqrt(weight0 * weight0 + (1.0 - weight0) * (1.0 - weight0));
}

// Still water's detail normal `still_n` and the flowing state's, blended by the flow's speed.
vec3 flow_blended_normal(vec3 base_n, vec3 still_n, vec2 xz_m, vec2 flow_m_s) {
  float w = flowing_weight(flow_m_s);
  if (w <= 0.0) return still_n;
  // Flowing water is rougher: the advected layers at 1.6 times the still tilt.
  vec2 slope = advected_detail_slope(xz_m, flow_m_s) * 1.6;
  vec3 flowing_n = normalize(base_n + vec3(-slope.x, 0.0, -slope.y));
  return normalize(mix(still_n, flowing_n, w));
}

// Foam streaks: the slope tile's magnitude looked up in the flow's own frame, stretched along
// it and advected with it (the same two phases), thresholded into thin bright lines. 0..1.
float flow_streaks(vec2 xz_m, vec2 flow_m_s) {
  float speed = length(flow_m_s);
  if (speed < kStillBelowMPerS) return 0.0;
  vec2 along = flow_m_s / speed;
  vec2 across = vec2(-along.y, along.x);
  float phase0 = fract(u_time_s / kFlowPhaseS);
  float phase1 = fract(phase0 + 0.5);
  float weight0 = 1.0 - abs(2.0 * phase0 - 1.0);
  // Lengths in the flow frame: streaks 9 times longer than wide, about 0.6 m apart.
  vec2 p0 = xz_m - flow_m_s * (phase0 * kFlowPhaseS);
  vec2 p1 = xz_m - flow_m_s * (phase1 * kFlowPhaseS);
  vec2 uv0 = vec2(dot(p0, along) / kStreakStretch, dot(p0, across)) / kLayerTile[1];
  vec2 uv1 = vec2(dot(p1, along) / kStreakStretch, dot(p1, across)) / kLayerTile[1] + 0.37;
  float m = length(texture(u_detail_slopes, uv0).rg) * weight0 +
            length(texture(u_detail_slopes, uv1).rg) * (1.0 - weight0);
  float streak = smoothstep(1.4, 2.2, m);
  return streak * smoothstep(kStillBelowMPerS, kStreakFullMPerS, speed);
}

// Foam lit like the water body's top: white under the sun and the sky. (lighting.glsl)
vec3 flow_foam_color() {
  return vec3(0.9) * (kSunColor * max(u_sun_dir.y, 0.0) * 0.7 + ambient_light(vec3(0.0, 1.0, 0.0)));
}
