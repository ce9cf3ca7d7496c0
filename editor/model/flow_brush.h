#pragma once
// The Flow brush's rules on the level's flow map (level.h FlowMap, docs/level-format.md "Flow
// map"), as pure functions shared by the editor model and its tests:
// - a stroke paints the velocity `speed_m_s` times the unit direction the brush moved in, so the
//   water flows the way the user dragged; speed 0 paints still water (the brush's eraser);
// - a dab covers the samples brush.h's round brush covers, and changes only those that belong
//   to the stroke's surface in the water mask: flow never leaks into another surface's water
//   or onto dry ground;
// - the first point of a stroke paints nothing (there is no direction yet).

#include <optional>

#include <glm/glm.hpp>

#include "level/level.h"
#include "level/terrain_grid.h"

namespace tarn::editor {

// A flow map of still water over the mask's grid (what the first flow stroke starts from).
FlowMap still_flow_map(const WaterMask& mask);

// The velocity a stroke segment from `from_m` to `to_m` paints: `speed_m_s` along its
// direction. None for a segment of zero or non-finite length.
std::optional<glm::vec2> stroke_velocity(glm::dvec2 from_m, glm::dvec2 to_m, double speed_m_s);

// Writes `velocity_m_s` into every sample of surface `surface_id` the dab covers. Returns the
// samples whose velocity changed (empty when none did).
SampleRect paint_flow_dab(FlowMap& flow, const Terrain& terrain, const WaterMask& mask,
                          uint16_t surface_id, glm::dvec2 center_m, double radius_m,
                          glm::vec2 velocity_m_s);

}  // namespace tarn::editor
