#version 450 core
// The last pass: the linear HDR scene (RGBA16F) to display colour. Exposure scales the
// light, a gentle shoulder keeps highlights (sun glints, the sun disc) from clipping hard,
// then display gamma.

uniform sampler2D u_hdr;
uniform float u_exposure;
in vec2 v_ndc;
out vec4 o_color;

void main() {
  vec3 linear = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0).rgb * u_exposure;
  vec3 mapped = linear / (1.0 + 0.15 * linear);
  o_color = vec4(pow(clamp(mapped, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
