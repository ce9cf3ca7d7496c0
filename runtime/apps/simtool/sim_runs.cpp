#include "simtool/sim_runs.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "gl/gl_context.h"
#include "level/atomic_file.h"
#include "render/gpu_wave_sim.h"
#include "sim/height_field.h"
#include "sim/reference_step.h"
#include "sim/thread_pool.h"

namespace tarn::simtool {

namespace {

using apps::report;

int thread_count(const SimOptions& o) {
  return o.threads > 0 ? o.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// One grid on one backend, behind the same three calls.
class Grid {
 public:
  virtual ~Grid() = default;
  virtual void step_many(double dt_s, int count) = 0;
  virtual void finish() {}  // waits for queued work (GPU)
  virtual std::vector<float> heights() = 0;
};

class CpuGrid : public Grid {
 public:
  CpuGrid(sim::HeightField field, int threads) : field_(std::move(field)), pool_(threads) {}
  void step_many(double dt_s, int count) override { field_.step_many(dt_s, count, &pool_); }
  std::vector<float> heights() override {
    return {field_.heights().begin(), field_.heights().end()};
  }

 private:
  sim::HeightField field_;
  sim::ThreadPool pool_;
};

class GpuGrid : public Grid {
 public:
  explicit GpuGrid(render::GpuWaveSim gpu) : gpu_(std::move(gpu)) {}
  void step_many(double dt_s, int count) override {
    for (int k = 0; k < count; ++k)
      gpu_.step(dt_s);
  }
  void finish() override { glFinish(); }
  std::vector<float> heights() override { return gpu_.download_heights(); }

 private:
  render::GpuWaveSim gpu_;
};

// The initial state both backends start from.
Result<sim::HeightField> initial_field(const SimOptions& o, int size) {
  auto field = sim::HeightField::create(size, size, o.params);
  if (!field) return field.error();
  for (const Impulse& i : o.impulses)
    field->add_impulse(i.x, i.y, i.amplitude_m);
  return field;
}

Result<std::unique_ptr<Grid>> make_grid(Backend backend, sim::HeightField field, int threads,
                                        std::unique_ptr<gl::HeadlessContext>& context) {
  if (backend == Backend::kCpu) {
    return std::unique_ptr<Grid>(std::make_unique<CpuGrid>(std::move(field), threads));
  }
  if (!context) {
    auto made = gl::HeadlessContext::create();
    if (!made) return Error{"", "--backend gpu", made.error().reason};
    context = std::move(*made);
  }
  auto gpu = render::GpuWaveSim::create(field);
  if (!gpu) return gpu.error();
  return std::unique_ptr<Grid>(std::make_unique<GpuGrid>(std::move(*gpu)));
}

Status write_exr(const std::string& path, int size, const std::vector<float>& heights) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    return Error{path, "--out", "the folder does not exist"};
  }
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  Status staged = transaction.stage(
      target.filename().string(), [&](const std::filesystem::path& temp) -> Status {
        auto out = OIIO::ImageOutput::create("exr");
        OIIO::ImageSpec spec(size, size, 1, OIIO::TypeDesc::FLOAT);
        spec.channelnames = {"Y"};
        spec.attribute("DateTime", "1970:01:01 00:00:00");  // byte-stable output
        if (!out || !out->open(temp.string(), spec) ||
            !out->write_image(OIIO::TypeDesc::FLOAT, heights.data()) || !out->close()) {
          return Error{path, "--out", out ? out->geterror() : OIIO::geterror()};
        }
        return Ok{};
      });
  if (!staged) return staged;
  return transaction.commit();
}

// Seconds per step of the plain single-thread wave loop (sim/reference_step.cpp) on the
// same grid, measured in the same run so the ratio holds whatever else the machine does.
double plain_seconds_per_step(const sim::SimParams& params, int size) {
  const size_t n = static_cast<size_t>(size) * size;
  std::vector<float> u(n, 0.0f), v(n, 0.0f), u_next(n, 0.0f);
  std::vector<uint8_t> pinned(n, 0);
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      if (i == 0 || j == 0 || i == size - 1 || j == size - 1)
        pinned[static_cast<size_t>(j) * size + i] = 1;
    }
  }
  u[static_cast<size_t>(size / 2) * size + size / 2] = 1.0f;
  long long steps = 0;
  double seconds = 0.0;
  while (seconds < 0.25 || steps < 2) {
    const auto start = std::chrono::steady_clock::now();
    sim::reference_wave_step(size, size, params, sim::kReferenceDtS, u, v, u_next, pinned);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::swap(u, u_next);
    ++steps;
  }
  return seconds / static_cast<double>(steps);
}

}  // namespace

