// tarn-bench <suite> [options]: the project's benchmarks, one suite per subcommand. Timings are
// reported (docs/benchmarks.md), never asserted by tests.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "bench_suites.h"
#include "common/command_line.h"

namespace {

constexpr tarn::bench::BenchSuite kBenchSuites[] = {
    {"effects", "a water effect's cost: frame and water-pass ms with it on and off, same run",
     tarn::bench::run_effects_suite},
    {"paint", "the editor's brush on a 4096x4096 mask: dab, stroke commit, undo bytes",
     tarn::bench::run_paint_suite},
    {"reflections", "reflection policies side by side on a camera path: frame ms, PSNR, popping",
     tarn::bench::run_reflections_suite},
    {"scale", "the big level from 513² to 4097² samples and 16 to 138 surfaces: ms, triangles, RSS",
     tarn::bench::run_scale_suite},
};

// The suite's name and its own options, which the suite parses.
struct BenchCommand {
  std::vector<std::string> suite_and_options;
};

std::string suite_list() {
  std::string list = "\nsuites:\n";
  for (const auto& suite : kBenchSuites) {
    std::string name = suite.name;
    name.resize(std::max<size_t>(name.size(), 12), ' ');
    list += "  " + name + " " + suite.summary + "\n";
  }
  return list;
}

int run_suite(const BenchCommand& command) {
  const std::vector<std::string>& words = command.suite_and_options;
  if (words.empty()) return tarn::apps::report({"", "SUITE", "missing: name a suite (see --help)"});
  for (const auto& suite : kBenchSuites) {
    if (words.front() == suite.name)
      return suite.run(std::span<const std::string>(words).subspan(1));
  }
  return tarn::apps::report({"", words.front(), "unknown suite (see --help)"});
}

}  // namespace

int main(int argc, char** argv) {
  const std::string suites = suite_list();
  const tarn::apps::ToolInterface<BenchCommand> command_line{
      .usage = "tarn-bench SUITE [options]   (tarn-bench SUITE --help for its options)",
      .about = "",
      .declare = [](CLI::App&, BenchCommand&) {},
      .check = nullptr,
      .footer = suites.c_str(),
      .rest = &BenchCommand::suite_and_options,
  };
  return tarn::apps::run_tool(command_line, argc, argv, run_suite);
}
