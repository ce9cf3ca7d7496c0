// tarn-bench <suite> [options]: the project's benchmarks, one suite per subcommand. Timings are
// reported (docs/benchmarks.md), never asserted by tests.

#include <span>
#include <string>
#include <vector>

#include "bench_suites.h"
#include "common/subcommands.h"

namespace {

constexpr tarn::apps::Subcommand kBenchSuites[] = {
    {"effects", "each effect on and off on one view of a level: frame, main and water ms",
     tarn::bench::run_effects_suite},
    {"flow", "flow-map water against still water on one level: the water pass's GPU ms",
     tarn::bench::run_flow_suite},
    {"paint", "the editor's brush on a 4096x4096 mask: dab, stroke commit, undo bytes",
     tarn::bench::run_paint_suite},
    {"reflections", "reflection policies side by side on a camera path: frame ms, PSNR, popping",
     tarn::bench::run_reflections_suite},
    {"scale", "the big level from 513² to 4097² samples and 16 to 138 surfaces: ms, triangles, RSS",
     tarn::bench::run_scale_suite},
};

}  // namespace

int main(int argc, char** argv) {
  return tarn::apps::run_subcommand_tool(
      "tarn-bench SUITE [options]   (tarn-bench SUITE --help for its options)", "",
      {"SUITE", "suite", "suites:"}, kBenchSuites, std::vector<std::string>(argv + 1, argv + argc));
}
