// The terrain's layered procedural material (effect terrain_materials, level key
// render.terrain_material): grass, dry grass on high ground, rock on steep slopes, sand or mud
// within the shore band of the nearest water, and a wet band that darkens the ground just
// above that water's level. Detail at two scales of value noise, projected three ways
// (triplanar) where the ground is steep so cliffs are not smeared along their fall line.
// Needs value_noise() (noise.glsl, included before it).

uniform bool u_terrain_materials;
// Per terrain sample (level/shore_field.h): r = metres to the nearest wet sample, g = its
// surface's level in metres.
uniform sampler2D u_shore;
uniform vec2 u_terrain_extent_m;
uniform vec3 u_grass_color;
uniform vec3 u_dry_color;
uniform vec3 u_rock_color;
uniform vec3 u_shore_color;
uniform float u_rock_cos;  // cos(rock_slope_deg): ground whose normal's y is below it is rock
uniform float u_shore_band_m;
uniform float u_wet_band_m;
uniform vec2 u_detail_scales_m;  // coarse, fine wavelengths
// The surfaces whose simulated heights the wet band follows (render::WetBandSurface): each
// one's heights (R32F, texel (i, j) = cell (i, j)), grid origin x, z (cell (0, 0)'s centre),
// cell size and still level, and size in cells.
const int kMaxWetBandSurfaces = 4;
uniform int u_ripple_count;
uniform sampler2D u_ripple_heights[kMaxWetBandSurfaces];
uniform vec4 u_ripple_grid[kMaxWetBandSurfaces];
uniform ivec2 u_ripple_size[kMaxWetBandSurfaces];

// The water's height at a point whose nearest water stands at `level_m`: the simulated height
// of a followed surface at that level whose grid holds the point, else the still level.
float water_height_at(vec2 xz_m, float level_m) {
  for (int k = 0; k < u_ripple_count; ++k) {
    vec4 grid = u_ripple_grid[k];
    vec2 size = vec2(u_ripple_size[k]);
    vec2 cell = (xz_m - grid.xy) / grid.z;
    if (abs(grid.w - level_m) > 1e-3 || any(lessThan(cell, vec2(0.0))) ||
        any(greaterThan(cell, size - 1.0)))
      continue;
    return level_m + textureLod(u_ripple_heights[k], (cell + 0.5) / size, 0.0).r;
  }
  return level_m;
}

// Detail noise at one wavelength: on the ground plane where it is flat enough, blended over
// the three axis planes (weights |n|^4) where it is steep.
float material_noise(vec3 p, vec3 n, float scale_m, bool triplanar) {
  if (!triplanar) return value_noise(p.xz / scale_m);
  vec3 w = pow(abs(n), vec3(4.0));
  w /= w.x + w.y + w.z;
  return value_noise(p.zy / scale_m) * w.x + value_noise(p.xz / scale_m) * w.y +
         value_noise(p.xy / scale_m) * w.z;
}

// The nearest water's distance (m) and level (m) at a world point, bilinear between samples.
vec2 shore_at(vec2 xz_m) {
  vec2 size = vec2(textureSize(u_shore, 0));
  return texture(u_shore, (xz_m / u_terrain_extent_m * (size - 1.0) + 0.5) / size).rg;
}

vec3 terrain_material_albedo(vec3 world_pos, vec3 n, float height_01) {
  // Steep where the normal is within 0.1 of the rock threshold or past it: only there is the
  // triplanar projection paid for.
  bool steep = n.y < u_rock_cos + 0.1;
  float coarse = material_noise(world_pos, n, u_detail_scales_m.x, steep);
  float fine = material_noise(world_pos, n, u_detail_scales_m.y, steep);

  vec3 grass = u_grass_color * (0.8 + 0.45 * coarse);
  vec3 albedo = mix(grass, u_dry_color * (0.9 + 0.2 * coarse),
                    smoothstep(0.55, 0.9, height_01 + coarse * 0.1));
  float rock = smoothstep(u_rock_cos + 0.04, u_rock_cos - 0.04, n.y + (coarse - 0.5) * 0.06);
  albedo = mix(albedo, u_rock_color * (0.75 + 0.5 * fine), rock);

  vec2 shore = shore_at(world_pos.xz);
  float to_water_m = shore.r, level_m = shore.g;
  // The shore band: sand (or mud) up to u_shore_band_m from the water, its edge broken by the
  // fine noise, and no higher above the water than the band is wide.
  float edge_m = to_water_m + (fine - 0.5) * 0.6 * u_shore_band_m;
  float sand = (1.0 - smoothstep(0.6 * u_shore_band_m, u_shore_band_m, edge_m)) *
               (1.0 - smoothstep(0.5 * u_shore_band_m, u_shore_band_m, world_pos.y - level_m));
  albedo = mix(albedo, u_shore_color * (0.85 + 0.3 * fine), sand * (1.0 - rock * 0.5));
  // The wet band: darker from below the water up to u_wet_band_m above it, its top edge
  // ragged and riding on the simulated surface where it is followed; only near that water (a
  // dry valley at the same height elsewhere stays dry).
  float near_water = 1.0 - smoothstep(u_shore_band_m, 2.0 * u_shore_band_m + 1.0, to_water_m);
  if (near_water > 0.0 && u_wet_band_m > 1e-4) {
    float water_m = water_height_at(world_pos.xz, level_m);
    float above_m = world_pos.y - water_m - (fine - 0.5) * 0.4 * u_wet_band_m;
    float wet = (1.0 - smoothstep(0.0, u_wet_band_m, above_m)) * near_water;
    albedo *= mix(1.0, 0.55, wet);
  }
  return albedo * (0.9 + 0.2 * fine);
}
