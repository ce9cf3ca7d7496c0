#version 450 core
// The water surface: planar reflection (two captures blended, or the sky; each capture looked
// up by projecting the water point or by marching the reflected ray through its depth), refraction of the
// opaque scene with the cut-off mask, depth fog, Schlick Fresnel and the sun's highlight, on
// a normal from the simulated heights and animated fBm detail layers. Linear HDR out.
#include "common/lighting.glsl"
#include "common/water_mask.glsl"
#include "common/noise.glsl"
#include "common/shoreline.glsl"
#include "common/tone_balance.glsl"
#include "common/underwater.glsl"
#include "common/caustics.glsl"
#include "common/foam.glsl"

in vec3 v_world_pos;
in vec3 v_normal;  // from the simulated heights
in float v_height_m;
out vec4 o_color;

uniform float u_level_m;
uniform vec3 u_fog_color;
uniform float u_fog_density;  // per metre of water travelled
uniform vec2 u_viewport_size;
uniform mat4 u_inverse_projection;
uniform mat4 u_view;
uniform mat4 u_inverse_view;
uniform float u_time_s;

uniform sampler2D u_scene_color;  // the opaque pass, copied
uniform sampler2D u_scene_depth;
uniform sampler2D u_cutoff;       // 1 where water is in front
uniform sampler2D u_detail_slopes;

uniform sampler2D u_reflection_a;  // older capture
uniform sampler2D u_reflection_b;  // newer capture
uniform mat4 u_reflection_vp_a;
uniform mat4 u_reflection_vp_b;
uniform bool u_has_a;
uniform bool u_has_b;
uniform float u_blend_w;  // weight of b
uniform sampler2D u_reflection_depth_a;  // window depth [0, 1] of each capture
uniform sampler2D u_reflection_depth_b;
uniform bool u_march;                // follow the reflected ray through the capture's depth
uniform int u_march_steps;           // linear steps from the water point to the capture's edge
uniform int u_march_refine_steps;    // binary steps between the last two
uniform float u_march_thickness_m;   // how far behind a stored surface a ray still meets it
// Row 3 of each capture's inverse view-projection: clip w (metres along its view axis) of the
// point an NDC position and depth stand for.
uniform vec4 u_reflection_w_row_a;
uniform vec4 u_reflection_w_row_b;
uniform vec3 u_scene_min_m;  // a box around everything a capture can hold (terrain, props)
uniform vec3 u_scene_max_m;

uniform bool u_reflection;
uniform bool u_refraction;
uniform bool u_fresnel;
uniform bool u_fog;
uniform bool u_specular;
uniform bool u_detail_normals;
uniform float u_fresnel_exponent;
uniform float u_distortion;
uniform float u_heights_view_m;  // > 0: show the simulated heights, full colour at this many m
uniform bool u_tone_balance;
uniform float u_tone_balance_strength;  // [0, 1], see tone_balance.glsl
uniform bool u_eye_under;  // the eye is in this surface's water: drawn as seen from below

// This surface's grid (as water.vert has it), for its per-cell textures (foam, caustics).
uniform ivec2 u_grid_size;
uniform vec2 u_origin_m;  // world x, z of cell (0, 0)
uniform float u_cell_m;

// Texture coordinates of world point xz on the surface's per-cell textures (texel = cell).
vec2 grid_uv(vec2 xz) {
  return ((xz - u_origin_m) / u_cell_m + 0.5) / vec2(u_grid_size);
}

const float kR0 = 0.02;  // normal-incidence reflectance of water

// Tile sizes in metres and speeds in m/s with prime ratios, so the layers' repeats never
// line up; the directions differ so the pattern does not slide as one.
const vec3 kLayerTile = vec3(13.0, 7.0, 3.0);
const vec2 kLayerVelocity[3] = vec2[3](vec2(0.31, 0.17), vec2(-0.23, 0.29), vec2(0.11, -0.37));
const vec3 kLayerStrength = vec3(0.07, 0.05, 0.035);  // typical tilt of each layer

#include "common/flow.glsl"

vec3 detail_normal(vec3 base) {
  vec2 slope = vec2(0.0);
  for (int k = 0; k < 3; ++k) {
    vec2 uv = (v_world_pos.xz + kLayerVelocity[k] * u_time_s) / kLayerTile[k];
    slope += texture(u_detail_slopes, uv).rg * kLayerStrength[k];
  }
  return normalize(base + vec3(-slope.x, 0.0, -slope.y));
}

