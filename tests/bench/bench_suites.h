#pragma once
// The suites of tarn-bench. Each suite lives in its own bench_<name>.cpp, parses its own
// options and prints a Markdown table to stdout (and JSON with --json FILE); add a suite by
// writing its file and one line in kBenchSuites (tarn_bench_main.cpp).

#include <fstream>
#include <optional>
#include <span>
#include <string>

#include "common/command_line.h"
#include "core/error.h"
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

// --json FILE and --markdown FILE, the outputs every suite may write besides stdout.
inline void add_output_options(CLI::App& app, std::optional<std::string>& json_file,
                               std::optional<std::string>& markdown_file) {
  apps::add_text(app, "--json", "FILE", json_file, "needs a file name",
                 "write {\"rows\": [...]} as JSON");
  apps::add_text(app, "--markdown", "FILE", markdown_file, "needs a file name",
                 "write the table as Markdown (it is printed to stdout as well)");
}

// Writes `text` to `file` when one is given; an Error naming it when that fails.
inline Status write_output(const std::optional<std::string>& file, const std::string& text) {
  if (!file) return Ok{};
  std::ofstream out(*file);
  out << text;
  if (!out) return Error{*file, "", "could not be written"};
  return Ok{};
}

// Runs with the arguments after the suite name; returns the process exit code (0 ok, 1 bad
// input, with a one-line `error: ...` on stderr).
using SuiteMain = int (*)(std::span<const std::string> args);

struct BenchSuite {
  const char* name;     // the subcommand: `tarn-bench <name> ...`
  const char* summary;  // one line for --help
  SuiteMain run;
};

// bench_effects.cpp: a water effect's cost, all effects on against that one off, same run.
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
