// tarn-bench reflections: every reflection policy at the same capture budget, side by side in
// one run, along a level's camera path, headless at a fixed size. Each policy has its own
// world::World (its own scheduler and its own, identical, deterministic water); one
// SceneRenderer draws every world's frame in turn (each as its own view, so their captures
// stay apart); the every-frame policy without interpolation is the reference the others are scored
// against on the water pixels: PSNR, and popping (pop_p99: the 99th percentile over frames of
// how much more the water changed from the previous frame than the reference's water did).

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench_suites.h"
#include "bench_timing.h"
#include "common/shared_options.h"
#include "gl/gl_context.h"
#include "gl/render_target.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "render/scene_renderer.h"
#include "world/world.h"

namespace tarn::bench {
namespace {

struct ReflectionsOptions {
  std::string level_path = "levels/terraces";
  std::optional<std::string> camera;  // default: "walk" when the level has it, else the first
  int width = 640, height = 360;
  int frames = 300;
  int warmup_frames = 30;  // left out of the statistics: every policy starts with no captures
  double dt_s = 1.0 / 30.0;
  int captures = 2;
  bool quick = false;  // 160x90, 16 frames, warm-up 4, whatever else is given
  std::optional<std::string> json_file, markdown_file, plot_file;
};

struct Run {
  std::string label;
  SchedulePolicy policy = SchedulePolicy::kGraded;
  bool interpolate = true;
  std::unique_ptr<world::World> world;
  world::ViewId view = 0;
  std::vector<double> frame_ms;
  std::vector<double> captures;
  std::vector<double> psnr_db;     // per frame (stat frames only)
  std::vector<double> pop;         // per frame: change beyond the reference's change
  double squared_error_sum = 0.0;  // over all water pixels and channels of stat frames
  double water_samples = 0.0;
  std::vector<uint8_t> previous;  // last frame's pixels
};

void declare(CLI::App& app, ReflectionsOptions& o) {
  apps::add_text(app, "--level", "L", o.level_path, "needs a level folder",
                 "level folder (default levels/terraces)");
  apps::add_camera_option(app, o.camera,
                          "camera path to follow (default walk, else the level's first)");
  apps::add_size_option(app, o.width, o.height, "frame size (default 640x360)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{2.0, 100000.0},
                   "a whole number of frames", "frames to render (default 300)");
  apps::add_number(app, "--warmup", "N", o.warmup_frames, apps::NumberRange{0.0, 100000.0},
                   "a whole number of frames", "frames left out of the statistics (default 30)");
  apps::add_number(app, "--dt", "S", o.dt_s, apps::kTimeStepRangeS, "seconds per frame",
                   "seconds per frame (default 1/30)");
  apps::add_number(app, "--captures", "K", o.captures, apps::kCapturesPerFrameRange,
                   "a capture count", "capture budget per frame for every policy (default 2)");
  apps::add_flag(app, "--quick", o.quick,
                 "160x90, 16 frames, warm-up 4 (a smoke run; numbers mean little)");
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name",
                 "write {\"rows\": [...]} as JSON");
  apps::add_text(app, "--markdown", "FILE", o.markdown_file, "needs a file name",
                 "write the table as Markdown (it is printed to stdout as well)");
  apps::add_text(app, "--plot", "FILE.png", o.plot_file, "needs a file name",
                 "plot per-frame PSNR and frame times (needs gnuplot)");
}

Status check(const ReflectionsOptions& o, const apps::OptionGiven&) {
  if (!o.quick && o.warmup_frames >= o.frames)
    return Error{"", "--warmup", "must be smaller than --frames"};
  return Ok{};
}

const apps::ToolInterface<ReflectionsOptions> kReflectionsCommandLine{
    .usage = "tarn-bench reflections [options]",
    .about = "",
    .declare = declare,
    .check = check,
};

int fail(const std::string& reason) {
  std::fprintf(stderr, "error: tarn-bench reflections: %s\n", reason.c_str());
  return 1;
}

// Mean absolute difference per channel over the water pixels.
double mean_abs_change(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                       const std::vector<uint8_t>& water) {
  double sum = 0.0, n = 0.0;
  for (size_t p = 0; p < water.size(); ++p) {
    if (!water[p]) continue;
    for (size_t c = 0; c < 3; ++c)
      sum += std::abs(int(a[p * 3 + c]) - int(b[p * 3 + c]));
    n += 3.0;
  }
  return n > 0.0 ? sum / n : 0.0;
}

double psnr_from_mse(double mse) {
  return mse <= 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);  // 99 = identical
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

int run_reflections(ReflectionsOptions o) {
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 16;
    o.warmup_frames = 4;
  }