vec3 view_point(vec2 uv, float depth) {
  vec4 p = u_inverse_projection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  return p.xyz / p.w;
}

vec3 capture_sample(sampler2D capture, mat4 view_proj, vec2 bend) {
  vec4 clip = view_proj * vec4(v_world_pos.x, u_level_m, v_world_pos.z, 1.0);
  vec2 uv = clip.xy / clip.w * 0.5 + 0.5 + bend;
  return texture(capture, clamp(uv, vec2(0.001), vec2(0.999))).rgb;
}

// Far enough along a ray that it has left every capture's frustum (metres); rays that never
// leave (parallel to a side) stop here.
const float kMarchFarM = 1.0e5;

// The capture's colour where the ray origin + t dir (t >= 0, metres) first meets what the
// capture saw, found in the capture's clip space: the ray is clipped to the capture's frustum
// (Liang-Barsky on the homogeneous line c0 + t cd), its image there is walked in
// u_march_steps steps in NDC (where depth is linear too), spaced quadratically so the steps
// near the water point, where the shore and near objects lie, are short. A step behind the
// stored depth is refined by u_march_refine_steps halvings to where the ray went behind; the
// ray met the surface there if that surface lies no more than u_march_thickness_m nearer
// than the ray just before (depths as clip w, metres along the capture's view axis),
// otherwise it only passed behind something the capture sees in front of it, and goes on; a
// ray still behind it at the end shows what hid it (it met something out of the capture's
// sight, most likely that object's far side). A capture
// taken from this eye sees the ray end on, so every step samples the texel the plain lookup
// reads. Returns false where the ray leaves the capture through a side (or starts outside it)
// before it meets anything: the caller falls back to the plain lookup there. A ray that
// leaves the scene's box unblocked shows the sky, one that reaches the capture's far plane
// first the capture's sky where it left.
float stored_w(vec4 w_row, vec2 ndc_xy, float depth_ndc) {
  return 1.0 / dot(w_row, vec4(ndc_xy, depth_ndc, 1.0));
}

bool march_capture(sampler2D capture, sampler2D depth, mat4 view_proj, vec4 w_row,
                   vec3 origin, vec3 dir, out vec3 color) {
  color = vec3(0.0);
  vec4 c0 = view_proj * vec4(origin, 1.0);
  vec4 cd = view_proj * vec4(dir, 0.0);
  float t_in = 0.0, t_out = kMarchFarM;
  bool enters_by_side = false, leaves_by_side = false;
  // The six planes w ± x, w ± y, w ± z >= 0, each a + b t along the ray.
  for (int k = 0; k < 6; ++k) {
    int axis = k / 2;
    float sign = (k % 2 == 0) ? 1.0 : -1.0;
    float a = c0.w + sign * c0[axis];
    float b = cd.w + sign * cd[axis];
    if (abs(b) < 1e-9) {
      if (a < 0.0) return false;
      continue;
    }
    float t = -a / b;
    if (b > 0.0) {
      if (t > t_in) {
        t_in = t;
        enters_by_side = axis < 2;
      }
    } else if (t < t_out) {
      t_out = t;
      leaves_by_side = axis < 2;
    }
  }
  // Past the scene's box there is nothing to meet but the sky.
  vec3 box_exit = max((u_scene_min_m - origin) / dir, (u_scene_max_m - origin) / dir);
  float t_box = min(min(box_exit.x, box_exit.y), box_exit.z);
  bool leaves_scene = t_box < t_out;
  if (leaves_scene) {
    t_out = t_box;
    leaves_by_side = false;
  }
  if (t_in >= t_out || enters_by_side) return false;
  vec4 clip_in = c0 + t_in * cd, clip_out = c0 + t_out * cd;
  vec3 ndc_in = clip_in.xyz / clip_in.w, ndc_out = clip_out.xyz / clip_out.w;
  // 1 / w is linear along the ray's image too.
  float inverse_w_in = 1.0 / clip_in.w, inverse_w_out = 1.0 / clip_out.w;
  float lo = 0.0;
  bool hidden = false;  // the last step was behind something the ray passed behind
  vec2 hidden_uv = vec2(0.0);
  for (int i = 1; i <= u_march_steps; ++i) {
    float s = float(i) / float(u_march_steps);
    s *= s;
    vec3 p = mix(ndc_in, ndc_out, s);
    if (p.z * 0.5 + 0.5 < texture(depth, clamp(p.xy * 0.5 + 0.5, 0.0, 1.0)).r) {
      lo = s;
      hidden = false;
      continue;
    }
    // Behind what the capture holds here: close in on where the ray went behind it.
    float before = lo, hi = s;
    for (int k = 0; k < u_march_refine_steps; ++k) {
      float mid = 0.5 * (before + hi);
      vec3 q = mix(ndc_in, ndc_out, mid);
      if (q.z * 0.5 + 0.5 >= texture(depth, clamp(q.xy * 0.5 + 0.5, 0.0, 1.0)).r) {
        hi = mid;
      } else {
        before = mid;
      }
    }
    vec3 q = mix(ndc_in, ndc_out, hi);
    vec2 uv = clamp(q.xy * 0.5 + 0.5, vec2(0.001), vec2(0.999));
    float stored = texture(depth, uv).r * 2.0 - 1.0;
    float w_before = 1.0 / mix(inverse_w_in, inverse_w_out, before);
    // The ray met the surface if it was (nearly) in front of it just before; a surface much
    // nearer than that is something the ray passed behind, out of the capture's sight.
    if (stored_w(w_row, q.xy, stored) > w_before - u_march_thickness_m) {
      color = texture(capture, uv).rgb;
      return true;
    }
    if (!hidden) hidden_uv = uv;
    hidden = true;
    lo = s;
  }
  // Still out of sight at the end: it met something the capture cannot see, most likely the
  // back of what hid it.
  if (hidden) {
    color = texture(capture, hidden_uv).rgb;
    return true;
  }
  if (leaves_by_side) return false;
  color = leaves_scene ? sky_color(dir)
                       : texture(capture, clamp(ndc_out.xy * 0.5 + 0.5, vec2(0.001), vec2(0.999))).rgb;
  return true;
}

