// Caustics on what lies under the water (the bed, props), from the surface's light map
// (render/water_surface_effects.h, shaders/caustics.vert): the map is laid out in the still
// water's frame, so a bed point d metres down reads it where the still-water ray that reaches
// it entered the surface.
uniform bool u_caustics;
uniform sampler2D u_caustics_light;    // R32F, 1 = still water's light
uniform vec2 u_caustics_still_shift_per_m;
uniform float u_caustics_depth_m;      // the depth the map was splatted at

// Of the light on the bed, the share that is the sun's direct light (the rest, the sky's
// ambient, is not focused by the waves).
const float kCausticSunShare = 0.8;
// Depth (m) over which the pattern fades in from the shoreline, where the water is too
// shallow to focus the light.
const float kCausticShoreFadeM = 0.5;

// `scene` (the colour of the bed at world point bed_m, as the opaque pass lit it) with the
// waves' caustics: brighter where they focus the sun, darker where they spread it; faded in
// over the shallowest half metre and as the sunlight travels down through the fog. grid_uv: texture coordinates on the surface's grid (texel = cell).
vec3 apply_caustics(vec3 scene, vec3 bed_m, float level_m, float fog_density, vec2 grid_min_uv,
                    vec2 grid_max_uv, vec2 still_grid_uv) {
  float depth_m = level_m - bed_m.y;
  if (depth_m <= 0.0) return scene;
  if (any(lessThan(still_grid_uv, grid_min_uv)) || any(greaterThan(still_grid_uv, grid_max_uv)))
    return scene;
  float light = texture(u_caustics_light, still_grid_uv).r;
  float focus = min(depth_m / kCausticShoreFadeM, 1.0);
  float sun_path_m = depth_m * length(vec3(u_caustics_still_shift_per_m, 1.0));
  float strength = focus * exp(-fog_density * sun_path_m);
  return scene * (1.0 + (light - 1.0) * strength * kCausticSunShare);
}