  auto loaded = load_level(o.level_path);
  if (!loaded) {
    std::fprintf(stderr, "error: %s\n", loaded.error().message().c_str());
    return 1;
  }
  const Level& level = loaded->level;
  if (level.cameras.empty()) return fail(o.level_path + ": the level has no camera path");
  const std::string camera_name =
      o.camera ? *o.camera : (level.cameras.count("walk") ? "walk" : level.cameras.begin()->first);
  const auto path = apps::find_camera_path(level, o.level_path, camera_name);
  if (!path) return apps::report(path.error());

  auto context = gl::HeadlessContext::create();
  if (!context) {
    std::fprintf(stderr, "error: %s\n", context.error().message().c_str());
    return 1;
  }
  // The reference first: the others are scored against it frame by frame.
  world::PropAssets assets;
  std::vector<Run> runs(5);
  const std::tuple<const char*, SchedulePolicy, bool> kRuns[] = {
      {"every-frame", SchedulePolicy::kEveryFrame, false},
      {"graded", SchedulePolicy::kGraded, true},
      {"graded", SchedulePolicy::kGraded, false},
      {"round-robin", SchedulePolicy::kRoundRobin, true},
      {"nearest", SchedulePolicy::kNearest, true}};
  for (size_t r = 0; r < runs.size(); ++r) {
    Run& run = runs[r];
    std::tie(run.label, run.policy, run.interpolate) = kRuns[r];
    world::WorldOptions world_options;
    world_options.level_folder = loaded->folder;
    auto world = world::World::create(level, assets, world_options);
    if (!world) {
      std::fprintf(stderr, "error: %s\n", world.error().message().c_str());
      return 1;
    }
    run.world = std::make_unique<world::World>(std::move(*world));
    run.view = static_cast<world::ViewId>(r);
    reflect::ScheduleOptions schedule = run.world->schedule();
    schedule.policy = run.policy;
    schedule.interpolate = run.interpolate;
    schedule.budget.captures_per_frame =
        run.policy == SchedulePolicy::kEveryFrame ? 64 : o.captures;
    schedule.budget.budget_ms = 0.0;
    run.world->set_schedule(schedule);
  }
  // After the worlds: they load the props' assets the renderer uploads.
  auto renderer = render::SceneRenderer::create(level, assets, loaded->folder);
  if (!renderer) {
    std::fprintf(stderr, "error: %s\n", renderer.error().message().c_str());
    return 1;
  }

  gl::RenderTarget target(o.width, o.height);
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  const float far_m = far_plane_for(level.terrain);
  std::vector<double> reference_change;
  std::vector<uint8_t> reference_previous;
  for (int frame = 0; frame < o.frames; ++frame) {
    const double t_s = frame * o.dt_s;
    const CameraState camera = camera_on_path(**path, t_s, aspect, far_m);
    const bool counted = frame >= o.warmup_frames;
    std::vector<uint8_t> reference, water;
    double reference_delta = 0.0;
    for (size_t r = 0; r < runs.size(); ++r) {
      Run& run = runs[r];
      if (frame > 0) run.world->step(o.dt_s);
      Status drawn = Ok{};
      const double ms = time_ms([&] {
        drawn = render::render_view(*run.world, run.view, camera, t_s, *renderer, target);
        glFinish();
      });
      if (!drawn) return fail(drawn.error().message());
      std::vector<uint8_t> pixels = target.read_rgb8();
      if (r == 0) {
        reference = pixels;
        water = renderer->read_water_mask();
        if (!run.previous.empty()) reference_delta = mean_abs_change(pixels, run.previous, water);
      }
      if (counted) {
        run.frame_ms.push_back(ms);
        run.captures.push_back(
            static_cast<double>(run.world->last_plan(run.view)->captured_groups.size()));
        double squared = 0.0, n = 0.0;
        for (size_t p = 0; p < water.size(); ++p) {
          if (!water[p]) continue;
          for (size_t c = 0; c < 3; ++c) {
            const double d = double(pixels[p * 3 + c]) - double(reference[p * 3 + c]);
            squared += d * d;
          }
          n += 3.0;
        }
        run.squared_error_sum += squared;
        run.water_samples += n;
        run.psnr_db.push_back(psnr_from_mse(n > 0.0 ? squared / n : 0.0));
        if (!run.previous.empty()) {
          run.pop.push_back(
              std::max(0.0, mean_abs_change(pixels, run.previous, water) - reference_delta));
        }
      }
      run.previous = std::move(pixels);
    }
    if (frame % 25 == 0) {
      std::fprintf(stderr, "frame %d/%d\n", frame, o.frames);
    }
  }

