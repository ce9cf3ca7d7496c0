// libFuzzer harness: every tool's option parser (runtime/apps/common's front-end over CLI11 and
// the option declarations of tarn-viewer, tarn-sim, tarn-schedule and tarn-editor). The input
// is split at NUL bytes into argv[1..] and parsed by each tool in turn; --help text is built
// too when asked for. Beyond "no crash, no hang, no leak" (and no exception escaping the
// parser), it checks the contract: a refusal is one line with no raw control character (what
// is echoed from the command line is escaped), and an accepted command line holds values in
// the ranges the options declare.

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/command_line.h"
#include "schedule/schedule_options.h"
#include "simtool/sim_options.h"
#include "ui/editor_options.h"
#include "viewer/viewer_options.h"

namespace {

std::vector<std::string> split_at_nul(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  return args;
}

void check_refusal(const tarn::Error& error) {
  for (const char c : error.message()) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {  // a line break, an escape, a bell ...
      std::fprintf(stderr, "raw control byte in: %s\n", error.message().c_str());
      std::abort();
    }
  }
}

bool size_ok(int width, int height) {
  return width >= 16 && width <= 8192 && height >= 16 && height <= 8192;
}

bool dt_ok(double dt_s) {
  return tarn::apps::kTimeStepRangeS.contains(dt_s);
}

// Parses `args` with `tool`; a refusal is checked, an accepted line handed to `check`.
template <typename Options, typename Check>
void parse(const tarn::apps::ToolInterface<Options>& tool, const std::vector<std::string>& args,
           Check check) {
  auto line = tarn::apps::parse_command_line(tool, args);
  if (!line) {
    check_refusal(line.error());
    return;
  }
  if (line->help) {
    if (tarn::apps::help_text(tool).empty()) std::abort();
    return;
  }
  // --version prints the version and exits before the options are used (run_tool), so the
  // options need not be complete: `tarn-schedule --version` names no level.
  if (line->version) return;
  if (!check(line->options)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> args = split_at_nul(data, size);
  parse(tarn::viewer::kViewerCommandLine, args, [](const tarn::viewer::ViewerOptions& o) {
    return size_ok(o.width, o.height) && (!o.dt_s || dt_ok(*o.dt_s)) &&
           (!o.frames || *o.frames >= 1) && o.sequence_every >= 1 && std::isfinite(o.exposure) &&
           o.exposure > 0.0f && std::isfinite(o.terrain_error_px) && o.terrain_error_px >= 0.0 &&
           (!o.heights_view_m || (std::isfinite(*o.heights_view_m) && *o.heights_view_m > 0.0f));
  });
  parse(tarn::simtool::kSimCommandLine, args, [](const tarn::simtool::SimOptions& o) {
    return dt_ok(o.dt_s) && std::isfinite(o.params.wave_speed) && std::isfinite(o.params.cell_m) &&
           std::isfinite(o.params.damping) && o.threads >= 0;
  });
  parse(tarn::schedule::kScheduleCommandLine, args,
        [](const tarn::schedule::ScheduleToolOptions& o) {
          return dt_ok(o.dt_s) && o.frames >= 1 && size_ok(o.width, o.height) && o.camera &&
                 !o.trace_file.empty();
        });
  parse(tarn::editor::kEditorCommandLine, args, [](const tarn::editor::EditorOptions& o) {
    return size_ok(o.width, o.height) && std::isfinite(o.autosave_interval_s) &&
           o.autosave_interval_s >= 0.0;
  });
  return 0;
}
