#version 450 core
// The editor's mask overlay, pass 2: the terrain view (slope shading, then contour lines),
// under each surface's samples tinted in its own colour (the
// selected one outlined; where the ground stands at or above the surface's level, so no water
// shows, dimmer and hatched across), the Fill tool's ghost water (pale, striped) with its spill point
// ringed, and the brush circle, over the terrain positions of pass 1.
// Mask sample (i, j) lies at world (i, j) * size / (mask_size - 1), so the sample nearest a
// world point is round(point / size * (mask_size - 1)). tint() must match surface_tint() in
// editor/ui/mask_overlay.cpp.
uniform sampler2D positions;
uniform usampler2D mask;
uniform ivec2 mask_size;
uniform vec2 terrain_size_m;
uniform int show_mask;
uniform int selected_id;
uniform float mask_opacity;
uniform int brush_visible;
uniform vec2 brush_center_m;
uniform float brush_radius_m;
uniform vec3 brush_color;
uniform sampler2D preview;  // R8: 1 on the ghost water's samples
uniform sampler2D levels;   // R32F 256 x 256: surface id's level (m) at (id % 256, id / 256)
uniform int show_preview;
uniform vec2 spill_point_m;
uniform float spill_marker_radius_m;
// The terrain view (editor/model/terrain_view.h decides; this only draws).
uniform int show_contours;
uniform int show_slope;
uniform float contour_interval_m;
uniform int major_contour_every;
uniform float full_slope_rad;  // slope shading is full from this slope up
out vec4 color;

// `src` blended over `dst` (straight alpha); over(vec4(0), src) is src.
vec4 over(vec4 dst, vec4 src) {
  float a = src.a + dst.a * (1.0 - src.a);
  if (a <= 0.0) return vec4(0.0);
  return vec4((src.rgb * src.a + dst.rgb * dst.a * (1.0 - src.a)) / a, a);
}

// Contour lines of the ground height `y`: about one pixel wide (two for every
// major_contour_every-th), fading out where they would crowd closer than four pixels.
vec4 contours(float y, float y_per_pixel) {
  float metres_per_pixel = max(y_per_pixel, 1e-5);
  float crowding = 1.0 - smoothstep(0.125, 0.25, metres_per_pixel / contour_interval_m);
  float index = floor(y / contour_interval_m + 0.5);
  bool major = int(mod(index, float(major_contour_every))) == 0;
  float distance_px = abs(y - index * contour_interval_m) / metres_per_pixel;
  float half_width_px = major ? 1.0 : 0.5;
  float line = 1.0 - smoothstep(half_width_px, half_width_px + 1.0, distance_px);
  return vec4(vec3(0.12, 0.07, 0.03), line * crowding * (major ? 0.85 : 0.55));
}

// Steep ground: clear when flat, yellow to red as the slope nears full_slope_rad.
vec4 slope_shade(float cos_slope) {
  float t = clamp(acos(clamp(cos_slope, 0.0, 1.0)) / full_slope_rad, 0.0, 1.0);
  return vec4(mix(vec3(1.0, 0.85, 0.2), vec3(0.9, 0.1, 0.08), t), 0.6 * t);
}

// A ring about two pixels wide at `radius_m` around `center_m`: its coverage at `xz`.
float ring(vec2 xz, vec2 center_m, float radius_m) {
  float d = distance(xz, center_m);
  // Metres per pixel here; capped where the buffer jumps from one hill to the ground behind it.
  float metres_per_pixel = clamp(fwidth(d), 1e-4, radius_m * 0.25);
  return 1.0 - smoothstep(0.75, 1.75, abs(d - radius_m) / metres_per_pixel);
}

vec3 tint(uint id) {
  // The golden angle spreads neighbouring ids around the hue circle.
  float hue = fract(float(id) * 0.618034 + 0.55);
  vec3 rgb = clamp(abs(mod(hue * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return mix(vec3(1.0), rgb, 0.75);
}

uint id_at(ivec2 texel) {
  return texelFetch(mask, clamp(texel, ivec2(0), mask_size - 1), 0).r;
}

void main() {
  vec4 world = texelFetch(positions, ivec2(gl_FragCoord.xy), 0);
  float y_per_pixel = fwidth(world.y);  // before any branch: derivatives need every pixel
  if (world.a == 0.0) discard;  // sky
  vec2 xz = world.xz;
  vec4 c = vec4(0.0);
  if (show_slope != 0) c = over(c, slope_shade(world.a - 1.0));
  if (show_contours != 0) c = over(c, contours(world.y, y_per_pixel));
  if (show_mask != 0) {
    ivec2 texel = ivec2(floor(xz / terrain_size_m * vec2(mask_size - 1) + 0.5));
    uint id = id_at(texel);
    if (id != 0u) {
      bool selected = int(id) == selected_id;
      vec4 t = vec4(tint(id), selected ? mask_opacity : mask_opacity * 0.45);
      float level_m = texelFetch(levels, ivec2(int(id % 256u), int(id / 256u)), 0).r;
      if (world.y >= level_m) {
        // Painted but dry: hatched against the ghost water's stripes, a quarter as strong between.
        float hatch = step(5.0, mod(gl_FragCoord.x - gl_FragCoord.y, 6.0));
        t.a *= mix(0.25, 1.0, hatch);
      }
      // The selected surface's shore: a sample with a neighbour of another id.
      if (selected && (id_at(texel + ivec2(1, 0)) != id || id_at(texel - ivec2(1, 0)) != id ||
                       id_at(texel + ivec2(0, 1)) != id || id_at(texel - ivec2(0, 1)) != id)) {
        t = vec4(mix(tint(id), vec3(1.0), 0.5), min(1.0, mask_opacity + 0.4));
      }
      c = over(c, t);
    }
  }
  if (show_preview != 0) {
    ivec2 texel = ivec2(floor(xz / terrain_size_m * vec2(mask_size - 1) + 0.5));
    if (texelFetch(preview, clamp(texel, ivec2(0), mask_size - 1), 0).r > 0.5) {
      // Diagonal stripes tell water to come from water that is there.
      float stripe = step(4.0, mod(gl_FragCoord.x + gl_FragCoord.y, 8.0));
      c = vec4(mix(vec3(0.55, 0.85, 1.0), vec3(0.85, 0.95, 1.0), stripe), 0.55);
    }
    c = mix(c, vec4(1.0, 0.3, 0.2, 1.0), ring(xz, spill_point_m, spill_marker_radius_m));
  }
  if (brush_visible != 0) {
    float d = distance(xz, brush_center_m);
    if (d < brush_radius_m) c = vec4(mix(c.rgb, brush_color, 0.25 / max(c.a + 0.25, 0.25)),
                                     max(c.a, 0.12));
    c = mix(c, vec4(brush_color, 1.0), ring(xz, brush_center_m, brush_radius_m));
  }
  if (c.a <= 0.0) discard;
  color = c;
}
