#pragma once
// The editor's numeric controls, each described once: its label, its unit, its range (the level
// schema's for what a level holds, the editor's own below for tool settings), the decimals it
// shows and one line of what it changes. The panels' sliders, their tooltips and the status
// line's note when a typed value is clamped all read this table, so no range or unit is
// written twice. A surface setting's unit and range come from schema::surface_settings(), the
// table tarn-level set uses. Pure: no GL, no ImGui.

#include <span>
#include <string>
#include <string_view>

#include "level/level.h"
#include "level/level_schema.h"

namespace tarn::editor {

// --- The editor's own ranges: tool and view settings no level holds ---
inline constexpr schema::Range kBrushRadiusRangeM{0.5, 200.0};
// Strength is the chance a covered sample is painted per stroke: 0 would paint nothing.
inline constexpr schema::Range kBrushStrengthRange{0.05, 1.0};
inline constexpr schema::Range kBrushHardnessRange{0.0, 1.0};  // share of the radius at full
inline constexpr schema::Range kFlowSpeedRangeMPerS{0.0, schema::kMaxFlowSpeedMPerS};
// How far above (or below) the clicked ground a new surface's level starts.
inline constexpr schema::Range kNewSurfaceOffsetRangeM{-20.0, 50.0};
inline constexpr schema::Range kRippleRadiusRangeM{0.5, 20.0};
inline constexpr schema::Range kRippleHeightRangeM{0.05, 3.0};
inline constexpr schema::Range kMaskOpacityRange{0.1, 0.9};
// Contour lines closer than 1 cm or further apart than 1 km say nothing on any terrain tarn
// loads (heights span at most kHeightRangeM, 40 km).
inline constexpr schema::Range kContourIntervalRangeM{0.01, 1000.0};
inline constexpr schema::Range kCapturesPerFrameRange{schema::kMinCapturesPerFrame,
                                                      schema::kMaxCapturesPerFrame};

enum class ControlId {
  // the selected surface (units and ranges from schema::surface_settings())
  kSurfaceLevel,
  kFogColour,
  kFogDensity,
  kCellSize,
  kWaveSpeed,
  kDamping,
  kReflectionImportance,
  kReflectionScale,
  // tools
  kNewSurfaceOffset,
  kBrushRadius,
  kBrushStrength,
  kBrushHardness,
  kFlowSpeed,
  // view and simulation preview
  kMaskOpacity,
  kContourInterval,
  kRippleRadius,
  kRippleHeight,
  // reflection schedule
  kCapturesPerFrame,
  kBudget,
  kDistanceWeight,
  kAngleWeight,
  kAreaWeight,
  kStalenessWeight,
  // water rendering and the terrain material (level.render)
  kFresnelExponent,
  kDistortion,
  kTerrainColour,
  kRockSlope,
  kShoreBand,
  kWetBand,
  kCoarseDetail,
  kFineDetail,
  kToneBalance,
  kFoamDecay,
  kCausticsDepth,
  // props
  kPropPosition,
  kPropYaw,
  kPropScale,
};

struct Control {
  ControlId id;
  std::string_view label;  // "Wave speed"
  std::string_view unit;   // "m/s"; empty for none (filled from the surface key when there is one)
  const schema::Range* range = nullptr;  // filled from the surface key when there is one
  int decimals = 2;                      // what the widget shows and a clamp rounds to
  std::string_view help;                 // what it changes, one line
  std::string_view surface_key = {};     // schema::surface_settings() key, or empty
};

// Every control, in ControlId's order.
std::span<const Control> controls();
const Control& control(ControlId id);

// "Wave speed (m/s)"; just the label for a control with no unit. Also the widget's ImGui id.
std::string control_label(const Control& control);
// "m/s, 0.01 to 100. How fast waves travel ..." for the widget's tooltip.
std::string control_tooltip(const Control& control);
// `value` with the control's decimals, trailing zeros dropped: "100", "0.0001", "2.5".
std::string format_control_value(const Control& control, double value);
// The lowest value the control rests on: range.min, or one step of its last decimal above it
// for a range that excludes its minimum (slider_range.h).
double control_lowest(const Control& control);

// A value typed into a control, limited to its range. `message` is empty when the value was
// taken as typed; otherwise it says what happened, for the status line: "Wave speed 150 m/s is
// above its limit 100 m/s: set to 100", "... is below its limit ...: set to ...", and for NaN
// or an infinity "Wave speed: not a number, kept 5 m/s" (the value before the edit).
struct LimitedValue {
  double value = 0.0;
  std::string message;
};
LimitedValue limit_typed_value(const Control& control, double typed, double previous);

// The simulation's stability rule with this surface's numbers: the Courant number c·dt/h of one
// step of `step_s` seconds against sim::kMaxCourant, and the sub-steps that keeps it under:
// "c·dt/h = 5 m/s · 0.0167 s / 2 m = 0.04 <= 0.7: stable in one step", or
// "... = 1.67 > 0.7: split into 3 sub-steps".
std::string stability_hint(const SimSettings& sim, double step_s);

}  // namespace tarn::editor
