#pragma once
// Where the editor's sliders stop. A slider clamped to a range's [min, max] rests on min when
// dragged to its end, which a range that excludes its minimum (damping, reflection scale:
// (0, 1]) refuses, so the edit was refused there.

#include <cmath>

#include "level/level_schema.h"

namespace tarn::editor {

// The lowest value a slider showing `decimals` decimals may stop at: range.min, or one step
// of its last decimal above it when the range excludes min (damping 0.0001, not 0).
inline double slider_lowest(const schema::Range& range, int decimals) {
  return range.min_exclusive ? range.min + std::pow(10.0, -decimals) : range.min;
}

}  // namespace tarn::editor
