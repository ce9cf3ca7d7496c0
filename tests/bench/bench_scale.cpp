// tarn-bench scale: how frame cost grows with the level, in one run. The same landscape (the
// big sample level, runtime/apps/levelgen/big_level.h) is generated at 513², 1025², 2049² and
// 4097² samples and drawn from the same camera with the terrain LOD on (the default error
// bound) and off (the full mesh); then, at 1025², with 16 up to 256 surfaces (the level's 138
// and hill tarns beyond them), most of them asleep by the level's simulation settings. Each
// row: terrain_samples, surfaces, frame_ms, main_ms, capture_ms, sim_ms, triangles, rss_mb,
// awake surfaces and cells, and the water's memory (CPU simulation state, GPU textures and
// index buffers); main_ms times each frame again with the reflection effect off (no
// captures), capture_ms is the difference. The terrain rows draw the water grids in full
// (--water-lod-px 0), the surface sweep with the water LOD at its default bound, and its
// largest count once more in full, so the two stand side by side (water triangles too).

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/levelgen/big_level.h"
#include "bench_suites.h"
#include "bench_timing.h"
#include "common/shared_options.h"
#include "gl/gl_context.h"
#include "gl/render_target.h"
#include "level/camera_path.h"
#include "level/framing.h"
#include "render/scene_renderer.h"
#include "world/water_lod.h"
#include "world/world.h"

namespace tarn::bench {
namespace {

struct ScaleOptions {
  int width = 1280, height = 720;
  int frames = 6;  // timed frames per row (after the warm-up)
  int warmup_frames = 2;
  double camera_t_s = 18.0;  // where on the level's "valley" path the camera stands
  bool quick = false;        // 160x90, 257² and 513², 8 and 16 surfaces, 1 + 1 frames
  bool sweep_only = false;   // only the surface sweep (no terrain rows)
  std::optional<std::string> json_file, markdown_file, plot_file;
};

void declare(CLI::App& app, ScaleOptions& o) {
  apps::add_size_option(app, o.width, o.height, "frame size (default 1280x720)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{1.0, 10000.0},
                   "a whole number of frames", "timed frames per row (default 6)");
  apps::add_number(app, "--warmup", "N", o.warmup_frames, apps::NumberRange{0.0, 10000.0},
                   "a whole number of frames", "untimed frames before them (default 2)");
  apps::add_flag(app, "--quick", o.quick,
                 "160x90, 257 and 513 samples, 8 and 16 surfaces, 1 frame (a smoke run)");
  apps::add_flag(app, "--sweep-only", o.sweep_only,
                 "only the rows over 16..256 surfaces, not the terrain sizes");
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name",
                 "write {\"rows\": [...]} as JSON");
  apps::add_text(app, "--markdown", "FILE", o.markdown_file, "needs a file name",
                 "write the table as Markdown (it is printed to stdout as well)");
  apps::add_text(app, "--plot", "FILE.png", o.plot_file, "needs a file name",
                 "plot main-pass ms over terrain size and frame ms over surfaces (gnuplot)");
}

const apps::ToolInterface<ScaleOptions> kScaleCommandLine{
    .usage = "tarn-bench scale [options]",
    .about = "",
    .declare = declare,
};

// The resident set of this process now, MiB (Linux /proc).
double rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0.0;
      status >> kb;
      return kb / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0.0;
}

struct Row {
  int samples = 0;
  int surfaces = 0;
  bool lod = true;
  bool water_lod = false;  // the water grids' LOD at its default bound, or a vertex per cell
  double frame_ms = 0.0, main_ms = 0.0, capture_ms = 0.0, sim_ms = 0.0;
  size_t triangles = 0, capture_triangles = 0;
  size_t water_triangles = 0;  // the main view's (captures draw no water)
  double rss_mb = 0.0;
  int awake_surfaces = 0;  // after the last frame's plan
  long long awake_cells = 0;
  size_t sim_state_bytes = 0, water_gpu_bytes = 0;  // all surfaces together
};

// The level's first `surfaces` surfaces (lakes first, then the ponds, then the streams), the
// others' samples dried; no props (their assets live only in a written level folder).
Level with_surfaces(Level level, int surfaces) {
  std::erase_if(level.water.surfaces,
                [surfaces](const WaterSurface& s) { return s.id > surfaces; });
  for (uint16_t& id : level.water.mask.ids)
    if (id > surfaces) id = 0;
  level.props.clear();
  return level;
}

