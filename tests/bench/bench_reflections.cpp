// tarn-bench reflections: every reflection policy at the same capture budget, side by side in
// one run, along a level's camera path, headless at a fixed size. Each policy has its own
// world::World (its own scheduler and its own, identical, deterministic water); one
// SceneRenderer draws every world's frame in turn (each as its own view, so their captures
// stay apart); the every-frame policy without interpolation is the reference the others are scored
// against on the water pixels: PSNR, and popping (pop_p99: the 99th percentile over frames of
// how much more the water changed from the previous frame than the reference's water did).
// Per row also the GPU-timed capture ms per frame (the timer queries ReflectionCaptures makes),
// the captures of groups none of whose water passed the depth test that frame (`wasted`, from
// an occlusion query per surface in the water pass) and the water pass's GPU ms. `--lookup
// both` runs the policies once per reflection lookup (each scored against its own
// every-frame rendering), `--sweep` once per cut of the level to its first 16/32/64/128
// surfaces, all in one run.

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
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
  std::vector<render::ReflectionLookup> lookups{render::ReflectionLookup::kPlain};
  bool sweep = false;  // the level cut to its first 16/32/64/128 surfaces, one set of runs each
  std::optional<double>
      share_px;  // near-level sharing's bound for the sharing runs (default: the level's)
  std::optional<std::string> json_file, markdown_file, plot_file;
  reflect::SchedulerTuning tuning;  // every world's schedulers (--tuning KEY=VALUE)
};

struct Run {
  std::string label;
  SchedulePolicy policy = SchedulePolicy::kGraded;
  bool interpolate = true;
  bool share = true;  // near-level sharing on (the level's bound or --share-px), else 0 px
  render::ReflectionLookup lookup = render::ReflectionLookup::kPlain;
  size_t reference = 0;  // index of the run this one is scored against (every-frame, same lookup)
  std::unique_ptr<world::World> world;
  world::ViewId view = 0;
  std::vector<double> frame_ms;
  std::vector<double> captures;
  std::vector<double> capture_ms;  // per frame: GPU ms of the captures whose timings arrived
  std::vector<double> water_ms;    // per frame: GPU ms of the water pass
  std::vector<double> water_px;    // per frame: water fragments that passed the depth test
  int captures_total = 0;
  int wasted = 0;                  // captures of groups with no visible water fragment that frame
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
  apps::add_choice(
      app, "--lookup", "plain|march|both", {"plain", "march", "both"},
      [&o](size_t index) {
        using render::ReflectionLookup;
        o.lookups = index == 0   ? std::vector{ReflectionLookup::kPlain}
                    : index == 1 ? std::vector{ReflectionLookup::kMarch}
                                 : std::vector{ReflectionLookup::kPlain, ReflectionLookup::kMarch};
      },
      "reflection lookup of every policy (default plain); both: the\npolicies once per lookup, "
      "each against its own every-frame");
  apps::add_flag(
      app, "--sweep", o.sweep,
      "cut the level to its first 16, 32, 64 and 128 surfaces (the\ncounts below its own, then "
      "the whole level if it has at most 128),\none set of policies each, in one run");
  apps::add_number(app, "--share-px", "PX", o.share_px, apps::NumberRange{0.0, 64.0}, "pixels",
                   "near-level sharing's bound for every run but \"graded, own\" "
                   "(default: the\nlevel's schedule.share_px); \"graded, own\" never shares");
  apps::add_tuning_option(app, o.tuning);
  apps::add_flag(app, "--quick", o.quick,
                 "160x90, 16 frames, warm-up 4 (a smoke run; numbers mean little)");
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name",
                 "write {\"rows\": [...]} as JSON");
  apps::add_text(app, "--markdown", "FILE", o.markdown_file, "needs a file name",
                 "write the table as Markdown (it is printed to stdout as well)");
  apps::add_text(app, "--plot", "FILE.png", o.plot_file, "needs a file name",
                 "plot per-frame PSNR and frame times, with --sweep PSNR and\ncapture ms by "
                 "surface count (needs gnuplot)");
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