// How much of the normal's tilt the marched ray is reflected about: the plain lookup bends by
// u_distortion screen fractions per unit of tilt, and a ray reflected about a normal tilted by
// k turns by 2k radians, about 2k screen heights at the levels' ~55 degree (~1 rad) field of
// view; so a tilt scaled by u_distortion / 2 bends the marched reflection about as much (the
// full tilt of the detail normals would smear it some 50 times more).
const float kMarchTiltPerDistortion = 0.5;

// One capture's reflection of this fragment, by either lookup.
vec3 capture_reflection(sampler2D capture, sampler2D depth, mat4 view_proj, vec4 w_row,
                        vec3 march_dir, vec2 bend) {
  if (u_march) {
    vec3 marched;
    vec3 origin = vec3(v_world_pos.x, u_level_m, v_world_pos.z);
    if (march_capture(capture, depth, view_proj, w_row, origin, march_dir, marched)) {
      return marched;
    }
  }
  return capture_sample(capture, view_proj, bend);
}

// This fragment seen from an eye under the surface: Snell's window onto the sky (along the
// bent ray) or onto the scene above (the opaque pass at the pixel, bent by the normal), total
// reflection of the water body outside it. The fog up to the surface is the underwater
// pass's (scene_renderer), as for everything else the eye sees from in the water.
vec3 seen_from_below(vec3 n, vec3 view_dir, vec2 bend) {
  vec3 exit_dir = snell_exit_direction(view_dir, n);
  vec2 uv = gl_FragCoord.xy / u_viewport_size;
  vec3 above = texture(u_scene_depth, uv).r >= 1.0 ? sky_color(exit_dir)
                                                   : texture(u_scene_color, uv + bend).rgb;
  return surface_from_below(exit_dir, n, above, water_body_color(u_fog_color));
}

