#include "level/level.h"

#include <algorithm>
#include <cmath>

namespace tarn {

double Terrain::sample_height_m(int i, int j) const {
  return height_m.x + (height_m.y - height_m.x) * static_cast<double>(heightmap.at(i, j));
}

double Terrain::height_at_m(double x_m, double z_m) const {
  const int w = heightmap.width;
  const int h = heightmap.height;
  // NaN compares false with both bounds and would pass std::clamp, then index anywhere: it
  // reads as the terrain's first edge (infinities clamp to the edges like any far point).
  auto unit = [](double t) { return std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0); };
  const double u = unit(x_m / size_m.x) * (w - 1);
  const double v = unit(z_m / size_m.y) * (h - 1);
  const int i0 = std::min(static_cast<int>(u), w - 2);
  const int j0 = std::min(static_cast<int>(v), h - 2);
  const double fu = u - i0;
  const double fv = v - j0;
  const double top = std::lerp(sample_height_m(i0, j0), sample_height_m(i0 + 1, j0), fu);
  const double bottom = std::lerp(sample_height_m(i0, j0 + 1), sample_height_m(i0 + 1, j0 + 1), fu);
  return std::lerp(top, bottom, fv);
}

const WaterSurface* Water::find(int id) const {
  auto it = std::find_if(surfaces.begin(), surfaces.end(),
                         [id](const WaterSurface& s) { return s.id == id; });
  return it == surfaces.end() ? nullptr : &*it;
}

const char* to_string(SimModel model) {
  switch (model) {
    case SimModel::kWave:
      return "wave";
    case SimModel::kColumns:
      return "columns";
  }
  return "?";
}

const char* to_string(SchedulePolicy policy) {
  switch (policy) {
    case SchedulePolicy::kGraded:
      return "graded";
    case SchedulePolicy::kEveryFrame:
      return "every-frame";
    case SchedulePolicy::kRoundRobin:
      return "round-robin";
    case SchedulePolicy::kNearest:
      return "nearest";
  }
  return "?";
}

std::optional<SchedulePolicy> schedule_policy_named(std::string_view name) {
  for (SchedulePolicy policy : kSchedulePolicies) {
    if (name == to_string(policy)) return policy;
  }
  return std::nullopt;
}

int required_format_version(const Level& level) {
  if (!level.water.flow.empty()) return 2;
  const RenderSettings& render = level.render;
  const RenderSettings defaults;
  for (const WaterEffectFlag& effect : kWaterEffectFlags) {
    if (effect.since_version > 1 && render.effects.*effect.flag != defaults.effects.*effect.flag)
      return 2;
  }
  if (render.terrain_material != defaults.terrain_material ||
      render.tone_balance_strength != defaults.tone_balance_strength ||
      render.foam_decay_per_s != defaults.foam_decay_per_s ||
      render.caustics_depth_m != defaults.caustics_depth_m)
    return 2;
  return 1;
}

const char* to_string(SampleFormat format) {
  switch (format) {
    case SampleFormat::kUint8:
      return "uint8";
    case SampleFormat::kUint16:
      return "uint16";
    case SampleFormat::kHalf:
      return "half";
    case SampleFormat::kFloat:
      return "float";
  }
  return "?";
}

}  // namespace tarn
