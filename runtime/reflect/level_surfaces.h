#pragma once
// A level's water surfaces as the reflection scheduler sees them: a horizontal plane at each
// surface's level, the bounds of its painted samples, and its importance.

#include <vector>

#include "level/level.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::reflect {

// In `level.water.surfaces` order; surfaces with nothing painted are left out.
std::vector<ReflectiveSurface> reflective_surfaces(const Level& level);

}  // namespace tarn::reflect
