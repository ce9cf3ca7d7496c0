#pragma once
// Parameters of the height-field simulation and the stability rule both models share.

#include <string>

#include "core/error.h"

namespace tarn::sim {

enum class Model {
  kWave,     // 2008 thesis eq. 3.6: 9-point wave equation, Jacobi
  kColumns,  // 2007 thesis eq. 6-7: water columns on springs, then smoothing
};

struct SimParams {
  Model model = Model::kWave;
  float wave_speed = 5.0f;  // c, m/s
  float cell_m = 2.0f;      // h, grid spacing
  float damping = 0.99f;    // d, velocity factor per step (sub-steps share it), in (0, 1]
  // Columns model only: smoothing rate C in 1/s (the thesis's "0.001" read per millisecond).
  float smoothing_per_s = 1.0f;
};

inline constexpr float kReferenceDtS = 0.016f;
// Largest Courant number c*dt/h a single step may take. The 9-point stencil with the
// velocity-first (symplectic Euler) update is stable up to 1/sqrt(2) ~= 0.707; the columns
// model up to ~0.8. Steps beyond 0.7 are split into equal sub-steps (docs/simulation.md).
inline constexpr float kMaxCourant = 0.7f;

// Refuses parameters outside the level schema's ranges (level_schema.h: wave speed, cell size,
// damping in (0, 1]) and NaN or Inf anywhere. `place` prefixes the field names in the Error.
Status validate(const SimParams& params, const std::string& place = "sim");

// Most sub-steps one step takes. Parameters in the schema's ranges need at most 48 for a
// 1/60 s frame and 2858 for a 1 s one, so only a step longer than that is capped (and then
// exceeds kMaxCourant); the cap keeps a huge dt from overflowing the count or hanging.
inline constexpr int kMaxSubsteps = 4096;

// How many equal sub-steps a step of dt_s needs so each stays within kMaxCourant, at most
// kMaxSubsteps.
int substeps_for(const SimParams& params, double dt_s);

const char* to_string(Model model);

}  // namespace tarn::sim
