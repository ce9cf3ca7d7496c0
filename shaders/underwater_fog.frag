#version 450 core
// The underwater pass, drawn after the water when the eye is in a surface's water: every
// pixel fogged with that surface's fog over the distance its view ray travels under water,
// from the eye to the nearest thing drawn there (the bed, a prop, the surface seen from
// below; the far plane where nothing is). Linear HDR in and out.
#include "common/lighting.glsl"
#include "common/underwater.glsl"

uniform sampler2D u_color;  // the scene with its water, copied
uniform sampler2D u_depth;
uniform mat4 u_inverse_projection;
uniform vec3 u_fog_color;
uniform float u_fog_density;  // per metre of water travelled
in vec2 v_ndc;
out vec4 o_color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 color = texelFetch(u_color, pixel, 0).rgb;
  float depth = texelFetch(u_depth, pixel, 0).r;
  vec4 point = u_inverse_projection * vec4(v_ndc, depth * 2.0 - 1.0, 1.0);
  float distance_m = length(point.xyz / point.w);
  o_color = vec4(underwater_fog(color, water_body_color(u_fog_color), u_fog_density, distance_m),
                 1.0);
}
