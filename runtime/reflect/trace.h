#pragma once
// The scheduling trace: one JSON object per frame, one per line (JSON Lines), written by
// tarn-schedule and (later) tarn-viewer --trace. Outside checks read it; keep the shape:
//   {"frame": int, "t": float, "captured": [group ids],
//    "surfaces": [{"id", "group", "visible", "grade", "priority", "w"}]}

#include <string>

#include "reflect/reflection_scheduler.h"

namespace tarn::reflect {

// The line for one frame, without the trailing newline.
std::string trace_line(int frame, double t_s, const CapturePlan& plan);

}  // namespace tarn::reflect
