#include "sim/reference_step.h"

namespace tarn::sim {

void reference_wave_step(int width, int height, const SimParams& params, float dt,
                         std::span<const float> u, std::span<float> v, std::span<float> u_next,
                         std::span<const uint8_t> pinned) {
  const float k = params.wave_speed * params.wave_speed * dt / (params.cell_m * params.cell_m);
  auto at = [width](int i, int j) { return static_cast<size_t>(j) * width + i; };
  for (int j = 1; j < height - 1; ++j) {
    for (int i = 1; i < width - 1; ++i) {
      const size_t c = at(i, j);
      if (pinned[c]) {
        v[c] = 0.0f;
        u_next[c] = 0.0f;
        continue;
      }
      const float a =
          u[at(i - 1, j)] + u[at(i + 1, j)] + u[at(i, j - 1)] + u[at(i, j + 1)] - 4.0f * u[c];
      const float b = 0.5f * (u[at(i + 1, j + 1)] + u[at(i - 1, j + 1)] + u[at(i + 1, j - 1)] +
                              u[at(i - 1, j - 1)] - 4.0f * u[c]);
      v[c] = v[c] * params.damping + k * (a + b);
      u_next[c] = u[c] + v[c] * dt;
    }
  }
}

}  // namespace tarn::sim
