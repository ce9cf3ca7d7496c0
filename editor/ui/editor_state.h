#pragma once
// The editor's plain state, as the panels and tools share it: which tool and brush, what the
// viewport shows over the scene, the props being placed, the water preview and the schedule
// preview. Plain structs with no GL and no ImGui; EditorSession owns one of each and the panel
// units (props_panel, surface_panel, schedule_panel) take what they need by reference.

#include <algorithm>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "model/controls.h"
#include "model/terrain_view.h"
#include "reflect/reflection_scheduler.h"
#include "ui/commands.h"
#include "world/fixed_step.h"

namespace tarn::editor {

enum class Tool { kPaint, kErase, kFill, kSelect, kFlow };
// The command that picks each tool (its label names the tool), in the toolbar's order.
inline constexpr std::pair<CommandId, Tool> kToolCommands[] = {
    {CommandId::kPaintTool, Tool::kPaint},
    {CommandId::kEraseTool, Tool::kErase},
    {CommandId::kFillTool, Tool::kFill},
    {CommandId::kSelectTool, Tool::kSelect},
    {CommandId::kFlowTool, Tool::kFlow}};

// The viewport tool and its brush, and whether the next click adds a surface.
struct ToolState {
  // Brush radius limits (model/controls.h) and the factor one [ or ] (or wheel step with Ctrl)
  // changes it by.
  static constexpr double kMinBrushRadiusM = kBrushRadiusRangeM.min;
  static constexpr double kMaxBrushRadiusM = kBrushRadiusRangeM.max;
  static constexpr double kBrushStep = 1.2;

  Tool tool = Tool::kPaint;  // at start a drag over the terrain paints the first surface
  double brush_radius_m = 6.0;
  // Strength and falloff on the binary mask (BrushSettings, level_editor.h): the chance a
  // covered sample is painted per stroke, and the share of the radius painted at full strength.
  double brush_strength = 1.0;
  double brush_hardness = 1.0;
  bool place_surface_armed = false;   // the next viewport click adds a surface there
  double new_surface_offset_m = 1.0;  // above the clicked ground
  double flow_speed_m_s = 1.0;        // what the Flow tool paints, in kFlowSpeedRangeMPerS

  void scale_brush(double factor) {
    brush_radius_m = std::clamp(brush_radius_m * factor, kMinBrushRadiusM, kMaxBrushRadiusM);
  }
};

// What the viewport shows over the scene, and whether the Help window is open.
struct ViewToggles {
  bool show_mask = true;
  bool show_heights = false;  // the water coloured by its simulated height (H)
  float mask_opacity = 0.45f;
  TerrainView terrain;  // contours and slope shading (C); its interval is set per level opened
  bool help_open = false;
};

// Props: the .gltf/.glb files under the level folder (relative paths), the one chosen to
// place, the prop being edited, and whether the next click places / the next drag moves it.
struct PropTools {
  std::vector<std::string> asset_files;
  bool assets_scanned = false;
  int selected_asset = -1;
  int selected_prop = -1;
  bool place_prop_armed = false;
  bool move_prop_armed = false;
  bool prop_drag_started = false;  // the move drag made its first change (later ones merge)
};

// The water simulation as the editor previews it, and the ripple a Select click drops.
struct SimPreview {
  bool playing = false;
  world::FixedStep clock;
  double time_s = 0.0;
  float ripple_radius_m = 3.0f;
  float ripple_amplitude_m = 0.8f;
};

// The plans the world made for the viewport, as drawn: the last one and each group's recent
// priorities for the plot.
struct SchedulePreview {
  static constexpr size_t kHistoryFrames = 300;
  reflect::CapturePlan last_plan;
  std::map<int, std::deque<float>> priority_history;  // per group id, oldest first

  // After a frame was drawn with `plan`: groups that left the plan leave the plot.
  void record(const reflect::CapturePlan& plan);
  void clear() { *this = {}; }
};

}  // namespace tarn::editor