void main() {
  if (!painted_here(v_world_pos.xz)) discard;
  if (u_heights_view_m > 0.0) {
    // A debug view of the simulation alone: grey at the still level, red above, blue below.
    float s = clamp(v_height_m / u_heights_view_m, -1.0, 1.0);
    vec3 towards = s > 0.0 ? vec3(1.0, 0.04, 0.02) : vec3(0.02, 0.08, 1.0);
    o_color = vec4(mix(vec3(0.18), towards, abs(s)), 1.0);
    return;
  }

  vec3 n = normalize(v_normal);
  vec2 flow_m_s = flow_at(v_world_pos.xz);
  if (u_detail_normals) n = flow_blended_normal(normalize(v_normal), detail_normal(n),
                                                v_world_pos.xz, flow_m_s);
  vec3 view_dir = normalize(v_world_pos - u_camera_pos);
  vec2 bend = n.xz * u_distortion;
  if (u_eye_under) {
    o_color = vec4(seen_from_below(n, view_dir, bend), 1.0);  // linear HDR, no haze in water
    return;
  }

  // Reflection: the blend of the group's two latest captures, each reprojected through the
  // view it was rendered with; the sky where there is no capture yet.
  vec3 sky = sky_color(reflect(view_dir, n));
  vec3 reflection = sky;
  if (u_reflection && u_has_b) {
    // The marched ray: the view ray reflected about the normal with its tilt scaled (see
    // kMarchTiltPerDistortion), kept above the plane so it can meet what a capture holds.
    float tilt = u_distortion * kMarchTiltPerDistortion;
    vec3 march_normal = normalize(vec3(n.x * tilt, n.y, n.z * tilt));
    vec3 march_dir = reflect(view_dir, march_normal);
    march_dir.y = max(march_dir.y, 1e-3);
    vec3 older = u_has_a ? capture_reflection(u_reflection_a, u_reflection_depth_a,
                                              u_reflection_vp_a, u_reflection_w_row_a,
                                              march_dir, bend)
                         : sky;
    vec3 newer = capture_reflection(u_reflection_b, u_reflection_depth_b, u_reflection_vp_b,
                                    u_reflection_w_row_b, march_dir, bend);
    reflection = mix(older, newer, u_blend_w);
  }

  // The water body lit from above, what deep water fades into.
  vec3 body = water_body_color(u_fog_color);
  vec3 refracted = body;
  if (u_refraction) {
    vec2 uv = gl_FragCoord.xy / u_viewport_size;
    vec2 bent = uv + bend;
    // Stencil cut-off: bend the lookup only onto pixels where water is in front.
    if (texture(u_cutoff, bent).r < 0.5) bent = uv;
    vec3 scene = texture(u_scene_color, bent).rgb;
    if (u_caustics) {
      vec3 bed_m = (u_inverse_view * vec4(view_point(bent, texture(u_scene_depth, bent).r), 1.0)).xyz;
      vec2 still_xz = bed_m.xz - u_caustics_still_shift_per_m * (u_level_m - bed_m.y);
      // The map is lit between the outermost vertices; half a cell in from them its filtered
      // texels are all lit.
      scene = apply_caustics(scene, bed_m, u_level_m, u_fog_density,
                             grid_uv(u_origin_m + 0.5 * u_cell_m),
                             grid_uv(u_origin_m + (vec2(u_grid_size) - 1.5) * u_cell_m),
                             grid_uv(still_xz));
    }
    if (u_fog) {
      float scene_m = length(view_point(bent, texture(u_scene_depth, bent).r));
      float surface_m = length((u_view * vec4(v_world_pos, 1.0)).xyz);
      float through_water_m = max(scene_m - surface_m, 0.0);
      float k = exp(-u_fog_density * through_water_m);
      refracted = mix(body, scene, k);
    } else {
      refracted = scene;
    }
  }

  float cos_theta = clamp(dot(-view_dir, n), 0.0, 1.0);
  float fresnel = u_fresnel ? kR0 + (1.0 - kR0) * pow(1.0 - cos_theta, u_fresnel_exponent) : 0.5;
  if (u_tone_balance) {
    refracted = tone_balanced_refraction(refracted, reflection, u_tone_balance_strength);
  }
  vec3 color = mix(refracted, reflection, fresnel);
  if (u_specular) {
    color += kSunColor * pow(max(dot(reflect(view_dir, n), u_sun_dir), 0.0), 600.0) * 3.0;
  }
  color = mix(color, flow_foam_color(), flow_streaks(v_world_pos.xz, flow_m_s));
  if (u_shoreline) {
    // The ground straight behind this pixel, unbent: the fade must meet the terrain's own
    // edge there.
    vec2 uv = gl_FragCoord.xy / u_viewport_size;
    float scene_m = length(view_point(uv, texture(u_scene_depth, uv).r));
    float surface_m = length((u_view * vec4(v_world_pos, 1.0)).xyz);
    float through_m = max(scene_m - surface_m, 0.0);
    color = apply_shoreline(color, texture(u_scene_color, uv).rgb, through_m,
                            through_m * max(-view_dir.y, 0.0), v_world_pos.xz, v_height_m,
                            u_time_s);
  }
  if (u_foam) {
    float noise = texture(u_detail_slopes, v_world_pos.xz / 1.7).r;
    color = apply_foam(color, texture(u_foam_amount, grid_uv(v_world_pos.xz)).r, noise, n);
  }
  o_color = vec4(apply_haze(color, v_world_pos), 1.0);  // linear HDR
}
