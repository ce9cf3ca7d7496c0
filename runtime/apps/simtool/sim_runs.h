#pragma once
// What tarn-sim does: one run written to EXR, or the benchmark table.

#include "simtool/sim_options.h"

namespace tarn::simtool {

// Both return the process exit code and print `error: ...` themselves.
int run_to_exr(const SimOptions& options);
int run_bench(const SimOptions& options);

}  // namespace tarn::simtool