  // The table.
  const double reference_ms = timing_stats(runs[0].frame_ms).median_ms;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::ostringstream md;
  md << "| policy | interpolate | captures/frame | frame ms (median) | × every-frame | PSNR dB | "
        "pop_p99 |\n|---|---|---|---|---|---|---|\n";
  char line[256];
  for (const Run& run : runs) {
    const double ms = timing_stats(run.frame_ms).median_ms;
    double captures = 0.0;
    for (double c : run.captures)
      captures += c;
    captures /= static_cast<double>(std::max<size_t>(run.captures.size(), 1));
    const bool is_reference = &run == &runs[0];
    const double psnr =
        psnr_from_mse(run.water_samples > 0.0 ? run.squared_error_sum / run.water_samples : 0.0);
    const double pop = percentile(run.pop, 0.99);
    nlohmann::ordered_json row = {{"policy", run.label},
                                  {"interpolate", run.interpolate},
                                  {"captures_per_frame", captures},
                                  {"frame_ms", ms}};
    row["psnr_db"] = is_reference ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(psnr);
    row["pop_p99"] = pop;
    rows.push_back(row);
    char psnr_text[32];
    std::snprintf(psnr_text, sizeof psnr_text, "%.1f", psnr);
    std::snprintf(line, sizeof line, "| %s%s | %s | %.2f | %.1f | %.2f | %s | %.3f |\n",
                  run.label.c_str(), is_reference ? " (reference)" : "",
                  run.interpolate ? "yes" : "no", captures, ms, ms / reference_ms,
                  is_reference ? "—" : psnr_text, pop);
    md << line;
  }
  std::snprintf(line, sizeof line,
                "\n%s, camera '%s', %dx%d, %d frames at dt %.4f s (first %d left out), "
                "%d captures per frame, %s\n",
                level.name.c_str(), camera_name.c_str(), o.width, o.height, o.frames, o.dt_s,
                o.warmup_frames, o.captures, gl::describe_current_context().c_str());
  md << line;
  std::printf("%s", md.str().c_str());

  if (o.markdown_file) {
    std::ofstream out(*o.markdown_file);
    out << md.str();
    if (!out) return fail(*o.markdown_file + ": could not be written");
  }
  if (o.json_file) {
    nlohmann::ordered_json doc = {{"suite", "reflections"},
                                  {"level", level.name},
                                  {"camera", camera_name},
                                  {"size", {o.width, o.height}},
                                  {"frames", o.frames},
                                  {"warmup_frames", o.warmup_frames},
                                  {"dt_s", o.dt_s},
                                  {"captures", o.captures},
                                  {"renderer", gl::describe_current_context()},
                                  {"rows", rows}};
    std::ofstream out(*o.json_file);
    out << doc.dump(2) << "\n";
    if (!out) return fail(*o.json_file + ": could not be written");
  }
  if (o.plot_file) {
    // Per-frame PSNR of each scored policy, and per-frame times, through gnuplot.
    const std::filesystem::path data =
        std::filesystem::path(*o.plot_file).replace_extension(".dat");
    {
      std::ofstream out(data);
      for (size_t f = 0; f < runs[0].frame_ms.size(); ++f) {
        out << f + static_cast<size_t>(o.warmup_frames);
        for (const Run& run : runs)
          out << " " << run.psnr_db[f] << " " << run.frame_ms[f];
        out << "\n";
      }
    }
    std::ostringstream script;
    script << "set terminal pngcairo size 1100,700 font 'sans,11'\nset output '" << *o.plot_file
           << "'\nset multiplot layout 2,1 title 'tarn-bench reflections: " << level.name << ", "
           << o.captures << " captures per frame'\nset key outside right\nset grid\n"
           << "set ylabel 'water PSNR vs every-frame (dB)'\nset yrange [20:60]\nplot ";
    for (size_t r = 1; r < runs.size(); ++r) {
      script << (r > 1 ? ", " : "") << "'" << data.string() << "' using 1:" << 2 + 2 * r
             << " with lines lw 2 lt " << r + 1 << " title '" << runs[r].label
             << (runs[r].interpolate ? " (interp)" : " (no interp)") << "'";
    }
    script << "\nset ylabel 'frame ms'\nset xlabel 'frame'\nset yrange [0:*]\nplot ";
    for (size_t r = 0; r < runs.size(); ++r) {
      script << (r > 0 ? ", " : "") << "'" << data.string() << "' using 1:" << 3 + 2 * r
             << " with lines lt " << r + 1 << " title '" << runs[r].label
             << (runs[r].interpolate ? " (interp)" : " (no interp)") << "'";
    }
    script << "\nunset multiplot\n";
    FILE* gnuplot = popen("gnuplot 2>&1", "w");
    if (!gnuplot) return fail("gnuplot could not be started (scripts/install-deps.sh installs it)");
    std::fputs(script.str().c_str(), gnuplot);
    if (pclose(gnuplot) != 0) {
      return fail("gnuplot failed to write " + *o.plot_file +
                  " (is gnuplot installed? scripts/install-deps.sh installs it)");
    }
    std::filesystem::remove(data);
  }
  if (Status clean = gl::check_no_gl_errors((*context)->gl_errors()); !clean) {
    return fail(clean.error().message());
  }
  return 0;
}

int run_reflections_suite(std::span<const std::string> args) {
  return apps::run_tool(kReflectionsCommandLine, {args.begin(), args.end()}, run_reflections);
}

}  // namespace tarn::bench
