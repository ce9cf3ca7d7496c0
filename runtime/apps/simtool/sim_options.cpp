#include "simtool/sim_options.h"

#include <CLI/CLI.hpp>

#include <array>
#include <cmath>
#include <sstream>

#include "core/parse_number.h"

namespace tarn::simtool {

namespace {

// The largest impulse amplitude, metres (see --impulse).
constexpr float kMaxImpulseM = 1000.0f;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator))
    parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

// A grid is N x N cells with its outer ring pinned: 3 is the least with a free cell.
constexpr apps::NumberRange kGridSizeRange{3.0, 8192.0};

void declare(CLI::App& app, SimOptions& o) {
  apps::add_flag(app, "--bench", o.bench, "time the step per grid size instead of one run");
  apps::add_choice(
      app, "--model", "wave|columns", {"wave", "columns"},
      [&o](size_t index) {
        o.params.model = index == 0 ? sim::Model::kWave : sim::Model::kColumns;
      },
      "the simulation model");
  apps::add_number(app, "--size", "N", o.size, kGridSizeRange, "a grid size N",
                   "an N x N grid whose outer ring of cells is pinned");
  apps::add_number(app, "--steps", "K", o.steps, apps::NumberRange{.min = 0.0}, "a step count",
                   "steps to run");
  // Any finite number here: sim::validate() holds the rules for the parameters (checked below).
  apps::add_number(app, "--c", "M/S", o.params.wave_speed, apps::NumberRange{},
                   "a wave speed in m/s", "wave speed (default 5)");
  apps::add_number(app, "--h", "M", o.params.cell_m, apps::NumberRange{}, "a cell size in metres",
                   "cell size (default 2)");
  apps::add_number(app, "--dt", "S", o.dt_s, apps::kTimeStepRangeS, "a time step in seconds",
                   "time step (default 0.016)");
  apps::add_number(app, "--damping", "D", o.params.damping, apps::NumberRange{}, "a damping factor",
                   "damping per step (default 0.99)");
  apps::add_value(
      app, "--impulse", "X,Y,AMP",
      "add AMP metres (within ±1000) to u at column X, row Y before the first\nstep (repeatable)",
      [&o](const std::string& text) {
        const std::vector<std::string> parts = split(text, ',');
        std::optional<int> x, y;
        std::optional<float> amplitude;
        if (parts.size() == 3) {
          x = parse_number<int>(parts[0]);
          y = parse_number<int>(parts[1]);
          amplitude = parse_number<float>(parts[2]);
        }
        if (!x || !y || !amplitude) return std::string("needs X,Y,AMP (column, row, metres)");
        // An amplitude the float field can carry through the steps without overflowing.
        if (!(std::abs(*amplitude) <= kMaxImpulseM))
          return std::string("AMP must be within ±1000 m");
        o.impulses.push_back({*x, *y, *amplitude});
        return std::string();
      },
      apps::Repeats::kYes);
  apps::add_choice(
      app, "--backend", "cpu|gpu|all", {"cpu", "gpu", "all"},
      [&o](size_t index) {
        o.backend = std::array{Backend::kCpu, Backend::kGpu, Backend::kAll}[index];
      },
      "where the step runs (default cpu; all: --bench only)");
  apps::add_number(app, "--threads", "T", o.threads, apps::NumberRange{1.0, 256.0},
                   "a thread count",
                   "CPU worker threads including the caller\n(default: all hardware threads)");
  apps::add_text(app, "--out", "FILE.exr", o.out_exr, "needs a FILE.exr path",
                 "write u as a single-channel float32 EXR (image row Y = grid row Y)", ".exr");
  apps::add_value(
      app, "--sizes", "N,N,...", "--bench grid sizes (default 64,128,256,512,1024,2048)",
      [&o](const std::string& text) {
        const std::string refusal = "needs sizes like 64,128,256 " + kGridSizeRange.text();
        o.sizes.clear();
        for (const std::string& part : split(text, ',')) {
          const auto size = parse_number<int>(part);
          if (!size || !kGridSizeRange.contains(*size)) return refusal;
          o.sizes.push_back(*size);
        }
        if (o.sizes.empty()) return std::string("needs at least one size");
        return std::string();
      });
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a FILE path",
                 "--bench: also write the rows as JSON");
}

Status check(const SimOptions& o, const apps::OptionGiven& given) {
  auto fail = [](const std::string& option, const std::string& reason) {
    return Error{"", option, reason};
  };
  if (Status valid = sim::validate(o.params, "sim"); !valid) {
    const std::string& place = valid.error().place;
    const std::string option = place.ends_with("wave_speed") ? "--c"
                               : place.ends_with("cell_m")   ? "--h"
                                                             : "--damping";
    return fail(option, valid.error().reason);
  }
  if (o.bench) {
    for (const char* run_only : {"--out", "--steps", "--size", "--impulse"}) {
      if (given(run_only)) {
        return fail("--bench", "takes --model, --sizes, --backend, --threads and --json only");
      }
    }
    return Ok{};
  }
  if (!given("--model")) return fail("--model", "missing: wave or columns");
  if (!given("--size")) return fail("--size", "missing: the grid size N");
  if (!given("--steps")) return fail("--steps", "missing: the step count K");
  if (!given("--out")) return fail("--out", "missing: the FILE.exr to write");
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
  return Ok{};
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

const apps::ToolInterface<SimOptions> kSimCommandLine{
    .usage =
        "tarn-sim --model wave|columns --size N --steps K [options] --out FILE.exr\n"
        "       tarn-sim --bench [--model M] [--sizes N,N,...] [--backend B] [--threads T] "
        "[--json FILE]",
    .about =
        "Runs an NxN grid whose outer ring of cells is pinned; each impulse adds AMP metres "
        "to u\nbefore the first step; after K steps writes u as a float32 EXR. --bench times "
        "the step per\ngrid size: ms/step, simulation time ratio (dt / seconds per step at "
        "dt = 0.016) and\nMcells/s, as a table and optionally as JSON rows.",
    .declare = declare,
    .check = check,
};

}  // namespace tarn::simtool
