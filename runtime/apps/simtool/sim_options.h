#pragma once
// tarn-sim's command line (checks outside the project use it; keep it as it is):
//   tarn-sim --model wave|columns --size N --steps K [--c 5] [--h 2] [--dt 0.016]
//            [--damping 0.99] [--impulse X,Y,AMP]... [--backend cpu|gpu] [--threads T]
//            --out FILE.exr
//   tarn-sim --bench [--model wave|columns] [--sizes 64,128,...] [--backend cpu|gpu|all]
//            [--threads T] [--json FILE]

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/sim_params.h"

namespace tarn::simtool {

struct Impulse {
  int x = 0, y = 0;  // column, row
  float amplitude_m = 0.0f;
};

enum class Backend { kCpu, kGpu, kAll };

struct SimOptions {
  bool bench = false;
  bool help = false;
  sim::SimParams params;
  bool model_given = false;
  int size = 0;
  int steps = -1;
  double dt_s = 0.016;
  std::vector<Impulse> impulses;
  Backend backend = Backend::kCpu;
  int threads = 0;  // 0: every hardware thread
  std::string out_exr;
  std::vector<int> sizes{64, 128, 256, 512, 1024, 2048};
  std::string json_file;
};

Result<SimOptions> parse_sim_options(const std::vector<std::string>& args);
std::string sim_usage();
const char* to_string(Backend backend);

}  // namespace tarn::simtool
