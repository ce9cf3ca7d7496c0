#pragma once
// tarn-schedule's command line (checks outside the project use it; keep it):
//   tarn-schedule LEVEL --camera NAME --frames N [--dt S] [--captures K] [--budget-ms X]
//                 [--policy P] [--no-interp] [--size WxH] [--no-occlusion] --trace FILE.jsonl
// Every option is declared once in schedule_options.cpp; `tarn-schedule --help` lists them.

#include <optional>
#include <string>
#include <vector>

#include "common/command_line.h"
#include "level/level.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::schedule {

struct ScheduleToolOptions {
  std::string level_path;
  std::optional<std::string> camera;  // required; optional only until parsed
  int frames = 0;
  double dt_s = 1.0 / 60.0;
  reflect::ScheduleOverrides schedule;  // of the level's schedule settings
  int width = 1280, height = 720;       // the view the trace is planned for (aspect, capture size)
  std::string trace_file;
  bool no_occlusion = false;  // plan by the surfaces' bounds alone, as tarn-viewer does today
};

// apps::parse_command_line(kScheduleCommandLine, args) parses argv[1..].
extern const apps::ToolInterface<ScheduleToolOptions> kScheduleCommandLine;

}  // namespace tarn::schedule