Result<Row> measure(const Level& level, bool lod, bool water_lod, const ScaleOptions& o) {
  world::PropAssets assets;
  auto world = world::World::create(level, assets, world::WorldOptions{});
  if (!world) return world.error();
  auto renderer = render::SceneRenderer::create(level, assets, ".");
  if (!renderer) return renderer.error();
  renderer->set_terrain_error_px(lod ? kDefaultTerrainErrorPx : 0.0);
  renderer->set_water_lod_px(water_lod ? world::kDefaultWaterLodPx : 0.0);
  gl::RenderTarget target(o.width, o.height);
  Row row;
  const CameraState camera = camera_on_path(
      level.cameras.at("valley"), o.camera_t_s,
      static_cast<float>(o.width) / static_cast<float>(o.height), far_plane_for(level.terrain));
  std::vector<double> frame_ms, main_ms, sim_ms;
  constexpr double kDtS = 1.0 / 30.0;
  RenderSettings with_reflections = world->render_settings();
  RenderSettings without_reflections = with_reflections;
  without_reflections.effects.reflection = false;  // no captures: the main pass alone
  for (int frame = 0; frame < o.warmup_frames + o.frames; ++frame) {
    const double step_ms = time_ms([&] { world->step(kDtS); });
    const double t_s = frame * kDtS;
    Status drawn = Ok{};
    const auto render = [&] {
      drawn = render::render_view(*world, 0, camera, t_s, *renderer, target);
      glFinish();
    };
    world->set_render_settings(with_reflections);
    const double ms = time_ms(render);
    if (!drawn) return drawn.error();
    const size_t triangles = renderer->last_main_terrain_triangles();
    const size_t capture_triangles = renderer->last_capture_terrain_triangles();
    const size_t water_triangles = renderer->last_water_triangles();
    world->set_render_settings(without_reflections);
    const double main_pass_ms = time_ms(render);
    if (!drawn) return drawn.error();
    if (frame < o.warmup_frames) continue;
    frame_ms.push_back(ms);
    main_ms.push_back(main_pass_ms);
    sim_ms.push_back(step_ms);
    row.triangles = triangles;
    row.capture_triangles = capture_triangles;
    row.water_triangles = water_triangles;
  }
  row.samples = level.terrain.heightmap.width;
  row.surfaces = static_cast<int>(level.water.surfaces.size());
  row.lod = lod;
  row.water_lod = water_lod;
  row.frame_ms = timing_stats(frame_ms).median_ms;
  row.main_ms = timing_stats(main_ms).median_ms;
  // The captures: what the frame costs beyond the same frame without reflections.
  row.capture_ms = std::max(0.0, row.frame_ms - row.main_ms);
  row.sim_ms = timing_stats(sim_ms).median_ms;
  row.rss_mb = rss_mb();
  const world::WaterSimulation& water = world->water();
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    if (!water.asleep(k)) ++row.awake_surfaces;
    row.sim_state_bytes += water.state_bytes(k);
    row.water_gpu_bytes += renderer->water().gpu_bytes(water.surfaces()[k].id);
  }
  row.awake_cells = water.awake_cells();
  return row;
}

nlohmann::ordered_json to_json(const Row& r) {
  return {{"terrain_samples", r.samples},
          {"surfaces", r.surfaces},
          {"lod", r.lod},
          {"frame_ms", r.frame_ms},
          {"main_ms", r.main_ms},
          {"capture_ms", r.capture_ms},
          {"sim_ms", r.sim_ms},
          {"triangles", r.triangles},
          {"capture_triangles", r.capture_triangles},
          {"water_lod", r.water_lod},
          {"water_triangles", r.water_triangles},
          {"rss_mb", r.rss_mb},
          {"awake_surfaces", r.awake_surfaces},
          {"awake_cells", r.awake_cells},
          {"sim_state_bytes", r.sim_state_bytes},
          {"water_gpu_bytes", r.water_gpu_bytes}};
}

