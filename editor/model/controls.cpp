#include "model/controls.h"

#include <array>
#include <cmath>
#include <cstdio>

#include "level/surface_settings.h"
#include "model/slider_range.h"
#include "sim/sim_params.h"
#include "sim/surface_domain.h"

namespace tarn::editor {

namespace {

using schema::Range;

// Surface controls leave unit and range empty: fill_from_surface_settings takes them from the
// schema's surface table by key.
std::array<Control, 37> make_controls() {
  std::array<Control, 37> table = {{
      {ControlId::kSurfaceLevel,
       "Level",
       {},
       nullptr,
       2,
       "The water's height; water shows where the painted ground lies below it",
       "level_m"},
      {ControlId::kFogColour,
       "Colour",
       {},
       nullptr,
       2,
       "The colour the water fades to with depth",
       "fog.color"},
      {ControlId::kFogDensity,
       "Density",
       {},
       nullptr,
       3,
       "How fast the water hides what lies under it (10 per m: opaque after 10 cm)",
       "fog.density"},
      {ControlId::kCellSize,
       "Cell",
       {},
       nullptr,
       2,
       "The simulation grid's spacing h: smaller cells, finer waves, more cells to step",
       "sim.cell_m"},
      {ControlId::kWaveSpeed,
       "Wave speed",
       {},
       nullptr,
       2,
       "How fast waves travel, c",
       "sim.wave_speed"},
      {ControlId::kDamping,
       "Damping",
       {},
       nullptr,
       4,
       "The share of the water's velocity each step keeps: 1 never calms down",
       "sim.damping"},
      {ControlId::kReflectionImportance,
       "Importance",
       {},
       nullptr,
       2,
       "Multiplies the surface's reflection priority: 0 is captured last",
       "reflection.importance"},
      {ControlId::kReflectionScale,
       "Scale",
       {},
       nullptr,
       2,
       "The reflection capture's resolution as a share of the view's",
       "reflection.scale"},
      {ControlId::kNewSurfaceOffset, "offset", "m", &kNewSurfaceOffsetRangeM, 2,
       "New surface: its level is the clicked ground height plus this"},
      {ControlId::kBrushRadius, "Brush radius", "m", &kBrushRadiusRangeM, 1,
       "Paint, Erase and Flow brush radius ([ and ], Ctrl+Wheel)"},
      {ControlId::kBrushStrength, "Strength", "", &kBrushStrengthRange, 2,
       "The chance each covered sample is painted in one stroke"},
      {ControlId::kBrushHardness, "Hardness", "", &kBrushHardnessRange, 2,
       "The share of the radius painted at full strength; beyond it the chance falls to 0 at "
       "the rim"},
      {ControlId::kFlowSpeed, "Flow speed", "m/s", &kFlowSpeedRangeMPerS, 2,
       "The speed the Flow tool paints along the drag (0 paints still water; streams run 0.2 to "
       "3)"},
      {ControlId::kMaskOpacity, "Opacity", "", &kMaskOpacityRange, 2,
       "The selected surface's tint; other surfaces get less"},
      {ControlId::kContourInterval, "Contour interval", "m", &kContourIntervalRangeM, 2,
       "Height between two contour lines; every fifth line is drawn stronger"},
      {ControlId::kRippleRadius, "Ripple radius", "m", &kRippleRadiusRangeM, 1,
       "The ripple a Select click drops: its radius"},
      {ControlId::kRippleHeight, "Ripple height", "m", &kRippleHeightRangeM, 2,
       "The ripple a Select click drops: its height"},
      {ControlId::kCapturesPerFrame, "Captures/frame", "", &kCapturesPerFrameRange, 0,
       "Reflection captures the scheduler may make per frame"},
      {ControlId::kBudget, "Budget", "ms", &schema::kBudgetRangeMs, 2,
       "GPU time the captures may take per frame; 0 counts captures only"},
      {ControlId::kDistanceWeight, "Distance weight", "", &schema::kScheduleWeightRange, 2,
       "How much nearness raises a surface group's priority"},
      {ControlId::kAngleWeight, "Angle weight", "", &schema::kScheduleWeightRange, 2,
       "How much a view across the water (not down on it) raises its priority"},
      {ControlId::kAreaWeight, "Area weight", "", &schema::kScheduleWeightRange, 2,
       "How much screen area raises its priority"},
      {ControlId::kStalenessWeight, "Staleness weight", "", &schema::kScheduleWeightRange, 2,
       "How much an old capture raises its priority"},
      {ControlId::kFresnelExponent, "Fresnel exponent", "", &schema::kFresnelExponentRange, 2,
       "Schlick's exponent: higher keeps the water clear until flatter angles"},
      {ControlId::kDistortion, "Distortion", "", &schema::kDistortionRange, 3,
       "How far ripples shift the reflection and refraction, in texture units"},
      {ControlId::kTerrainColour, "Colour", "linear RGB albedo", &schema::kTerrainColorRange, 2,
       "A terrain material layer's colour"},
      {ControlId::kRockSlope, "Rock slope", "deg", &schema::kRockSlopeRangeDeg, 1,
       "Ground steeper than this from the horizontal is rock"},
      {ControlId::kShoreBand, "Shore band", "m", &schema::kShoreBandRangeM, 2,
       "Sand within this distance of the water's edge (0: none)"},
      {ControlId::kWetBand, "Wet band", "m", &schema::kWetBandRangeM, 2,
       "Darker wet ground up to this height above the water (0: none)"},
      {ControlId::kCoarseDetail, "Coarse detail", "m", &schema::kDetailScaleRangeM, 2,
       "Wavelength of the terrain colour's coarse patches"},
      {ControlId::kFineDetail, "Fine detail", "m", &schema::kDetailScaleRangeM, 2,
       "Wavelength of the terrain colour's fine detail"},
      {ControlId::kToneBalance, "Tone balance", "", &schema::kToneBalanceStrengthRange, 3,
       "How far the water's tone is pulled toward the scene's (0: off)"},
      {ControlId::kFoamDecay, "Foam decay", "per s", &schema::kFoamDecayRangePerS, 2,
       "How fast foam fades"},
      {ControlId::kCausticsDepth, "Caustics depth", "m", &schema::kCausticsDepthRangeM, 2,
       "The bed depth the caustic pattern is focused for"},
      {ControlId::kPropPosition, "Position", "m", &schema::kPositionRangeM, 2,
       "The prop's x, y, z in the world"},
      {ControlId::kPropYaw, "Yaw", "deg", &schema::kYawRangeDeg, 1,
       "The prop's turn about the vertical"},
      {ControlId::kPropScale, "Scale", "", &schema::kPropScaleRange, 2,
       "The prop's size against its asset's"},
  }};
  for (Control& c : table) {
    if (c.surface_key.empty()) continue;
    for (const schema::SurfaceSetting& setting : schema::surface_settings()) {
      if (c.surface_key != setting.key) continue;
      c.unit = setting.unit;
      c.range = setting.range;
    }
  }
  return table;
}

const std::array<Control, 37>& table() {
  static const std::array<Control, 37> kControls = make_controls();
  return kControls;
}

std::string with_unit(const Control& control, double value) {
  std::string text = format_control_value(control, value);
  if (!control.unit.empty()) text += " " + std::string(control.unit);
  return text;
}

}  // namespace

std::span<const Control> controls() {
  return table();
}

const Control& control(ControlId id) {
  return table()[static_cast<size_t>(id)];
}

std::string control_label(const Control& control) {
  std::string label(control.label);
  if (!control.unit.empty()) label += " (" + std::string(control.unit) + ")";
  return label;
}

std::string format_control_value(const Control& control, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", control.decimals, value);
  std::string out = text;
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0')
      out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  if (out == "-0") out = "0";
  return out;
}

double control_lowest(const Control& control) {
  return slider_lowest(*control.range, control.decimals);
}

std::string control_tooltip(const Control& control) {
  std::string text;
  if (!control.unit.empty()) text += std::string(control.unit) + ", ";
  if (control.range) {
    const Range& range = *control.range;
    text += (range.min_exclusive ? "above " : "") + format_control_value(control, range.min) +
            " to " + format_control_value(control, range.max) + ". ";
  }
  return text + std::string(control.help);
}

LimitedValue limit_typed_value(const Control& control, double typed, double previous) {
  const std::string name(control.label);
  if (!std::isfinite(typed))
    return {previous, name + ": not a number, kept " + with_unit(control, previous)};
  const Range& range = *control.range;
  if (typed > range.max) {
    return {range.max, name + " " + with_unit(control, typed) + " is above its limit " +
                           with_unit(control, range.max) + ": set to " +
                           format_control_value(control, range.max)};
  }
  const double lowest = control_lowest(control);
  if (typed < lowest) {
    const std::string limit = range.min_exclusive
                                  ? "must be above " + with_unit(control, range.min)
                                  : "is below its limit " + with_unit(control, range.min);
    return {lowest, name + " " + with_unit(control, typed) + " " + limit + ": set to " +
                        format_control_value(control, lowest)};
  }
  return {typed, {}};
}

std::string stability_hint(const SimSettings& sim, double step_s) {
  WaterSurface surface;
  surface.sim = sim;
  const sim::SimParams params = sim::sim_params_of(surface);
  const double courant = sim.wave_speed * step_s / sim.cell_m;
  const int substeps = sim::substeps_for(params, step_s);
  char text[200];
  std::snprintf(text, sizeof text, "c*dt/h = %.3g m/s * %.3g s / %.3g m = %.2f %s %.2f: %s",
                sim.wave_speed, step_s, sim.cell_m, courant,
                substeps > 1 ? ">" : "<=", static_cast<double>(sim::kMaxCourant),
                substeps > 1 ? ("split into " + std::to_string(substeps) + " sub-steps").c_str()
                             : "stable in one step");
  return text;
}

}  // namespace tarn::editor
