// Reflection-refraction tone balance (RTB, after the 2007 thesis): the water leans towards
// showing either its reflection or what lies under it, not both, as real water does: over a
// bright reflection (the sky) the refracted light is darkened, under a dark one (a hill, your
// own reflection) it is brightened so the bed shows through. The reflection's luminance (the
// mean of its channels) goes through the average-luminance curve 1 - exp(-8 L) the thesis
// takes from Welsh's tone mapping, 0 for black and towards 1 for bright; the refraction's gain
// is 1 + strength at a black reflection, 1 at the curve's middle (L = ln 2 / 8, about 0.09)
// and 1 - strength at a bright one.
vec3 tone_balanced_refraction(vec3 refracted, vec3 reflection, float strength) {
  float reflected_luminance = max(dot(reflection, vec3(1.0 / 3.0)), 0.0);
  float key = 1.0 - exp(-8.0 * reflected_luminance);
  return refracted * (1.0 + strength * (1.0 - 2.0 * key));
}
