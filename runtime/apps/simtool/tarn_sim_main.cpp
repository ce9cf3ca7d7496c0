// tarn-sim: the height-field simulation on its own, for checks and benchmarks.
#include "simtool/sim_runs.h"

int main(int argc, char** argv) {
  return tarn::apps::run_tool(
      tarn::simtool::kSimCommandLine, argc, argv, [](const tarn::simtool::SimOptions& o) {
        return o.bench ? tarn::simtool::run_bench(o) : tarn::simtool::run_to_exr(o);
      });
}
