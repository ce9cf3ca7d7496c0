#include "schedule/schedule_options.h"

#include <CLI/CLI.hpp>

#include "common/shared_options.h"

namespace tarn::schedule {

namespace {

void declare(CLI::App& app, ScheduleToolOptions& o) {
  apps::add_positional(app, "LEVEL", o.level_path, "a level folder or its level.json");
  apps::add_camera_option(app, o.camera, "the level's camera path to follow");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{1.0, 10'000'000.0},
                   "a frame count", "frames to plan");
  apps::add_number(app, "--dt", "S", o.dt_s, apps::kTimeStepRangeS, "seconds per frame",
                   "seconds per frame (default 1/60)");
  apps::add_schedule_options(app, o.schedule);
  apps::add_size_option(app, o.width, o.height, "the view planned for (default 1280x720)");
  apps::add_flag(app, "--no-occlusion", o.no_occlusion,
                 "no occlusion estimate: visibility and area from the surfaces' bounds alone\n"
                 "(tarn-viewer counts the visible pixels on the GPU instead)");
  apps::add_text(app, "--trace", "FILE.jsonl", o.trace_file, "needs a FILE.jsonl path",
                 "where the trace goes");
}

Status check(const ScheduleToolOptions& o, const apps::OptionGiven&) {
  if (o.level_path.empty())
    return Error{"", "LEVEL", "missing: give a level folder or its level.json"};
  if (!o.camera) return Error{"", "--camera", "missing: the camera path to follow"};
  if (o.frames == 0) return Error{"", "--frames", "missing: how many frames to plan"};
  if (o.trace_file.empty()) return Error{"", "--trace", "missing: the FILE.jsonl to write"};
  return Ok{};
}

}  // namespace

const apps::ToolInterface<ScheduleToolOptions> kScheduleCommandLine{
    .usage = "tarn-schedule LEVEL --camera NAME --frames N [options] --trace FILE.jsonl",
    .about =
        "Runs the reflection scheduler alone along a camera path, with no GPU (capture cost "
        "from the\ndocumented model in docs/reflections.md), and writes one JSON line per "
        "frame.",
    .declare = declare,
    .check = check,
};

}  // namespace tarn::schedule
