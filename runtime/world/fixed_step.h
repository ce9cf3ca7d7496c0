#pragma once
// Turns frame times into a whole number of fixed simulation steps, so the simulation's
// result depends only on how many steps ran, never on how long frames took.

#include <algorithm>

namespace tarn::world {

struct FixedStep {
  double step_s = 1.0 / 60.0;
  int max_steps_per_frame = 4;  // a slow frame drops the time beyond this instead of spiralling
  double accumulated_s = 0.0;

  // Adds one frame's time and returns how many steps of step_s to take now.
  int advance(double frame_s) {
    accumulated_s += std::max(frame_s, 0.0);
    const int due = static_cast<int>(accumulated_s / step_s);
    if (due > max_steps_per_frame) {
      accumulated_s = 0.0;
      return max_steps_per_frame;
    }
    accumulated_s -= due * step_s;
    return due;
  }
};

}  // namespace tarn::world
