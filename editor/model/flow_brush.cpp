#include "model/flow_brush.h"

#include <cmath>

#include "model/brush.h"

namespace tarn::editor {

FlowMap still_flow_map(const WaterMask& mask) {
  FlowMap flow;
  flow.width = mask.width;
  flow.height = mask.height;
  flow.velocity_m_s.assign(static_cast<size_t>(mask.width) * mask.height, glm::vec2(0.0f));
  return flow;
}

std::optional<glm::vec2> stroke_velocity(glm::dvec2 from_m, glm::dvec2 to_m, double speed_m_s) {
  const glm::dvec2 d = to_m - from_m;
  const double length_m = glm::length(d);
  if (!(length_m > 0.0) || !std::isfinite(length_m) || !std::isfinite(speed_m_s)) return {};
  return glm::vec2(d / length_m * speed_m_s);
}

SampleRect paint_flow_dab(FlowMap& flow, const Terrain& terrain, const WaterMask& mask,
                          uint16_t surface_id, glm::dvec2 center_m, double radius_m,
                          glm::vec2 velocity_m_s) {
  SampleRect changed;
  if (flow.width != mask.width || flow.height != mask.height || surface_id == 0) return changed;
  const SampleRect box = dab_bounds(terrain, center_m, radius_m);
  for (int j = box.min_j; j <= box.max_j; ++j) {
    for (int i = box.min_i; i <= box.max_i; ++i) {
      if (mask.at(i, j) != surface_id) continue;
      if (!dab_covers(center_m, radius_m, sample_position_m(terrain, i, j))) continue;
      glm::vec2& v = flow.velocity_m_s[static_cast<size_t>(j) * flow.width + i];
      if (v == velocity_m_s) continue;
      v = velocity_m_s;
      changed.add(i, j);
    }
  }
  return changed;
}

}  // namespace tarn::editor
