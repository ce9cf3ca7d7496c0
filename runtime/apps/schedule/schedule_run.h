#pragma once
// What tarn-schedule does: plan every frame of a camera path and write the trace.

#include "schedule/schedule_options.h"

namespace tarn::schedule {

// The capture cost model used without a GPU (docs/reflections.md): a fixed cost per capture
// plus a cost per reflection pixel, at llvmpipe-like rates.
inline constexpr double kCaptureFixedMs = 0.5;
inline constexpr double kCaptureMsPerMegapixel = 25.0;

// Returns the exit code; prints `error: ...` itself.
int run_schedule(const ScheduleToolOptions& options);

}  // namespace tarn::schedule
