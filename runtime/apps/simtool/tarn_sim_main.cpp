// tarn-sim: the height-field simulation on its own, for checks and benchmarks.
#include <cstdio>

#include "simtool/sim_runs.h"

int main(int argc, char** argv) {
  auto options = tarn::simtool::parse_sim_options(std::vector<std::string>(argv + 1, argv + argc));
  if (!options) {
    std::fprintf(stderr, "error: %s\n", options.error().message().c_str());
    return 1;
  }
  if (options->help) {
    std::fputs(tarn::simtool::sim_usage().c_str(), stdout);
    return 0;
  }
  return options->bench ? tarn::simtool::run_bench(*options) : tarn::simtool::run_to_exr(*options);
}
