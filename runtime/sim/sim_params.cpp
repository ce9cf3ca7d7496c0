#include "sim/sim_params.h"

#include <algorithm>
#include <cmath>

#include "level/level_schema.h"

namespace tarn::sim {

Status validate(const SimParams& p, const std::string& place) {
  auto bad = [&](const char* field, const std::string& reason) {
    return Error{"", place + "." + field, reason};
  };
  // The level schema's ranges, compared in float (the level's doubles arrive rounded).
  auto in = [](float v, const schema::Range& r) {
    const auto lo = static_cast<float>(r.min), hi = static_cast<float>(r.max);
    return std::isfinite(v) && (r.min_exclusive ? v > lo : v >= lo) && v <= hi;
  };
  if (!in(p.wave_speed, schema::kWaveSpeedRangeMPerS)) {
    return bad("wave_speed",
               "must be a finite speed above 0 m/s, in " + schema::kWaveSpeedRangeMPerS.text());
  }
  if (!in(p.cell_m, schema::kCellSizeRangeM)) {
    return bad("cell_m",
               "must be a finite cell size above 0 m, in " + schema::kCellSizeRangeM.text());
  }
  if (!in(p.damping, schema::kDampingRange)) {
    return bad("damping", "must be in (0, 1]: above 1 every step adds energy");
  }
  if (!std::isfinite(p.smoothing_per_s) || p.smoothing_per_s < 0.0f) {
    return bad("smoothing_per_s", "must be a finite rate of at least 0");
  }
  return Ok{};
}

int substeps_for(const SimParams& p, double dt_s) {
  const double courant = p.wave_speed * dt_s / p.cell_m;
  const double needed = std::ceil(courant / kMaxCourant - 1e-9);
  // Capped before the conversion (which would overflow for absurd inputs: NaN counts as 1).
  if (!(needed > 1.0)) return 1;
  return static_cast<int>(std::min(needed, static_cast<double>(kMaxSubsteps)));
}

const char* to_string(Model model) {
  return model == Model::kWave ? "wave" : "columns";
}

}  // namespace tarn::sim
