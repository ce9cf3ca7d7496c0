#version 450 core
// The water surface: planar reflection (two captures blended, or the sky), refraction of the
// opaque scene with the cut-off mask, depth fog, Schlick Fresnel and the sun's highlight, on
// a normal from the simulated heights and animated fBm detail layers. Linear HDR out.
#include "common/lighting.glsl"
#include "common/water_mask.glsl"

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

uniform bool u_reflection;
uniform bool u_refraction;
uniform bool u_fresnel;
uniform bool u_fog;
uniform bool u_specular;
uniform bool u_detail_normals;
uniform float u_fresnel_exponent;
uniform float u_distortion;
uniform float u_heights_view_m;  // > 0: show the simulated heights, full colour at this many m

const float kR0 = 0.02;  // normal-incidence reflectance of water

// Tile sizes in metres and speeds in m/s with prime ratios, so the layers' repeats never
// line up; the directions differ so the pattern does not slide as one.
const vec3 kLayerTile = vec3(13.0, 7.0, 3.0);
const vec2 kLayerVelocity[3] = vec2[3](vec2(0.31, 0.17), vec2(-0.23, 0.29), vec2(0.11, -0.37));
const vec3 kLayerStrength = vec3(0.07, 0.05, 0.035);  // typical tilt of each layer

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
  if (u_detail_normals) n = detail_normal(n);
  vec3 view_dir = normalize(v_world_pos - u_camera_pos);
  vec2 bend = n.xz * u_distortion;

  // Reflection: the blend of the group's two latest captures, each reprojected through the
  // view it was rendered with; the sky where there is no capture yet.
  vec3 sky = sky_color(reflect(view_dir, n));
  vec3 reflection = sky;
  if (u_reflection && u_has_b) {
    vec3 older = u_has_a ? capture_sample(u_reflection_a, u_reflection_vp_a, bend) : sky;
    vec3 newer = capture_sample(u_reflection_b, u_reflection_vp_b, bend);
    reflection = mix(older, newer, u_blend_w);
  }

  // The water body lit from above, what deep water fades into.
  vec3 body = u_fog_color * (kSunColor * max(u_sun_dir.y, 0.0) * 0.55 +
                             ambient_light(vec3(0.0, 1.0, 0.0)) * 0.45);
  vec3 refracted = body;
  if (u_refraction) {
    vec2 uv = gl_FragCoord.xy / u_viewport_size;
    vec2 bent = uv + bend;
    // Stencil cut-off: bend the lookup only onto pixels where water is in front.
    if (texture(u_cutoff, bent).r < 0.5) bent = uv;
    vec3 scene = texture(u_scene_color, bent).rgb;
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
  vec3 color = mix(refracted, reflection, fresnel);
  if (u_specular) {
    color += kSunColor * pow(max(dot(reflect(view_dir, n), u_sun_dir), 0.0), 600.0) * 3.0;
  }
  o_color = vec4(apply_haze(color, v_world_pos), 1.0);  // linear HDR
}
