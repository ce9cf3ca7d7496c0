// tarn-bench effects: what each named effect costs, in one run. A level is drawn from a point
// of one of its camera paths with the level's render settings, and again with the effect off,
// the two interleaved frame by frame so both see the same load on a shared machine. Each row:
// the effect, frame ms (captures included), main-pass ms (the same frame with the reflection
// effect off: no captures) and water-pass GPU ms (a GL_TIME_ELAPSED query around the water
// pass), each with the effect on and off, and the on/off ratios.

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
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
#include "level/camera_path.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "render/scene_renderer.h"
#include "world/world.h"

namespace tarn::bench {
namespace {

struct EffectsOptions {
  std::string level_path = "levels/twin-lakes";
  std::optional<std::string> camera;  // default: the level's first path
  double camera_t_s = 0.0;
  int width = 640, height = 360;
  int frames = 20;
  int warmup_frames = 3;
  bool quick = false;
  std::vector<size_t> effects;  // indices into kWaterEffectFlags
  std::optional<std::string> json_file;
};

void declare(CLI::App& app, EffectsOptions& o) {
  apps::add_text(app, "--level", "L", o.level_path, "needs a level folder",
                 "level folder (default levels/twin-lakes)");
  apps::add_camera_option(app, o.camera, "camera path to stand on (default the level's first)");
  apps::add_number(app, "--t", "S", o.camera_t_s, apps::NumberRange{0.0, 1.0e6},
                   "a time in seconds", "where on the path the camera stands (default 0)");
  apps::add_size_option(app, o.width, o.height, "frame size (default 640x360)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{1.0, 10000.0},
                   "a whole number of frames", "timed frames per setting (default 20)");
  apps::add_number(app, "--warmup", "N", o.warmup_frames, apps::NumberRange{0.0, 10000.0},
                   "a whole number of frames", "untimed frames before them (default 3)");
  apps::add_flag(app, "--quick", o.quick, "160x90, 2 frames (a smoke run)");
  apps::add_value(
      app, "--effect", "NAME", "an effect to measure (repeatable; default every effect)",
      [&o](const std::string& text) -> std::string {
        for (size_t k = 0; k < kWaterEffectFlags.size(); ++k) {
          if (text == kWaterEffectFlags[k].name) {
            o.effects.push_back(k);
            return "";
          }
        }
        std::string names;
        for (const WaterEffectFlag& flag : kWaterEffectFlags)
          names += std::string(names.empty() ? "" : ", ") + flag.name;
        return "must be one of " + names;
      },
      apps::Repeats::kYes);
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name",
                 "write {\"rows\": [...]} as JSON");
}

const apps::ToolInterface<EffectsOptions> kEffectsCommandLine{
    .usage = "tarn-bench effects [options]",
    .about = "",
    .declare = declare,
};

struct Times {
  std::vector<double> frame_ms, main_ms, water_ms;
};

struct Row {
  std::string effect;
  double frame_on = 0, frame_off = 0, main_on = 0, main_off = 0, water_on = 0, water_off = 0;
};

double ratio(double a, double b) {
  return b > 0.0 ? a / b : 0.0;
}

int run_effects(EffectsOptions o) {
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 2;
    o.warmup_frames = 1;
  }
  if (o.effects.empty())
    for (size_t k = 0; k < kWaterEffectFlags.size(); ++k)
      o.effects.push_back(k);
  auto loaded = load_level(o.level_path);
  if (!loaded) return apps::report(loaded.error());
  const Level& level = loaded->level;
  if (level.cameras.empty())
    return apps::report(Error{o.level_path, "", "the level has no camera path"});
  const auto path =
      apps::find_camera_path(level, o.level_path, o.camera.value_or(level.cameras.begin()->first));
  if (!path) return apps::report(path.error());

