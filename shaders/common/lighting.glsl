// Shared sun, sky and haze: the terrain, the sky and the water must agree on them.

uniform vec3 u_sun_dir;       // unit vector towards the sun
uniform vec3 u_camera_pos;    // metres
uniform float u_haze_per_m;   // aerial-perspective density, 1/m

const vec3 kSunColor = vec3(1.0, 0.93, 0.80);
const vec3 kZenithColor = vec3(0.18, 0.36, 0.72);
const vec3 kHorizonColor = vec3(0.70, 0.80, 0.90);
const vec3 kGroundColor = vec3(0.28, 0.27, 0.24);
const vec3 kBelowHorizonColor = vec3(0.52, 0.58, 0.62);  // distant haze, not ground

vec3 sky_color(vec3 dir) {
  float up = clamp(dir.y, -1.0, 1.0);
  vec3 sky = mix(kHorizonColor, kZenithColor, pow(max(up, 0.0), 0.6));
  sky = mix(sky, kBelowHorizonColor, smoothstep(0.0, -0.3, up));
  float sun = max(dot(dir, u_sun_dir), 0.0);
  sky += kSunColor * (pow(sun, 900.0) * 8.0 + pow(sun, 12.0) * 0.25);
  return sky;
}

// Hemispheric ambient light from the sky above and the ground below.
vec3 ambient_light(vec3 normal) {
  return mix(kGroundColor * 0.6, mix(kHorizonColor, kZenithColor, 0.5), normal.y * 0.5 + 0.5);
}

vec3 apply_haze(vec3 color, vec3 world_pos) {
  vec3 to_point = world_pos - u_camera_pos;
  float distance_m = length(to_point);
  float haze = 1.0 - exp(-distance_m * u_haze_per_m);
  return mix(color, sky_color(normalize(vec3(to_point.x, max(to_point.y, 0.0), to_point.z))), haze);
}
