#version 450 core
#include "common/lighting.glsl"

in vec3 v_world_pos;
in vec3 v_normal;  // from the simulated heights
out vec4 o_color;

uniform usampler2D u_mask;     // surface id per terrain sample
uniform uint u_surface_id;
uniform vec2 u_terrain_size_m;
uniform vec3 u_fog_color;

void main() {
  // The grid may extend past the painted samples by up to one sample: any painted sample
  // among the four around this point keeps it, and the depth test against the terrain then
  // draws the real shoreline where ground rises through the plane.
  ivec2 size = textureSize(u_mask, 0);
  vec2 sample_pos = v_world_pos.xz / u_terrain_size_m * vec2(size - 1);
  ivec2 base = ivec2(floor(sample_pos));
  bool painted = false;
  for (int dz = 0; dz <= 1; ++dz) {
    for (int dx = 0; dx <= 1; ++dx) {
      ivec2 texel = clamp(base + ivec2(dx, dz), ivec2(0), size - 1);
      painted = painted || texelFetch(u_mask, texel, 0).r == u_surface_id;
    }
  }
  if (!painted) discard;

  vec3 view_dir = normalize(v_world_pos - u_camera_pos);
  vec3 n = normalize(v_normal);
  float cos_theta = max(dot(-view_dir, n), 0.0);
  float fresnel = 0.02 + 0.98 * pow(1.0 - cos_theta, 5.0);
  vec3 reflected = sky_color(reflect(view_dir, n));
  vec3 body = u_fog_color * (kSunColor * max(dot(n, u_sun_dir), 0.0) * 0.6 + ambient_light(n) * 0.5);
  vec3 specular = kSunColor * pow(max(dot(reflect(view_dir, n), u_sun_dir), 0.0), 800.0) * 1.5;
  vec3 color = mix(body, reflected, fresnel) + specular;
  o_color = vec4(apply_haze(color, v_world_pos), mix(0.82, 1.0, fresnel));  // linear HDR
}
