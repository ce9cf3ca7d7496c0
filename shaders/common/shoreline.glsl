// Shorelines (effect shoreline): where water meets the terrain there is no hard line. The
// water fades into the ground behind it by how much water the view ray crosses to reach that
// ground, and a band of foam lies where the water is shallow, along the simulated waterline:
// the water's depth is measured from the displaced surface, so the band moves with the
// ripples, and crests whiten more than troughs. Needs value_noise() (noise.glsl) and the
// lighting of lighting.glsl.

uniform bool u_shoreline;

// Water thinner than this along the view ray shows the ground under it (metres).
const float kShoreFadeM = 0.6;
// The foam band: water shallower than this, vertically (metres).
const float kFoamDepthM = 0.7;
// Foam gained per metre the simulated surface stands above its still level.
const float kFoamPerCrestM = 6.0;

// `color`: the shaded water; `ground`: the opaque scene straight behind it; `through_m`: metres
// of water along the view ray down to that ground; `depth_m`: the water's vertical depth
// there; `height_m`: the simulated height above the still level.
vec3 apply_shoreline(vec3 color, vec3 ground, float through_m, float depth_m, vec2 xz_m,
                     float height_m, float time_s) {
  float band = 1.0 - smoothstep(0.0, kFoamDepthM, depth_m);
  if (band > 0.0) {
    // Two drifting noise scales break the band into patches and streaks.
    float pattern = value_noise(xz_m * 1.3 + vec2(0.21, 0.13) * time_s) * 0.6 +
                    value_noise(xz_m * 4.1 - vec2(0.17, 0.29) * time_s) * 0.4;
    float foam = band * smoothstep(0.2, 0.55, pattern * band + height_m * kFoamPerCrestM);
    vec3 foam_color = vec3(0.9) * (kSunColor * max(u_sun_dir.y, 0.0) * 0.8 +
                                   ambient_light(vec3(0.0, 1.0, 0.0)) * 0.5);
    color = mix(color, foam_color, foam * 0.9);
  }
  return mix(ground, color, smoothstep(0.0, kShoreFadeM, through_m));
}
