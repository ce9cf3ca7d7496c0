#pragma once
// The suites of tarn-bench. Each suite lives in its own bench_<name>.cpp, parses its own
// options and prints a Markdown table to stdout (and JSON with --json FILE); add a suite by
// writing its file and one row in kBenchSuites (tarn_bench_main.cpp, an apps::Subcommand table).

#include <span>
#include <string>

#include "common/command_line.h"
#include "gl/gl_context.h"

namespace tarn::bench {

// The last step of a GL suite: 0, or the one error line and exit code 1 when the context's
// KHR_debug log counted a GL error during the run (the numbers may then be wrong).
inline int exit_code_after_gl_errors(const gl::HeadlessContext& context) {
  if (Status clean = gl::check_no_gl_errors(context.gl_errors()); !clean) {
    return apps::report(clean.error());
  }
  return 0;
}

// bench_flow.cpp: the water pass with a level's flow map against the same level's still water.
int run_flow_suite(std::span<const std::string> args);
// bench_effects.cpp: each named effect on and off, interleaved, on one view of a level: frame,
// main-pass and water-pass ms.
int run_effects_suite(std::span<const std::string> args);
// bench_paint.cpp: the editor's brush on a big mask, stroke commits and undo memory.
int run_paint_suite(std::span<const std::string> args);
// bench_reflections.cpp: every reflection policy at one capture budget along a camera path:
// frame time, captures, PSNR and popping of the water against the every-frame rendering.
int run_reflections_suite(std::span<const std::string> args);
// bench_scale.cpp: the big level resampled from 513² to 4097² samples (terrain LOD on and
// off) and with 16 up to all of its surfaces: frame, main, capture and sim ms, triangles, RSS.
int run_scale_suite(std::span<const std::string> args);

}  // namespace tarn::bench
