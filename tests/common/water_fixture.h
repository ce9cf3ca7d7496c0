#pragma once
// Helpers for tests of simulated water, shared by the unit and the GL tests (header-only).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "world/water_simulation.h"

namespace tarn::testing {

// A free cell of surface `index` near the middle of its free cells (world x, z).
inline glm::vec2 free_point(const world::WaterSimulation& water, size_t index) {
  const world::WaterSimulation::Surface& s = water.surfaces()[index];
  std::vector<glm::vec2> free;
  for (int j = 0; j < s.height; ++j) {
    for (int i = 0; i < s.width; ++i) {
      const glm::vec2 p = s.origin_m + glm::vec2(i, j) * s.cell_m;
      if (water.is_free_at(index, p)) free.push_back(p);
    }
  }
  EXPECT_FALSE(free.empty());
  return free.empty() ? glm::vec2(0.0f) : free[free.size() / 2];
}

inline float max_abs(std::span<const float> a) {
  float m = 0.0f;
  for (float x : a)
    m = std::max(m, std::abs(x));
  return m;
}

inline float max_abs_diff(std::span<const float> a, std::span<const float> b) {
  EXPECT_EQ(a.size(), b.size());
  float m = 0.0f;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

}  // namespace tarn::testing