int run_to_exr(const SimOptions& o) {
  auto field = initial_field(o, o.size);
  if (!field) return report(field.error());
  std::unique_ptr<gl::HeadlessContext> context;
  auto grid = make_grid(o.backend, std::move(*field), thread_count(o), context);
  if (!grid) return report(grid.error());
  (*grid)->step_many(o.dt_s, o.steps);
  (*grid)->finish();
  if (context) {
    if (Status clean = gl::check_no_gl_errors(context->gl_errors()); !clean) {
      return report(clean.error());
    }
  }
  if (Status written = write_exr(o.out_exr, o.size, (*grid)->heights()); !written) {
    return report(written.error());
  }
  return 0;
}

int run_bench(const SimOptions& o) {
  std::vector<Backend> backends;
  if (o.backend == Backend::kCpu || o.backend == Backend::kAll) backends.push_back(Backend::kCpu);
  if (o.backend == Backend::kGpu || o.backend == Backend::kAll) backends.push_back(Backend::kGpu);
  if (o.params.model != sim::Model::kWave) std::erase(backends, Backend::kGpu);
  const int threads = thread_count(o);
  if (!o.json_file.empty()) {
    // Refuse an unwritable --json before minutes of measuring, not after.
    std::ofstream probe(o.json_file, std::ios::app);
    if (!probe) return report(Error{o.json_file, "--json", "cannot be written"});
  }
  std::unique_ptr<gl::HeadlessContext> context;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();

  std::printf("%-8s %-7s %7s %6s %11s %10s %10s %10s\n", "model", "backend", "threads", "size",
              "ms/step", "STR", "Mcells/s", "vs plain");
  for (Backend backend : backends) {
    for (int size : o.sizes) {
      SimOptions bench = o;
      bench.impulses = {{size / 2, size / 2, 1.0f}, {size / 3, size / 4, -0.5f}};
      auto field = initial_field(bench, size);
      if (!field) return report(field.error());
      auto grid = make_grid(backend, std::move(*field), threads, context);
      if (!grid) return report(grid.error());
      // Warm up, then time batches until at least 0.4 s has passed.
      (*grid)->step_many(sim::kReferenceDtS, 4);
      (*grid)->finish();
      long long steps = 0;
      double seconds = 0.0;
      int batch = 2;
      while (seconds < 0.4) {
        const auto start = std::chrono::steady_clock::now();
        (*grid)->step_many(sim::kReferenceDtS, batch);
        (*grid)->finish();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        steps += batch;
        batch *= 2;
      }
      const double seconds_per_step = seconds / static_cast<double>(steps);
      // The plain loop is the wave model's; other models get no ratio.
      const bool has_plain = o.params.model == sim::Model::kWave;
      const double plain_seconds = has_plain ? plain_seconds_per_step(o.params, size) : 0.0;
      const double str = sim::kReferenceDtS / seconds_per_step;
      const double mcells = static_cast<double>(size) * size / seconds_per_step / 1e6;
      const int shown_threads = backend == Backend::kCpu ? threads : 0;
      const std::string ratio =
          has_plain ? std::to_string(plain_seconds / seconds_per_step).substr(0, 5) + "x" : "-";
      std::printf("%-8s %-7s %7d %6d %11.4f %10.2f %10.1f %10s\n", sim::to_string(o.params.model),
                  to_string(backend), shown_threads, size, seconds_per_step * 1e3, str, mcells,
                  ratio.c_str());
      std::fflush(stdout);
      nlohmann::ordered_json row = {{"model", sim::to_string(o.params.model)},
                                    {"backend", to_string(backend)},
                                    {"threads", shown_threads},
                                    {"size", size},
                                    {"ms_per_step", seconds_per_step * 1e3},
                                    {"str", str},
                                    {"mcells_per_s", mcells}};
      if (has_plain) row["speedup_vs_plain_loop"] = plain_seconds / seconds_per_step;
      rows.push_back(row);
    }
  }
  if (context) {
    if (Status clean = gl::check_no_gl_errors(context->gl_errors()); !clean) {
      return report(clean.error());
    }
  }
  if (!o.json_file.empty()) {
    std::ofstream out(o.json_file);
    out << rows.dump(2) << "\n";
    if (!out) return report(Error{o.json_file, "--json", "cannot be written"});
  }
  return 0;
}

}  // namespace tarn::simtool
