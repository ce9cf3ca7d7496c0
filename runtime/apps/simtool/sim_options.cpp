#include "simtool/sim_options.h"

#include <cmath>

#include "core/parse_number.h"
#include <sstream>

namespace tarn::simtool {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator))
    parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

}  // namespace

const char* to_string(Backend backend) {
  switch (backend) {
    case Backend::kCpu:
      return "cpu";
    case Backend::kGpu:
      return "gpu";
    case Backend::kAll:
      return "all";
  }
  return "?";
}

std::string sim_usage() {
  return R"(usage:
  tarn-sim --model wave|columns --size N --steps K [--c 5] [--h 2] [--dt 0.016]
           [--damping 0.99] [--impulse X,Y,AMP]... [--backend cpu|gpu] [--threads T]
           --out FILE.exr
      Runs an NxN grid whose outer ring of cells is pinned. Each impulse adds AMP metres to
      u at column X, row Y before the first step. After K steps writes u as a single-channel
      float32 EXR (image row Y = grid row Y).
  tarn-sim --bench [--model wave|columns] [--sizes 64,128,256,512,1024,2048]
           [--backend cpu|gpu|all] [--threads T] [--json FILE]
      Times the step per grid size: ms/step, simulation time ratio (dt / seconds per step at
      dt = 0.016) and Mcells/s, as a table and optionally as JSON rows.
  --threads T   CPU worker threads including the caller (default: all hardware threads)
)";
}

Result<SimOptions> parse_sim_options(const std::vector<std::string>& args) {
  SimOptions o;
  auto fail = [](const std::string& option, const std::string& reason) {
    return Error{"", option, reason};
  };
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const bool has_value = k + 1 < args.size();
    auto value = [&]() -> std::string { return has_value ? args[++k] : std::string(); };
    auto number = [&](float& out, const char* what) -> std::optional<Error> {
      if (!has_value) return fail(arg, std::string("needs ") + what);
      auto v = parse_number<float>(value());
      if (!v) return fail(arg, std::string("needs ") + what + ", a finite number");
      out = *v;
      return std::nullopt;
    };
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--bench") {
      o.bench = true;
    } else if (arg == "--model") {
      const std::string v = value();
      if (v == "wave") {
        o.params.model = sim::Model::kWave;
      } else if (v == "columns") {
        o.params.model = sim::Model::kColumns;
      } else {
        return fail(arg, "must be wave or columns");
      }
      o.model_given = true;
    } else if (arg == "--size") {
      auto v = has_value ? parse_number<int>(value()) : std::nullopt;
      if (!v || *v < 3 || *v > 8192) return fail(arg, "needs a grid size N in [3, 8192]");
      o.size = *v;
    } else if (arg == "--steps") {
      auto v = has_value ? parse_number<int>(value()) : std::nullopt;
      if (!v || *v < 0) return fail(arg, "needs a step count of at least 0");
      o.steps = *v;
    } else if (arg == "--c") {
      if (auto e = number(o.params.wave_speed, "a wave speed in m/s")) return *e;
    } else if (arg == "--h") {
      if (auto e = number(o.params.cell_m, "a cell size in metres")) return *e;
    } else if (arg == "--damping") {
      if (auto e = number(o.params.damping, "a damping factor")) return *e;
    } else if (arg == "--dt") {
      auto v = has_value ? parse_number<double>(value()) : std::nullopt;
      if (!v || *v <= 0.0) return fail(arg, "needs a time step in seconds above 0");
      o.dt_s = *v;
    } else if (arg == "--impulse") {
      const std::vector<std::string> parts = split(value(), ',');
      std::optional<int> x, y;
      std::optional<float> amplitude;
      if (parts.size() == 3) {
        x = parse_number<int>(parts[0]);
        y = parse_number<int>(parts[1]);
        amplitude = parse_number<float>(parts[2]);
      }
      if (!x || !y || !amplitude) return fail(arg, "needs X,Y,AMP (column, row, metres)");
      o.impulses.push_back({*x, *y, *amplitude});
    } else if (arg == "--backend") {
      const std::string v = value();
      if (v == "cpu") {
        o.backend = Backend::kCpu;
      } else if (v == "gpu") {
        o.backend = Backend::kGpu;
      } else if (v == "all") {
        o.backend = Backend::kAll;
      } else {
        return fail(arg, "must be cpu, gpu or all");
      }
    } else if (arg == "--threads") {
      auto v = has_value ? parse_number<int>(value()) : std::nullopt;
      if (!v || *v < 1 || *v > 256) return fail(arg, "needs a thread count in [1, 256]");
      o.threads = *v;
    } else if (arg == "--out") {
      o.out_exr = value();
      if (!o.out_exr.ends_with(".exr")) return fail(arg, "needs a FILE.exr path");
    } else if (arg == "--sizes") {
      o.sizes.clear();
      for (const std::string& part : split(value(), ',')) {
        auto v = parse_number<int>(part);
        if (!v || *v < 3 || *v > 8192) return fail(arg, "needs sizes like 64,128,256 in [3, 8192]");
        o.sizes.push_back(*v);
      }
      if (o.sizes.empty()) return fail(arg, "needs at least one size");
    } else if (arg == "--json") {
      o.json_file = value();
      if (o.json_file.empty()) return fail(arg, "needs a FILE path");
    } else {
      return fail(arg, "unknown option (see --help)");
    }
  }
  if (o.help) return o;
  if (Status valid = sim::validate(o.params, "sim"); !valid) {
    const std::string& place = valid.error().place;
    const std::string option = place.ends_with("wave_speed") ? "--c"
                               : place.ends_with("cell_m")   ? "--h"
                                                             : "--damping";
    return fail(option, valid.error().reason);
  }
  if (o.bench) {
    if (!o.out_exr.empty() || o.steps >= 0 || o.size > 0 || !o.impulses.empty()) {
      return fail("--bench", "takes --model, --sizes, --backend, --threads and --json only");
    }
    return o;
  }
  if (!o.model_given) return fail("--model", "missing: wave or columns");
  if (o.size == 0) return fail("--size", "missing: the grid size N");
  if (o.steps < 0) return fail("--steps", "missing: the step count K");
  if (o.out_exr.empty()) return fail("--out", "missing: the FILE.exr to write");
  if (o.backend == Backend::kAll) return fail("--backend", "all is for --bench; use cpu or gpu");
  for (const Impulse& i : o.impulses) {
    if (i.x < 0 || i.y < 0 || i.x >= o.size || i.y >= o.size) {
      return fail("--impulse", "cell " + std::to_string(i.x) + "," + std::to_string(i.y) +
                                   " is outside the " + std::to_string(o.size) + "x" +
                                   std::to_string(o.size) + " grid");
    }
  }
  if (o.backend == Backend::kGpu && o.params.model != sim::Model::kWave) {
    return fail("--backend", "gpu runs the wave model only");
  }
  return o;
}

}  // namespace tarn::simtool
