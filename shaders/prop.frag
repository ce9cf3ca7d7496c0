#version 450 core
#include "common/lighting.glsl"
// glTF base colour (factor times texture, sampled from an sRGB texture so it arrives linear),
// lit by the same sun, sky and haze as the terrain. Underwater parts get their fog from the
// water shader, which refracts the opaque scene this pass leaves behind.

in vec3 v_world_pos;
in vec3 v_normal;
in vec2 v_uv0;
out vec4 o_color;

uniform vec4 u_base_color_factor;  // linear RGBA
uniform sampler2D u_base_color_texture;  // white when the material has none

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;  // double-sided materials show their back faces lit
  vec4 base = u_base_color_factor * texture(u_base_color_texture, v_uv0);
  float sun = max(dot(n, u_sun_dir), 0.0);
  vec3 lit = base.rgb * (kSunColor * sun * 1.1 + ambient_light(n) * 0.45);
  o_color = vec4(apply_haze(lit, v_world_pos), 1.0);  // linear HDR
}
