#pragma once
// Excitement mapping (2007 thesis): where the simulated water is excited, foam gathers, and
// it fades again once the water calms. The rule is the same on every path (the GPU update in
// shaders/foam_update.comp follows it, the same formula in GLSL: change both together).
//
// Excitement is the thesis' "kinetic and potential energy" of a grid node, each measured
// against the level at which water starts to break: (|v| / onset_speed)^2 for the vertical
// speed v and (|grad h| / onset_slope)^2 for the surface's slope (a steep face is what
// breaks; the slope also measures how far a node stands from its neighbours). At 1 the water
// is just at the onset; foam grows in proportion to how far past it the node is.

#include "level/level.h"

namespace tarn::sim {

struct FoamRule {
  float onset_speed_m_per_s = 0.25f;  // vertical speed at which foam starts to form
  float onset_slope = 0.12f;          // |grad h| (m per m) at which foam starts to form
  float growth_per_s = 4.0f;          // foam added per second per unit of excitement past 1
  // foam *= exp(-decay_per_s * dt): a rate, 1/s; a level sets it (render.foam_decay_per_s).
  float decay_per_s = static_cast<float>(RenderSettings{}.foam_decay_per_s);
};

// The excitement of a node moving at velocity_m_per_s with slope |grad h| (>= 0).
float excitement(float velocity_m_per_s, float slope, const FoamRule& rule);

// The foam amount (0..1) after dt_s seconds at `excitement`, from `foam`: the old foam decays
// by exp(-decay dt), new foam grows by growth * max(excitement - 1, 0) * dt, capped at 1.
float foam_after(float foam, float excitement, float dt_s, const FoamRule& rule);

}  // namespace tarn::sim
