// The terrain's colour at a world point with unit normal n, in linear HDR: grass, dry grass
// higher up, rock on slopes (the layered material of terrain_material.glsl when that effect
// is on), lit by the sun and sky and hazed with distance. Shared by the full mesh
// (terrain.frag) and the LOD patches (terrain_lod.frag), in the main view and the captures.
#include "common/lighting.glsl"

uniform vec2 u_height_range_m;  // terrain min and max height

#include "common/noise.glsl"
#include "common/terrain_material.glsl"

// The plain colouring, without the material layers.
vec3 plain_albedo(vec3 world_pos, float slope, float h) {
  float variation = value_noise(world_pos.xz * 0.08) * 0.6 + value_noise(world_pos.xz * 0.5) * 0.4;

  vec3 grass = mix(vec3(0.16, 0.30, 0.08), vec3(0.30, 0.38, 0.12), variation);
  vec3 dry = vec3(0.42, 0.38, 0.24);
  vec3 rock = mix(vec3(0.36, 0.34, 0.31), vec3(0.48, 0.45, 0.41), variation);
  vec3 albedo = mix(grass, dry, smoothstep(0.55, 0.9, h + variation * 0.1));
  return mix(albedo, rock, smoothstep(0.18, 0.35, slope + variation * 0.05));
}

vec4 shade_terrain(vec3 world_pos, vec3 n) {
  float slope = 1.0 - n.y;  // 0 flat, 1 vertical
  float h = (world_pos.y - u_height_range_m.x) / max(u_height_range_m.y - u_height_range_m.x, 1e-3);
  vec3 albedo = u_terrain_materials ? terrain_material_albedo(world_pos, n, h)
                                    : plain_albedo(world_pos, slope, h);

  float sun = max(dot(n, u_sun_dir), 0.0);
  vec3 lit = albedo * (kSunColor * sun * 1.1 + ambient_light(n) * 0.45);
  return vec4(apply_haze(lit, world_pos), 1.0);
}
