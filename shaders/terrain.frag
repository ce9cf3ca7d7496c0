#version 450 core
#include "common/lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;
out vec4 o_color;

uniform vec2 u_height_range_m;  // terrain min and max height

// Cheap value noise for a little colour variation; no texture needed.
float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }
float value_noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}

void main() {
  vec3 n = normalize(v_normal);
  float slope = 1.0 - n.y;  // 0 flat, 1 vertical
  float h = (v_world_pos.y - u_height_range_m.x) / max(u_height_range_m.y - u_height_range_m.x, 1e-3);
  float variation = value_noise(v_world_pos.xz * 0.08) * 0.6 + value_noise(v_world_pos.xz * 0.5) * 0.4;

  vec3 grass = mix(vec3(0.16, 0.30, 0.08), vec3(0.30, 0.38, 0.12), variation);
  vec3 dry = vec3(0.42, 0.38, 0.24);
  vec3 rock = mix(vec3(0.36, 0.34, 0.31), vec3(0.48, 0.45, 0.41), variation);
  vec3 albedo = mix(grass, dry, smoothstep(0.55, 0.9, h + variation * 0.1));
  albedo = mix(albedo, rock, smoothstep(0.18, 0.35, slope + variation * 0.05));

  float sun = max(dot(n, u_sun_dir), 0.0);
  vec3 lit = albedo * (kSunColor * sun * 1.1 + ambient_light(n) * 0.45);
  o_color = vec4(apply_haze(lit, v_world_pos), 1.0);  // linear HDR
}