  auto context = gl::HeadlessContext::create();
  if (!context) return apps::report(context.error());
  world::PropAssets assets;
  world::WorldOptions world_options;
  world_options.level_folder = loaded->folder;
  auto world = world::World::create(level, assets, world_options);
  if (!world) return apps::report(world.error());
  auto renderer = render::SceneRenderer::create(level, assets, loaded->folder);
  if (!renderer) return apps::report(renderer.error());
  renderer->set_water_probes({.gpu_time = true, .visible_pixels = false});
  gl::RenderTarget target(o.width, o.height);
  const CameraState camera = camera_on_path(
      **path, o.camera_t_s, static_cast<float>(o.width) / static_cast<float>(o.height),
      far_plane_for(level.terrain));

  std::vector<Row> rows;
  for (const size_t k : o.effects) {
    const WaterEffectFlag& flag = kWaterEffectFlags[k];
    RenderSettings on = level.render;
    on.effects.*flag.flag = true;
    RenderSettings off = on;
    off.effects.*flag.flag = false;
    Times times[2];  // [0] on, [1] off
    for (int frame = 0; frame < o.warmup_frames + o.frames; ++frame) {
      for (int setting = 0; setting < 2; ++setting) {
        const RenderSettings& settings = setting == 0 ? on : off;
        Status drawn = Ok{};
        const auto render = [&] {
          drawn = render::render_view(*world, 0, camera, 0.0, *renderer, target);
          glFinish();
        };
        world->set_render_settings(settings);
        const double frame_ms = time_ms(render);
        if (!drawn) return apps::report(drawn.error());
        RenderSettings main_only = settings;
        main_only.effects.reflection = false;
        world->set_render_settings(main_only);
        const double main_ms = time_ms(render);
        if (!drawn) return apps::report(drawn.error());
        const double water_ms = renderer->read_water_probes().gpu_ms;
        if (frame < o.warmup_frames) continue;
        times[setting].frame_ms.push_back(frame_ms);
        times[setting].main_ms.push_back(main_ms);
        times[setting].water_ms.push_back(water_ms);
      }
    }
    const auto median = [](const std::vector<double>& ms) { return timing_stats(ms).median_ms; };
    rows.push_back({flag.name, median(times[0].frame_ms), median(times[1].frame_ms),
                    median(times[0].main_ms), median(times[1].main_ms), median(times[0].water_ms),
                    median(times[1].water_ms)});
  }

  std::ostringstream md;
  md << "| effect | frame ms on | off | × | main ms on | off | × | water ms on | off | × |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line,
                  "| %s | %.2f | %.2f | %.3f | %.2f | %.2f | %.3f | %.2f | %.2f | %.3f |\n",
                  r.effect.c_str(), r.frame_on, r.frame_off, ratio(r.frame_on, r.frame_off),
                  r.main_on, r.main_off, ratio(r.main_on, r.main_off), r.water_on, r.water_off,
                  ratio(r.water_on, r.water_off));
    md << line;
  }
  md << "\n"
     << o.level_path << ", camera '" << o.camera.value_or(level.cameras.begin()->first) << "' at "
     << o.camera_t_s << " s, " << o.width << "x" << o.height << ", median of " << o.frames
     << " frames per setting, " << gl::describe_current_context() << "\n";
  std::printf("%s", md.str().c_str());
  if (o.json_file) {
    nlohmann::ordered_json doc = {{"suite", "effects"},
                                  {"level", o.level_path},
                                  {"size", {o.width, o.height}},
                                  {"frames", o.frames},
                                  {"renderer", gl::describe_current_context()},
                                  {"rows", nlohmann::ordered_json::array()}};
    for (const Row& r : rows) {
      doc["rows"].push_back({{"effect", r.effect},
                             {"frame_ms_on", r.frame_on},
                             {"frame_ms_off", r.frame_off},
                             {"main_ms_on", r.main_on},
                             {"main_ms_off", r.main_off},
                             {"water_ms_on", r.water_on},
                             {"water_ms_off", r.water_off}});
    }
    std::ofstream out(*o.json_file);
    out << doc.dump(2) << "\n";
    if (!out) return apps::report(Error{*o.json_file, "", "could not be written"});
  }
  return exit_code_after_gl_errors(**context);
}

}  // namespace

int run_effects_suite(std::span<const std::string> args) {
  return apps::run_tool(kEffectsCommandLine, {args.begin(), args.end()}, run_effects);
}

}  // namespace tarn::bench
