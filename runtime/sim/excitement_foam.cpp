#include "sim/excitement_foam.h"

#include <algorithm>
#include <cmath>

namespace tarn::sim {

float excitement(float velocity_m_per_s, float slope, const FoamRule& rule) {
  const float speed = velocity_m_per_s / rule.onset_speed_m_per_s;
  const float steepness = slope / rule.onset_slope;
  return speed * speed + steepness * steepness;
}

float foam_after(float foam, float excitement, float dt_s, const FoamRule& rule) {
  const float kept = foam * std::exp(-rule.decay_per_s * dt_s);
  const float grown = rule.growth_per_s * std::max(excitement - 1.0f, 0.0f) * dt_s;
  return std::clamp(kept + grown, 0.0f, 1.0f);
}

}  // namespace tarn::sim
