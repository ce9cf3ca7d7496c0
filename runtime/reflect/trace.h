#pragma once
// The scheduling trace: one JSON object per frame, one per line (JSON Lines), written by
// tarn-schedule and tarn-viewer --trace (the same lines for the same path). Outside checks read it;
// keep the shape:
//   {"frame": int, "t": float, "captured": [group ids],
//    "surfaces": [{"id", "group", "visible", "grade", "priority", "w", "visible_px"}]}
// visible_px: the surface's visible water pixels the plan was given (occlusion), null if none.
// "underwater": true only on a surface whose water holds the eye (never captured then).

#include <string>

#include "core/error.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::reflect {

// The line for one frame, without the trailing newline.
std::string trace_line(int frame, double t_s, const CapturePlan& plan);

// Writes a whole trace to `path` at once, atomically (a crash never leaves half a trace); an
// Error naming the path (place "--trace") when its folder does not exist or the write fails.
Status write_trace_file(const std::string& path, const std::string& text);

}  // namespace tarn::reflect
