#pragma once
// tarn-sim's command line (checks outside the project use it; keep it as it is):
//   tarn-sim --model wave|columns --size N --steps K [--c 5] [--h 2] [--dt 0.016]
//            [--damping 0.99] [--impulse X,Y,AMP]... [--backend cpu|gpu] [--threads T]
//            --out FILE.exr
//   tarn-sim --bench [--model wave|columns] [--sizes 64,128,...] [--backend cpu|gpu|all]
//            [--threads T] [--json FILE]
// Every option is declared once in sim_options.cpp; `tarn-sim --help` lists them.

#include <optional>
#include <string>
#include <vector>

#include "common/command_line.h"
#include "sim/sim_params.h"

namespace tarn::simtool {

struct Impulse {
  int x = 0, y = 0;  // column, row
  float amplitude_m = 0.0f;
};

enum class Backend { kCpu, kGpu, kAll };

struct SimOptions {
  bool bench = false;
  sim::SimParams params;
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

// apps::parse_command_line(kSimCommandLine, args) parses argv[1..].
extern const apps::ToolInterface<SimOptions> kSimCommandLine;
const char* to_string(Backend backend);

}  // namespace tarn::simtool
