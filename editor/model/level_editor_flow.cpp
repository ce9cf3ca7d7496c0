// LevelEditor's Flow brush (level_editor.h, "Flow brush"): kept apart from the mask edits so
// the two evolve independently; the painting rules are flow_brush.h's.

#include <algorithm>
#include <cmath>

#include "level/level_schema.h"
#include "model/brush.h"
#include "model/flow_brush.h"
#include "model/level_editor.h"

namespace tarn::editor {

void LevelEditor::begin_flow_stroke(double radius_m, double speed_m_s) {
  if (stroke_) end_stroke();
  if (flow_stroke_) end_flow_stroke();
  FlowStroke stroke;
  stroke.radius_m = radius_m > 0.0 && std::isfinite(radius_m) ? radius_m : 0.0;
  stroke.speed_m_s =
      std::isfinite(speed_m_s) ? std::clamp(speed_m_s, 0.0, schema::kMaxFlowSpeedMPerS) : 0.0;
  stroke.id = static_cast<uint16_t>(selected_id_);
  stroke.before = level_.water.flow;
  flow_stroke_ = std::move(stroke);
  coalesce_open_ = false;
}

SampleRect LevelEditor::flow_stroke_to(glm::dvec2 point_m) {
  if (!flow_stroke_) return {};
  FlowStroke& stroke = *flow_stroke_;
  SampleRect changed;
  if (!std::isfinite(point_m.x) || !std::isfinite(point_m.y)) return changed;
  const std::optional<glm::dvec2> from = stroke.last_point_m;
  stroke.last_point_m = point_m;
  if (!from || stroke.id == 0 || stroke.radius_m <= 0.0) return changed;
  const std::optional<glm::vec2> velocity = stroke_velocity(*from, point_m, stroke.speed_m_s);
  if (!velocity) return changed;
  FlowMap& flow = level_.water.flow;
  if (flow.empty()) flow = still_flow_map(level_.water.mask);
  for (const glm::dvec2& p :
       dab_points_between(*from, point_m, stroke_dab_spacing_m(stroke.radius_m))) {
    changed.add(paint_flow_dab(flow, level_.terrain, level_.water.mask, stroke.id, p,
                               stroke.radius_m, *velocity));
  }
  // A stroke that made the map but has painted nothing yet leaves the level as it was.
  if (changed.empty() && stroke.changed.empty() && stroke.before.empty()) flow = {};
  if (!changed.empty()) {
    stroke.changed.add(changed);
    ++change_count_;
  }
  return changed;
}

bool LevelEditor::end_flow_stroke() {
  if (!flow_stroke_) return false;
  FlowStroke stroke = std::move(*flow_stroke_);
  flow_stroke_.reset();
  if (stroke.changed.empty()) return false;
  FlowDelta delta;
  delta.rect = stroke.changed;
  delta.created = stroke.before.empty();
  const FlowMap& now = level_.water.flow;
  const FlowMap before = delta.created ? still_flow_map(level_.water.mask) : stroke.before;
  for (int j = delta.rect.min_j; j <= delta.rect.max_j; ++j) {
    for (int i = delta.rect.min_i; i <= delta.rect.max_i; ++i) {
      delta.before.push_back(before.at(i, j));
      delta.after.push_back(now.at(i, j));
    }
  }
  EditStep step;
  step.label = surface_step_label("Paint flow", stroke.id);
  step.flow = std::move(delta);
  history_.push(std::move(step));
  coalesce_open_ = false;
  return true;
}

void LevelEditor::cancel_flow_stroke() {
  if (!flow_stroke_) return;
  const bool changed = !flow_stroke_->changed.empty();
  level_.water.flow = std::move(flow_stroke_->before);
  flow_stroke_.reset();
  if (changed) ++change_count_;
}

}  // namespace tarn::editor