const char* lookup_name(render::ReflectionLookup lookup) {
  return lookup == render::ReflectionLookup::kMarch ? "march" : "plain";
}

// The level with only its first `count` surfaces (in the level's order); the water of the
// others is taken out of the mask.
Level first_surfaces(const Level& level, size_t count) {
  Level cut = level;
  if (count >= cut.water.surfaces.size()) return cut;
  cut.water.surfaces.resize(count);
  std::set<int> kept;
  for (const WaterSurface& s : cut.water.surfaces)
    kept.insert(s.id);
  for (auto& id : cut.water.mask.ids) {
    if (id != 0 && !kept.count(id)) id = 0;
  }
  return cut;
}

// The surface counts of a run: the whole level, or with --sweep each of 16/32/64/128 below
// its count and then the whole level if it has at most 128.
std::vector<size_t> surface_counts(size_t surfaces, bool sweep) {
  if (!sweep) return {surfaces};
  std::vector<size_t> counts;
  for (size_t n : {16u, 32u, 64u, 128u}) {
    if (n < surfaces) counts.push_back(n);
  }
  if (surfaces <= 128) counts.push_back(surfaces);
  return counts;
}

// One table row's statistics, kept for the summary lines and the sweep plot.
struct RowStats {
  size_t surfaces = 0;
  std::string label;
  bool interpolate = true;
  render::ReflectionLookup lookup = render::ReflectionLookup::kPlain;
  double frame_ms = 0.0, capture_ms = 0.0, water_ms = 0.0, water_px = 0.0;
  double psnr_db = 0.0, pop_p99 = 0.0, captures = 0.0;
  double frame_ratio = 0.0, capture_ratio = 0.0;
  int wasted = 0, captures_total = 0;
  bool reference = false;
};

}  // namespace

