#pragma once
// PSNR of two RGB8 pictures over their water pixels, the score the reflection GL tests
// compare captures by (header-only).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace tarn::testing {

// Over the pixels of columns [x0, x1) whose water mask (one byte per pixel, `width` wide) is
// non-zero; 99 dB when they are equal. Fails the test when fewer than min_pixels are scored.
inline double water_psnr_db(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                            const std::vector<uint8_t>& water, int width, int x0, int x1,
                            double min_pixels) {
  double squared = 0.0, n = 0.0;
  for (size_t p = 0; p < water.size(); ++p) {
    const int x = static_cast<int>(p % static_cast<size_t>(width));
    if (!water[p] || x < x0 || x >= x1) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = double(a[p * 3 + c]) - double(b[p * 3 + c]);
      squared += d * d;
    }
    n += 3.0;
  }
  EXPECT_GT(n, 3.0 * min_pixels) << "too few water pixels to score";
  return squared <= 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 * n / squared);
}

}  // namespace tarn::testing
