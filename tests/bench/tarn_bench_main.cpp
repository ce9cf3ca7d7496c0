// tarn-bench <suite> [options]: the project's benchmarks, one suite per subcommand. Timings are
// reported, never asserted (DESIGN.md, Testing).

#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "bench_suites.h"

namespace {

constexpr tarn::bench::BenchSuite kBenchSuites[] = {
    {"paint", "the editor's brush on a 4096x4096 mask: dab, stroke commit, undo bytes",
     tarn::bench::run_paint_suite},
    {"reflections", "reflection policies side by side on a camera path: frame ms, PSNR, popping",
     tarn::bench::run_reflections_suite},
};

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "usage: tarn-bench <suite> [options]   (tarn-bench <suite> --help for its "
               "options)\n\nsuites:\n");
  for (const auto& suite : kBenchSuites)
    std::fprintf(out, "  %-12s %s\n", suite.name, suite.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "error: tarn-bench: no suite given (try --help)\n");
    return 1;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h") {
    print_usage(stdout);
    return 0;
  }
  const std::vector<std::string> rest(argv + 2, argv + argc);
  for (const auto& suite : kBenchSuites) {
    if (first == suite.name) return suite.run(std::span<const std::string>(rest));
  }
  std::fprintf(stderr, "error: tarn-bench: unknown suite \"%s\" (try --help)\n", first.c_str());
  return 1;
}
