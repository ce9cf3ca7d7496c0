// The view from under a surface (level/underwater.h holds the same rules on the CPU): the
// water body's colour, the fog over a ray's path under water, and the surface seen from below
// with Snell's window. Needs common/lighting.glsl.

const float kWaterRefractiveIndex = 1.333;
const float kUnderwaterR0 = 0.02;  // normal-incidence reflectance of the water-air boundary

// The water body lit from above by the sun and the sky: what deep water, and the fog, fade to.
vec3 water_body_color(vec3 fog_color) {
  return fog_color * (kSunColor * max(u_sun_dir.y, 0.0) * 0.55 +
                      ambient_light(vec3(0.0, 1.0, 0.0)) * 0.45);
}

// What is seen `distance_m` away through water: exp(-density * distance) of it, the rest the
// body's colour.
vec3 underwater_fog(vec3 color, vec3 body, float density_per_m, float distance_m) {
  return mix(body, color, exp(-density_per_m * distance_m));
}

// Where a view ray going up through the surface (normal n, up) goes on into the air: bent away
// from the normal (Snell, water to air). vec3(0) beyond the critical angle asin(1 / 1.333)
// (about 48.6 degrees from the normal), outside Snell's window: there the surface reflects
// the water below totally.
vec3 snell_exit_direction(vec3 view_dir, vec3 n) {
  return refract(view_dir, -n, kWaterRefractiveIndex);
}

// The surface seen from below: inside Snell's window what lies above (`above`, seen along
// exit_dir), less the share the boundary reflects back down (Schlick on the angle in the air,
// 1 at the window's rim); outside it the reflected water, the body's colour.
vec3 surface_from_below(vec3 exit_dir, vec3 n, vec3 above, vec3 body) {
  if (exit_dir == vec3(0.0)) return body;
  float cos_air = clamp(dot(exit_dir, n), 0.0, 1.0);
  float reflected = kUnderwaterR0 + (1.0 - kUnderwaterR0) * pow(1.0 - cos_air, 5.0);
  return mix(above, body, reflected);
}