int run_reflections(ReflectionsOptions o) {
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 16;
    o.warmup_frames = 4;
  }

  auto loaded = load_level(o.level_path);
  if (!loaded) return apps::report(loaded.error());
  const Level& full_level = loaded->level;
  if (full_level.cameras.empty()) {
    return apps::report(Error{o.level_path, "", "the level has no camera path"});
  }
  const std::string camera_name =
      o.camera ? *o.camera
               : (full_level.cameras.count("walk") ? "walk" : full_level.cameras.begin()->first);
  const auto path = apps::find_camera_path(full_level, o.level_path, camera_name);
  if (!path) return apps::report(path.error());

  auto context = gl::HeadlessContext::create();
  if (!context) return apps::report(context.error());
  // Per lookup, the reference first: the others are scored against it frame by frame.
  // "graded, own": graded with near-level sharing off, so the PSNR of shared captures (the
  // graded row) stands beside that of every group's own; every-frame, the reference, never
  // shares either.
  const std::tuple<const char*, SchedulePolicy, bool, bool> kPolicies[] = {
      {"every-frame", SchedulePolicy::kEveryFrame, false, false},
      {"graded", SchedulePolicy::kGraded, true, true},
      {"graded, own", SchedulePolicy::kGraded, true, false},
      {"graded", SchedulePolicy::kGraded, false, true},
      {"round-robin", SchedulePolicy::kRoundRobin, true, true},
      {"nearest", SchedulePolicy::kNearest, true, true}};
  constexpr size_t kPolicyCount = std::size(kPolicies);
  const bool several_lookups = o.lookups.size() > 1;

  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::vector<RowStats> stats;
  std::ostringstream md;
  md << "| surfaces | lookup | policy | interpolate | captures/frame | frame ms (median) | "
        "× every-frame | capture ms (median) | × every-frame | wasted | water ms (median) | "
        "PSNR dB | pop_p99 |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream per_frame_data;  // for the per-frame plot (the last cut's runs)
  std::vector<Run> last_runs;

  for (const size_t surfaces : surface_counts(full_level.water.surfaces.size(), o.sweep)) {
    const Level level = first_surfaces(full_level, surfaces);
    world::PropAssets assets;
    std::vector<Run> runs(kPolicyCount * o.lookups.size());
    for (size_t r = 0; r < runs.size(); ++r) {
      Run& run = runs[r];
      std::tie(run.label, run.policy, run.interpolate, run.share) = kPolicies[r % kPolicyCount];
      run.lookup = o.lookups[r / kPolicyCount];
      run.reference = r - r % kPolicyCount;
      world::WorldOptions world_options;
      world_options.level_folder = loaded->folder;
      world_options.scheduler_tuning = o.tuning;
      auto world = world::World::create(level, assets, world_options);
      if (!world) return apps::report(world.error());
      run.world = std::make_unique<world::World>(std::move(*world));
      run.view = static_cast<world::ViewId>(r);
      reflect::ScheduleOptions schedule = run.world->schedule();
      schedule.policy = run.policy;
      schedule.interpolate = run.interpolate;
      schedule.budget.captures_per_frame =
          run.policy == SchedulePolicy::kEveryFrame ? 64 : o.captures;
      schedule.budget.budget_ms = 0.0;
      if (!run.share) {
        schedule.share_px = 0.0;
      } else if (o.share_px) {
        schedule.share_px = *o.share_px;
      }
      run.world->set_schedule(schedule);
    }
    // After the worlds: they load the props' assets the renderer uploads.
    auto renderer = render::SceneRenderer::create(level, assets, loaded->folder);
    if (!renderer) return apps::report(renderer.error());
    renderer->set_water_probes({.gpu_time = true, .visible_pixels = true});

    gl::RenderTarget target(o.width, o.height);
    const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
    const float far_m = far_plane_for(level.terrain);
    // Per run: its reference's pixels, water mask and change since the last frame.
    std::vector<std::vector<uint8_t>> reference(runs.size()), water(runs.size());
    std::vector<double> reference_delta(runs.size(), 0.0);
    for (int frame = 0; frame < o.frames; ++frame) {
      const double t_s = frame * o.dt_s;
      const CameraState camera = camera_on_path(**path, t_s, aspect, far_m);
      const bool counted = frame >= o.warmup_frames;
      for (size_t r = 0; r < runs.size(); ++r) {
        Run& run = runs[r];
        if (frame > 0) run.world->step(o.dt_s);
        renderer->set_reflection_lookup(run.lookup);
        std::optional<world::FrameReport> report;
        Error failure;
        const double ms = time_ms([&] {
          const world::FrameState state =
              run.world->frame(run.view, camera, t_s, glm::ivec2(o.width, o.height));
          auto rendered = renderer->render(state, target);
          if (!rendered) {
            failure = rendered.error();
            return;
          }
          run.world->report(run.view, *rendered);
          report = std::move(*rendered);
          glFinish();
        });
        if (!report) return apps::report(failure);
        const render::WaterPassMeasurement probes = renderer->read_water_probes();
        const reflect::CapturePlan& plan = *run.world->last_plan(run.view);
        std::vector<uint8_t> pixels = target.read_rgb8();
        const size_t ref = run.reference;
        if (r == ref) {
          reference[ref] = pixels;
          water[ref] = renderer->read_water_mask();
          if (!run.previous.empty())
            reference_delta[ref] = mean_abs_change(pixels, run.previous, water[ref]);
        }
        if (counted) {
          run.frame_ms.push_back(ms);
          run.captures.push_back(static_cast<double>(plan.captured_groups.size()));
          double capture_ms = 0.0;
          for (const auto& timing : report->capture_gpu_ms)
            capture_ms += timing.second;
          run.capture_ms.push_back(capture_ms);
          run.water_ms.push_back(probes.gpu_ms);
          double water_px = 0.0;
          for (const auto& [id, px] : probes.visible_px)
            water_px += static_cast<double>(px);
          run.water_px.push_back(water_px);
          // A capture is wasted when none of its group's water passed the depth test.
          for (const int group : plan.captured_groups) {
            uint64_t visible = 0;
            for (const reflect::SurfacePlan& s : plan.surfaces) {
              const auto px = probes.visible_px.find(s.id);
              if (s.group == group && px != probes.visible_px.end()) visible += px->second;
            }
            ++run.captures_total;
            if (visible == 0) ++run.wasted;
          }
          double squared = 0.0, n = 0.0;
          const std::vector<uint8_t>& mask = water[ref];
          for (size_t p = 0; p < mask.size(); ++p) {
            if (!mask[p]) continue;
            for (size_t c = 0; c < 3; ++c) {
              const double d = double(pixels[p * 3 + c]) - double(reference[ref][p * 3 + c]);
              squared += d * d;
            }
            n += 3.0;
          }
          run.squared_error_sum += squared;
          run.water_samples += n;
          run.psnr_db.push_back(psnr_from_mse(n > 0.0 ? squared / n : 0.0));
          if (!run.previous.empty()) {
            run.pop.push_back(
                std::max(0.0, mean_abs_change(pixels, run.previous, mask) - reference_delta[ref]));
          }
        }
        run.previous = std::move(pixels);
      }
      if (frame % 25 == 0) {
        std::fprintf(stderr, "%zu surfaces: frame %d/%d\n", surfaces, frame, o.frames);
      }
    }

    // This cut's rows.
    char line[512];
    for (const Run& run : runs) {
      const Run& reference_run = runs[run.reference];
      RowStats row;
      row.surfaces = surfaces;
      row.label = run.label;
      row.interpolate = run.interpolate;
      row.lookup = run.lookup;
      row.reference = &run == &reference_run;
      row.frame_ms = timing_stats(run.frame_ms).median_ms;
      row.capture_ms = timing_stats(run.capture_ms).median_ms;
      row.water_ms = timing_stats(run.water_ms).median_ms;
      row.water_px = timing_stats(run.water_px).median_ms;
      const double reference_capture_ms = timing_stats(reference_run.capture_ms).median_ms;
      row.frame_ratio = row.frame_ms / timing_stats(reference_run.frame_ms).median_ms;
      row.capture_ratio = reference_capture_ms > 0.0 ? row.capture_ms / reference_capture_ms : 0.0;
      for (double c : run.captures)
        row.captures += c;
      row.captures /= static_cast<double>(std::max<size_t>(run.captures.size(), 1));
      row.psnr_db =
          psnr_from_mse(run.water_samples > 0.0 ? run.squared_error_sum / run.water_samples : 0.0);
      row.pop_p99 = percentile(run.pop, 0.99);
      row.wasted = run.wasted;
      row.captures_total = run.captures_total;
      nlohmann::ordered_json json_row = {{"policy", run.label},
                                         {"share_px", run.world->schedule().share_px},
                                         {"interpolate", run.interpolate},
                                         {"captures_per_frame", row.captures},
                                         {"frame_ms", row.frame_ms}};
      json_row["psnr_db"] =
          row.reference ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(row.psnr_db);
      json_row["pop_p99"] = row.pop_p99;
      json_row["lookup"] = lookup_name(run.lookup);
      json_row["surfaces"] = surfaces;
      json_row["capture_ms"] = row.capture_ms;
      json_row["wasted"] = row.wasted;
      json_row["captures_counted"] = row.captures_total;
      json_row["water_ms"] = row.water_ms;
      json_row["water_px"] = row.water_px;
      // Per counted frame (from --warmup on): the water PSNR and the popping, for plots.
      json_row["psnr_db_per_frame"] = run.psnr_db;
      json_row["pop_per_frame"] = run.pop;
      rows.push_back(json_row);
      stats.push_back(row);
      char psnr_text[32];
      std::snprintf(psnr_text, sizeof psnr_text, "%.1f", row.psnr_db);
      std::snprintf(line, sizeof line,
                    "| %zu | %s | %s%s | %s | %.2f | %.1f | %.2f | %.2f | %.2f | %d / %d | %.2f | "
                    "%s | %.3f |\n",
                    surfaces, lookup_name(run.lookup), run.label.c_str(),
                    row.reference ? " (reference)" : "", run.interpolate ? "yes" : "no",
                    row.captures, row.frame_ms, row.frame_ratio, row.capture_ms, row.capture_ratio,
                    row.wasted, row.captures_total, row.water_ms, row.reference ? "—" : psnr_text,
                    row.pop_p99);
      md << line;
    }
    last_runs = std::move(runs);
  }

  char line[512];
  std::snprintf(line, sizeof line,
                "\n%s, camera '%s', %dx%d, %d frames at dt %.4f s (first %d left out), "
                "%d captures per frame, blend_parallax_px %g, blend_start_w %g, %s\n",
                full_level.name.c_str(), camera_name.c_str(), o.width, o.height, o.frames, o.dt_s,
                o.warmup_frames, o.captures, o.tuning.blend_parallax_px, o.tuning.blend_start_w,
                gl::describe_current_context().c_str());
  md << line;
  // The march's cost, policy by policy: the same frames, water pass GPU time per water pixel.
  if (several_lookups) {
    md << "\n";
    const size_t set = kPolicyCount * o.lookups.size();
    for (size_t first = 0; first + set <= stats.size(); first += set) {
      for (size_t k = 0; k < kPolicyCount; ++k) {
        const RowStats& plain = stats[first + k];
        const RowStats& march = stats[first + kPolicyCount + k];
        const double per_px_ns =
            march.water_px > 0.0 ? (march.water_ms - plain.water_ms) * 1e6 / march.water_px : 0.0;
        std::snprintf(line, sizeof line,
                      "march cost, %zu surfaces, %s%s: water pass %.2f -> %.2f ms over %.0f water "
                      "px, %+.1f ns per water pixel\n",
                      plain.surfaces, plain.label.c_str(), plain.interpolate ? "" : " (no interp)",
                      plain.water_ms, march.water_ms, march.water_px, per_px_ns);
        md << line;
      }
    }
  }
  std::printf("%s", md.str().c_str());

  if (o.markdown_file) {
    std::ofstream out(*o.markdown_file);
    out << md.str();
    if (!out) return apps::report(Error{*o.markdown_file, "", "could not be written"});
  }
  if (o.json_file) {
    nlohmann::ordered_json doc = {{"suite", "reflections"},
                                  {"level", full_level.name},
                                  {"camera", camera_name},
                                  {"size", {o.width, o.height}},
                                  {"frames", o.frames},
                                  {"warmup_frames", o.warmup_frames},
                                  {"dt_s", o.dt_s},
                                  {"captures", o.captures},
                                  {"blend_parallax_px", o.tuning.blend_parallax_px},
                                  {"blend_start_w", o.tuning.blend_start_w},
                                  {"renderer", gl::describe_current_context()},
                                  {"rows", rows}};
    std::ofstream out(*o.json_file);
    out << doc.dump(2) << "\n";
    if (!out) return apps::report(Error{*o.json_file, "", "could not be written"});
  }
  if (o.plot_file) {
    auto title = [&](const std::string& label, bool interpolate, render::ReflectionLookup lookup) {
      return label + (interpolate ? " (interp" : " (no interp") +
             (several_lookups ? std::string(", ") + lookup_name(lookup) : std::string()) + ")";
    };
    const std::filesystem::path data =
        std::filesystem::path(*o.plot_file).replace_extension(".dat");
    std::ostringstream script;
    script << "set terminal pngcairo size 1100,700 font 'sans,11'\nset output '" << *o.plot_file
           << "'\nset multiplot layout 2,1 title 'tarn-bench reflections: " << full_level.name
           << ", " << o.captures << " captures per frame'\nset key outside right\nset grid\n";
    const size_t set = kPolicyCount * o.lookups.size();
    if (o.sweep) {
      // PSNR and capture ms (× every-frame) of each scored policy by surface count.
      {
        std::ofstream out(data);
        for (size_t first = 0; first + set <= stats.size(); first += set) {
          out << stats[first].surfaces;
          for (size_t k = 0; k < set; ++k)
            out << " " << stats[first + k].psnr_db << " " << stats[first + k].capture_ratio;
          out << "\n";
        }
      }
      script << "set logscale x 2\nset xlabel 'surfaces'\nset ylabel 'water PSNR vs every-frame "
                "(dB)'\nset yrange [25:60]\nplot ";
      bool comma = false;
      for (size_t k = 0; k < set; ++k) {
        if (k % kPolicyCount == 0) continue;
        script << (comma ? ", " : "") << "'" << data.string() << "' using 1:" << 2 + 2 * k
               << " with linespoints lw 2 lt " << k + 1 << " title '"
               << title(stats[k].label, stats[k].interpolate, stats[k].lookup) << "'";
        comma = true;
      }
      script << "\nset ylabel 'capture ms × every-frame'\nset yrange [0:1]\nplot ";
      comma = false;
      for (size_t k = 0; k < set; ++k) {
        if (k % kPolicyCount == 0) continue;
        script << (comma ? ", " : "") << "'" << data.string() << "' using 1:" << 3 + 2 * k
               << " with linespoints lt " << k + 1 << " title '"
               << title(stats[k].label, stats[k].interpolate, stats[k].lookup) << "'";
        comma = true;
      }
    } else {
      // Per-frame PSNR of each scored policy, and per-frame times.
      {
        std::ofstream out(data);
        for (size_t f = 0; f < last_runs[0].frame_ms.size(); ++f) {
          out << f + static_cast<size_t>(o.warmup_frames);
          for (const Run& run : last_runs)
            out << " " << run.psnr_db[f] << " " << run.frame_ms[f];
          out << "\n";
        }
      }
      script << "set ylabel 'water PSNR vs every-frame (dB)'\nset yrange [20:60]\nplot ";
      bool comma = false;
      for (size_t r = 0; r < last_runs.size(); ++r) {
        if (r % kPolicyCount == 0) continue;
        const Run& run = last_runs[r];
        script << (comma ? ", " : "") << "'" << data.string() << "' using 1:" << 2 + 2 * r
               << " with lines lw 2 lt " << r + 1 << " title '"
               << title(run.label, run.interpolate, run.lookup) << "'";
        comma = true;
      }
      script << "\nset ylabel 'frame ms'\nset xlabel 'frame'\nset yrange [0:*]\nplot ";
      for (size_t r = 0; r < last_runs.size(); ++r) {
        const Run& run = last_runs[r];
        script << (r > 0 ? ", " : "") << "'" << data.string() << "' using 1:" << 3 + 2 * r
               << " with lines lt " << r + 1 << " title '"
               << title(run.label, run.interpolate, run.lookup) << "'";
      }
    }
    script << "\nunset multiplot\n";
    FILE* gnuplot = popen("gnuplot 2>&1", "w");
    if (!gnuplot) {
      return apps::report(Error{
          *o.plot_file, "", "gnuplot could not be started (scripts/install-deps.sh installs it)"});
    }
    std::fputs(script.str().c_str(), gnuplot);
    if (pclose(gnuplot) != 0) {
      return apps::report(
          Error{*o.plot_file, "",
                "gnuplot failed (is it installed? scripts/install-deps.sh installs it)"});
    }
    std::filesystem::remove(data);
  }
  return exit_code_after_gl_errors(**context);
}

int run_reflections_suite(std::span<const std::string> args) {
  return apps::run_tool(kReflectionsCommandLine, {args.begin(), args.end()}, run_reflections);
}

}  // namespace tarn::bench
