// Excitement foam on the water (2007 thesis): the surface's foam amount (0..1, from
// shaders/foam_update.comp) broken into whitecap patches by noise, a diffuse white that
// covers the reflection and the highlight where the water is excited.
uniform bool u_foam;
uniform sampler2D u_foam_amount;  // R32F, texel = cell

const vec3 kFoamAlbedo = vec3(0.82, 0.85, 0.87);

// `color` under foam of `amount` at a point of normal n; `noise` (about unit RMS, e.g. the
// detail slopes) breaks the cover into patches.
vec3 apply_foam(vec3 color, float amount, float noise, vec3 n) {
  float cover = smoothstep(0.25, 0.85, amount * clamp(0.55 + 0.3 * noise, 0.0, 1.0));
  vec3 lit = kFoamAlbedo * (kSunColor * max(dot(n, u_sun_dir), 0.0) + ambient_light(n));
  return mix(color, lit, cover);
}
