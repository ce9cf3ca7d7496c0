#include "sim/sim_params.h"

#include <cmath>

namespace tarn::sim {

Status validate(const SimParams& p, const std::string& place) {
  auto bad = [&](const char* field, const std::string& reason) {
    return Error{"", place + "." + field, reason};
  };
  if (!std::isfinite(p.wave_speed) || p.wave_speed <= 0.0f) {
    return bad("wave_speed", "must be a finite speed above 0 m/s");
  }
  if (!std::isfinite(p.cell_m) || p.cell_m <= 0.0f) {
    return bad("cell_m", "must be a finite cell size above 0 m");
  }
  if (!std::isfinite(p.damping) || p.damping <= 0.0f || p.damping > 1.0f) {
    return bad("damping", "must be in (0, 1]: above 1 every step adds energy");
  }
  if (!std::isfinite(p.smoothing_per_s) || p.smoothing_per_s < 0.0f) {
    return bad("smoothing_per_s", "must be a finite rate of at least 0");
  }
  return Ok{};
}

int substeps_for(const SimParams& p, double dt_s) {
  const double courant = p.wave_speed * dt_s / p.cell_m;
  return std::max(1, static_cast<int>(std::ceil(courant / kMaxCourant - 1e-9)));
}

const char* to_string(Model model) {
  return model == Model::kWave ? "wave" : "columns";
}

}  // namespace tarn::sim