// gnuplot: main-pass ms over terrain samples (LOD on and off), frame ms over surfaces.
Status plot(const std::vector<Row>& rows, size_t terrain_rows, const std::string& png) {
  const std::string base = std::filesystem::path(png).replace_extension("").string();
  std::ofstream terrain_data(base + "-terrain.dat"), surface_data(base + "-surfaces.dat");
  for (const bool lod : {true, false}) {
    for (const Row& r : rows)
      if (r.lod == lod && static_cast<size_t>(&r - rows.data()) < terrain_rows)
        terrain_data << r.samples << " " << r.main_ms << " " << r.triangles << "\n";
    terrain_data << "\n\n";  // a gnuplot data block per LOD setting
  }
  for (size_t k = terrain_rows; k < rows.size(); ++k)
    if (rows[k].water_lod)  // the sweep; its full-water row stands beside it in the table
      surface_data << rows[k].surfaces << " " << rows[k].frame_ms << " " << rows[k].sim_ms << "\n";
  terrain_data.close();
  surface_data.close();
  std::ofstream gp(base + ".gp");
  gp << "set terminal pngcairo size 1100,450 font 'sans,11'\nset output '" << png << "'\n"
     << "set multiplot layout 1,2 title 'tarn-bench scale (Big Valley, llvmpipe, shared CPU)'\n"
     << "set grid\nset logscale x 2\nset xlabel 'terrain samples per side'\n"
     << "set ylabel 'main pass ms'\nset yrange [0:*]\n"
     << "plot '" << base << "-terrain.dat' index 0 using 1:2 with linespoints lw 2 title 'LOD "
     << "on', '' index 1 using 1:2 with linespoints lw 2 title 'LOD off (full mesh)'\n"
     << "unset logscale x\nset xlabel 'water surfaces (1025² terrain, LOD and water LOD on)'\n"
     << "set ylabel 'ms'\nplot '" << base << "-surfaces.dat' using 1:2 with linespoints lw 2 "
     << "title 'frame', '' using 1:3 with linespoints lw 2 title 'simulation step'\n"
     << "unset multiplot\n";
  gp.close();
  const std::string command = "gnuplot '" + base + ".gp' 2>&1";
  const int status = std::system(command.c_str());
  for (const char* suffix : {"-terrain.dat", "-surfaces.dat", ".gp"})
    std::filesystem::remove(base + suffix);
  if (status != 0)
    return Error{png, "plot", "gnuplot failed (scripts/install-deps.sh installs it)"};
  return Ok{};
}

}  // namespace

