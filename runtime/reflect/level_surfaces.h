#pragma once
// A level's water surfaces as the reflection scheduler sees them: a horizontal plane at each
// surface's level, the bounds of its painted samples, and its importance.

#include <vector>

#include <glm/glm.hpp>

#include "level/level.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::reflect {

// In `level.water.surfaces` order; surfaces with nothing painted are left out. With a view
// size, each surface's capture_px is its reflection target's at its reflection.scale.
std::vector<ReflectiveSurface> reflective_surfaces(const Level& level, glm::ivec2 view_px = {0, 0});

// Marks, for an eye at eye_m, the surface whose water holds it (level/underwater.h's
// surface_holding_eye) and clears the others' holds_eye: what every app does before a plan.
void mark_surface_holding_eye(std::vector<ReflectiveSurface>& surfaces, const Level& level,
                              glm::dvec3 eye_m);

// The size of a reflection capture target for a view of view_px at `scale` (each side rounded,
// at least 1 px; {0, 0} for an unknown view): what the renderer allocates and the cost model
// prices.
glm::ivec2 capture_size_px(glm::ivec2 view_px, double scale);
double capture_px(glm::ivec2 view_px, double scale);

}  // namespace tarn::reflect
