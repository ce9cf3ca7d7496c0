#pragma once
// The wave model as a plain, branchy, single-threaded loop compiled at -O2 for generic
// x86-64: the yardstick tarn-sim --bench measures HeightField's step against, in one run.

#include <cstdint>
#include <span>

#include "sim/sim_params.h"

namespace tarn::sim {

// One step of eq. 3.6 on a width x height grid; u_next receives u', v is updated to v'.
void reference_wave_step(int width, int height, const SimParams& params, float dt,
                         std::span<const float> u, std::span<float> v, std::span<float> u_next,
                         std::span<const uint8_t> pinned);

}  // namespace tarn::sim