int run_scale(ScaleOptions o) {
  std::vector<int> sizes = {513, 1025, 2049, 4097};
  std::vector<int> surface_counts = {16, 32, 64, 128, 138, 192, 256};
  int sweep_size = 1025;
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 1;
    o.warmup_frames = 1;
    sizes = {257, 513};
    surface_counts = {8, 16};
    sweep_size = 257;
  }
  if (o.sweep_only) sizes.clear();
  auto context = gl::HeadlessContext::create();
  if (!context) return apps::report(context.error());

  std::vector<Row> rows;
  std::ostringstream md;
  md << "| terrain samples | surfaces | LOD | water LOD | frame ms | main ms | capture ms | "
        "sim ms | triangles (main) | water triangles | RSS MiB | awake | awake cells | "
        "sim KiB/surface | GPU KiB/surface "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto add = [&](const Level& level, bool lod, bool water_lod) -> Status {
    std::fprintf(stderr, "%d² samples, %zu surfaces, LOD %s, water LOD %s\n",
                 level.terrain.heightmap.width, level.water.surfaces.size(), lod ? "on" : "off",
                 water_lod ? "on" : "off");
    auto row = measure(level, lod, water_lod, o);
    if (!row) return row.error();
    rows.push_back(*row);
    char line[320];
    const double per_surface_kib = 1.0 / 1024.0 / std::max(1, row->surfaces);
    std::snprintf(
        line, sizeof line,
        "| %d² | %d | %s | %s | %.1f | %.1f | %.1f | %.2f | %zu | %zu | %.0f | %d | %lld | "
        "%.0f | %.0f |\n",
        row->samples, row->surfaces, lod ? "on" : "off", water_lod ? "on" : "off", row->frame_ms,
        row->main_ms, row->capture_ms, row->sim_ms, row->triangles, row->water_triangles,
        row->rss_mb, row->awake_surfaces, row->awake_cells,
        static_cast<double>(row->sim_state_bytes) * per_surface_kib,
        static_cast<double>(row->water_gpu_bytes) * per_surface_kib);
    md << line;
    return Ok{};
  };
  for (const int samples : sizes) {
    const Level level = with_surfaces(levelgen::make_big_valley(samples), surface_counts.front());
    for (const bool lod : {true, false})
      if (Status s = add(level, lod, false); !s) return apps::report(s.error());
  }
  // The rows of each size, LOD on then off, above; the surface sweep below.
  const size_t terrain_rows = rows.size();
  const Level sweep_level = levelgen::make_big_valley(sweep_size, surface_counts.back());
  for (const int surfaces : surface_counts)
    if (Status s = add(with_surfaces(sweep_level, surfaces), true, true); !s)
      return apps::report(s.error());
  if (Status s = add(with_surfaces(sweep_level, surface_counts.back()), true, false); !s)
    return apps::report(s.error());

  const auto sweep_row = [&](int surfaces, bool water_lod) -> const Row* {
    for (size_t k = terrain_rows; k < rows.size(); ++k)
      if (rows[k].surfaces == surfaces && rows[k].water_lod == water_lod) return &rows[k];
    return nullptr;
  };
  const auto frame_ms_with = [&](int surfaces) {
    const Row* r = sweep_row(surfaces, true);
    return r ? r->frame_ms : 0.0;
  };
  const auto main_ms_at = [&](int samples, bool lod) {
    for (const Row& r : rows)
      if (r.samples == samples && r.lod == lod) return r.main_ms;
    return 0.0;
  };
  if (sizes.empty()) sizes = {sweep_size};  // --sweep-only: no terrain ratios (0)
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
  char line[512];
  std::snprintf(
      line, sizeof line,
      "\nBig Valley resampled, camera 'valley' at t = %.0f s, %dx%d, median of %d frames "
      "after %d, LOD at %.1f px; main ms = the same frame without reflections (no "
      "captures), capture ms = frame - main; water LOD at %.1f px. Main pass at %d² "
      "over %d²: %.2fx with the LOD, %.2fx without. Frame with %d surfaces over %d: "
      "%.2fx. With %d surfaces, the water LOD against full water grids: %.2fx the "
      "frame ms, %.3fx the water triangles. %s\n",
      o.camera_t_s, o.width, o.height, o.frames, o.warmup_frames, kDefaultTerrainErrorPx,
      world::kDefaultWaterLodPx, sizes.back(), sizes.front(),
      o.sweep_only ? 0.0 : ratio(main_ms_at(sizes.back(), true), main_ms_at(sizes.front(), true)),
      o.sweep_only ? 0.0 : ratio(main_ms_at(sizes.back(), false), main_ms_at(sizes.front(), false)),
      surface_counts.back(), surface_counts.front(),
      ratio(frame_ms_with(surface_counts.back()), frame_ms_with(surface_counts.front())),
      surface_counts.back(),
      ratio(sweep_row(surface_counts.back(), true)->frame_ms,
            sweep_row(surface_counts.back(), false)->frame_ms),
      ratio(static_cast<double>(sweep_row(surface_counts.back(), true)->water_triangles),
            static_cast<double>(sweep_row(surface_counts.back(), false)->water_triangles)),
      gl::describe_current_context().c_str());
  md << line;
  std::printf("%s", md.str().c_str());

  if (o.markdown_file) {
    std::ofstream out(*o.markdown_file);
    out << md.str();
    if (!out) return apps::report(Error{*o.markdown_file, "", "could not be written"});
  }
  if (o.json_file) {
    nlohmann::ordered_json doc = {{"suite", "scale"},
                                  {"size", {o.width, o.height}},
                                  {"frames", o.frames},
                                  {"terrain_error_px", kDefaultTerrainErrorPx},
                                  {"water_lod_px", world::kDefaultWaterLodPx},
                                  {"renderer", gl::describe_current_context()},
                                  {"rows", nlohmann::ordered_json::array()}};
    for (const Row& r : rows)
      doc["rows"].push_back(to_json(r));
    std::ofstream out(*o.json_file);
    out << doc.dump(2) << "\n";
    if (!out) return apps::report(Error{*o.json_file, "", "could not be written"});
  }
  if (o.plot_file) {
    if (Status plotted = plot(rows, terrain_rows, *o.plot_file); !plotted)
      return apps::report(plotted.error());
  }
  return exit_code_after_gl_errors(**context);
}

int run_scale_suite(std::span<const std::string> args) {
  return apps::run_tool(kScaleCommandLine, {args.begin(), args.end()}, run_scale);
}

}  // namespace tarn::bench
