#pragma once
// The view from under a surface, as pure rules (the water shader and the scene renderer draw
// what these decide; unit-tested headless): which surface's water holds the eye, how much of
// what lies beyond a view ray's path under water the fog lets through, and Snell's window.
// Metres, +Y up; the still plane y = level_m of each surface.

#include <optional>

#include <glm/glm.hpp>

#include "level/level.h"

namespace tarn {

// The refractive index of water against air.
inline constexpr double kWaterRefractiveIndex = 1.333;

// The id of the surface whose water holds the eye: a mask sample among the four around the
// eye's (x, z) is painted with it (the water shader's painted_here rule), the eye lies below
// its level and above the terrain there. None when the eye is in the air or off the terrain.
std::optional<int> surface_holding_eye(const Level& level, glm::dvec3 eye_m);

// What the fog lets through over `distance_m` of water: exp(-density * distance), in (0, 1].
double underwater_transmittance(double density_per_m, double distance_m);

// Snell's window: the half-angle, from the surface's upward normal, of the cone within which
// an eye under water sees out through a flat surface; beyond it the surface reflects the
// water below totally. asin(1 / 1.333), about 48.6 degrees.
double critical_angle_rad();

// Whether a ray from under water going along `direction` (any length, upwards) leaves through
// a surface with upward normal `normal` (unit) rather than being reflected back down.
bool inside_snell_window(glm::dvec3 direction, glm::dvec3 normal);

}  // namespace tarn
