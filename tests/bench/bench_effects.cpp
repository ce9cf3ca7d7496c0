// tarn-bench effects: what a water effect costs, in one run. Each case is a level, a camera
// and a moment on its path, and one effect: the frame is drawn alternately with every effect
// on and with that one off (the same world, the same frames, interleaved so the shared
// machine's load falls on both alike), and each row gives the median frame ms (the whole
// render, captures, main pass, water, underwater pass and tone map) and water-pass GPU ms of
// both. The cases: tone_balance on Twin Lakes' jetty view and the pool, underwater on Twin
// Lakes' dive camera 1.5 m under the lower lake and the pool from under its surface.

#include <epoxy/gl.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <span>
#include <sstream>
#include <string>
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

struct EffectsOptions {
  int width = 1280, height = 720;
  int frames = 10;  // timed frames per setting (after the warm-up)
  int warmup_frames = 3;
  std::string root = ".";  // where levels/ and tests/golden/levels/ are
  bool quick = false;      // 160x90, 1 + 1 frames
  std::optional<std::string> json_file, markdown_file;
};

void declare(CLI::App& app, EffectsOptions& o) {
  apps::add_size_option(app, o.width, o.height, "frame size (default 1280x720)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{1.0, 10000.0},
                   "a whole number of frames", "timed frames per setting (default 10)");
  apps::add_number(app, "--warmup", "N", o.warmup_frames, apps::NumberRange{0.0, 10000.0},
                   "a whole number of frames", "untimed frames before them (default 3)");
  apps::add_text(app, "--root", "DIR", o.root, "needs a folder",
                 "the source tree holding levels/ and tests/golden/levels/ (default .)");
  apps::add_flag(app, "--quick", o.quick, "160x90, 1 frame after 1 (a smoke run)");
  add_output_options(app, o.json_file, o.markdown_file);
}

const apps::ToolInterface<EffectsOptions> kEffectsCommandLine{
    .usage = "tarn-bench effects [options]",
    .about = "",
    .declare = declare,
};

struct Case {
  const char* level;   // relative to --root
  const char* camera;  // one of its camera paths
  double t_s;          // where on it
  const char* effect;  // the kWaterEffectFlags name switched off
};

constexpr Case kCases[] = {
    {"levels/twin-lakes", "jetty", 0.5, "tone_balance"},
    {"tests/golden/levels/pool", "fixed", 0.5, "tone_balance"},
    {"levels/twin-lakes", "dive", 2.5, "underwater"},
    {"tests/golden/levels/pool", "under", 0.5, "underwater"},
};

struct Row {
  Case c{};
  double frame_on_ms = 0.0, frame_off_ms = 0.0, water_on_ms = 0.0, water_off_ms = 0.0;
};

Result<Row> measure(const Case& c, const EffectsOptions& o) {
  auto loaded = load_level(std::filesystem::path(o.root) / c.level);
  if (!loaded) return loaded.error();
  const Level& level = loaded->level;
  world::PropAssets assets;
  world::WorldOptions world_options;
  world_options.level_folder = loaded->folder;
  auto world = world::World::create(level, assets, world_options);
  if (!world) return world.error();
  auto renderer = render::SceneRenderer::create(level, assets, loaded->folder);
  if (!renderer) return renderer.error();
  renderer->set_water_probes({.gpu_time = true});
  gl::RenderTarget target(o.width, o.height);
  const CameraState camera = camera_on_path(
      level.cameras.at(c.camera), c.t_s, static_cast<float>(o.width) / static_cast<float>(o.height),
      far_plane_for(level.terrain));
  RenderSettings on = world->render_settings();
  RenderSettings off = on;
  for (const WaterEffectFlag& flag : kWaterEffectFlags)
    if (std::string(flag.name) == c.effect) off.effects.*flag.flag = false;
  std::vector<double> frame_ms[2], water_ms[2];
  constexpr double kDtS = 1.0 / 60.0;
  // The views' own clocks: each setting is a view of its own, so its captures stay its own.
  for (int frame = 0; frame < o.warmup_frames + o.frames; ++frame) {
    world->step(kDtS);
    for (int setting = 0; setting < 2; ++setting) {
      world->set_render_settings(setting == 0 ? on : off);
      Status drawn = Ok{};
      const double ms = time_ms([&] {
        drawn =
            render::render_view(*world, setting, camera, c.t_s + frame * kDtS, *renderer, target);
        glFinish();
      });
      if (!drawn) return drawn.error();
      if (frame < o.warmup_frames) continue;
      frame_ms[setting].push_back(ms);
      water_ms[setting].push_back(renderer->read_water_probes().gpu_ms);
    }
  }
  Row row;
  row.c = c;
  row.frame_on_ms = timing_stats(frame_ms[0]).median_ms;
  row.frame_off_ms = timing_stats(frame_ms[1]).median_ms;
  row.water_on_ms = timing_stats(water_ms[0]).median_ms;
  row.water_off_ms = timing_stats(water_ms[1]).median_ms;
  return row;
}

double percent_more(double with, double without) {
  return without > 0.0 ? 100.0 * (with / without - 1.0) : 0.0;
}

int run_effects(EffectsOptions o) {
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 1;
    o.warmup_frames = 1;
  }
  auto context = gl::HeadlessContext::create();
  if (!context) return apps::report(context.error());
  std::vector<Row> rows;
  std::ostringstream md;
  md << "| level | camera | t s | effect | frame ms on | off | +% | water pass ms on | off | +% "
        "|\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Case& c : kCases) {
    auto row = measure(c, o);
    if (!row) return apps::report(row.error());
    rows.push_back(*row);
    char line[320];
    std::snprintf(
        line, sizeof line, "| %s | %s | %.1f | %s | %.1f | %.1f | %+.1f | %.2f | %.2f | %+.1f |\n",
        std::filesystem::path(c.level).filename().c_str(), c.camera, c.t_s, c.effect,
        row->frame_on_ms, row->frame_off_ms, percent_more(row->frame_on_ms, row->frame_off_ms),
        row->water_on_ms, row->water_off_ms, percent_more(row->water_on_ms, row->water_off_ms));
    md << line;
  }
  md << "\n"
     << o.width << "x" << o.height << ", median of " << o.frames << " frames after "
     << o.warmup_frames << ", each setting a view of its own, interleaved frame by frame. "
     << gl::describe_current_context() << "\n";
  std::printf("%s", md.str().c_str());
  nlohmann::ordered_json doc = {{"suite", "effects"},
                                {"size", {o.width, o.height}},
                                {"frames", o.frames},
                                {"renderer", gl::describe_current_context()},
                                {"rows", nlohmann::ordered_json::array()}};
  for (const Row& r : rows) {
    doc["rows"].push_back({{"level", r.c.level},
                           {"camera", r.c.camera},
                           {"t_s", r.c.t_s},
                           {"effect", r.c.effect},
                           {"frame_on_ms", r.frame_on_ms},
                           {"frame_off_ms", r.frame_off_ms},
                           {"water_on_ms", r.water_on_ms},
                           {"water_off_ms", r.water_off_ms}});
  }
  if (Status s = write_output(o.markdown_file, md.str()); !s) return apps::report(s.error());
  if (Status s = write_output(o.json_file, doc.dump(2) + "\n"); !s) return apps::report(s.error());
  return exit_code_after_gl_errors(**context);
}

}  // namespace

int run_effects_suite(std::span<const std::string> args) {
  return apps::run_tool(kEffectsCommandLine, {args.begin(), args.end()}, run_effects);
}

}  // namespace tarn::bench
