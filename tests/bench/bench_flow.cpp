// tarn-bench flow: what flow-map water costs the water pass. One level with a flow map (by
// default the stream golden level, the pool with a stream painted through it) is drawn along
// its camera path twice per frame, interleaved in one run: as it is, and with its flow map
// taken away (still water, the shader's flow terms off). Each has its own world and renderer;
// the water pass is GPU-timed (GL_TIME_ELAPSED) and the medians' ratio is the cost.

#include <epoxy/gl.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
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

struct FlowOptions {
  std::string level_path = "tests/golden/levels/stream";
  std::optional<std::string> camera;  // default: the level's first
  int width = 640, height = 360;
  int frames = 120;
  int warmup_frames = 10;
  bool quick = false;  // 160x90, 12 frames, warm-up 2
  std::optional<std::string> json_file;
};

void declare(CLI::App& app, FlowOptions& o) {
  apps::add_text(app, "--level", "L", o.level_path, "needs a level folder",
                 "a level with a flow map (default tests/golden/levels/stream)");
  apps::add_camera_option(app, o.camera, "camera path to follow (default the level's first)");
  apps::add_size_option(app, o.width, o.height, "frame size (default 640x360)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{2.0, 100000.0},
                   "a whole number of frames", "frames to render (default 120)");
  apps::add_number(app, "--warmup", "N", o.warmup_frames, apps::NumberRange{0.0, 100000.0},
                   "a whole number of frames", "frames left out of the statistics (default 10)");
  apps::add_flag(app, "--quick", o.quick, "160x90, 12 frames, warm-up 2 (a smoke run)");
  apps::add_text(app, "--json", "FILE", o.json_file, "needs a file name", "also write JSON here");
}

const apps::ToolInterface<FlowOptions> kFlowCommandLine{
    .usage = "tarn-bench flow [options]",
    .about = "",
    .declare = declare,
    .check = [](const FlowOptions& o, const apps::OptionGiven&) -> Status {
      if (o.warmup_frames >= o.frames)
        return Error{"", "--warmup", "must be smaller than --frames"};
      return Ok{};
    },
};

struct Variant {
  const char* label;
  Level level;
  std::unique_ptr<world::World> world;
  std::optional<render::SceneRenderer> renderer;
  std::vector<double> water_ms;
};

int run_flow(FlowOptions o) {
  if (o.quick) {
    o.width = 160;
    o.height = 90;
    o.frames = 12;
    o.warmup_frames = 2;
  }
  auto loaded = load_level(o.level_path);
  if (!loaded) return apps::report(loaded.error());
  if (loaded->level.water.flow.empty())
    return apps::report(Error{o.level_path, "water.flow", "the level has no flow map to measure"});
  if (loaded->level.cameras.empty())
    return apps::report(Error{o.level_path, "", "the level has no camera path"});
  const std::string camera_name = o.camera ? *o.camera : loaded->level.cameras.begin()->first;
  const auto path = apps::find_camera_path(loaded->level, o.level_path, camera_name);
  if (!path) return apps::report(path.error());
  auto context = gl::HeadlessContext::create();
  if (!context) return apps::report(context.error());

  Variant variants[2] = {{"still (flow map taken away)", loaded->level, nullptr, {}, {}},
                         {"flow map", loaded->level, nullptr, {}, {}}};
  variants[0].level.water.flow = {};
  world::PropAssets assets;
  for (Variant& v : variants) {
    world::WorldOptions options;
    options.level_folder = loaded->folder;
    auto world = world::World::create(v.level, assets, options);
    if (!world) return apps::report(world.error());
    v.world = std::make_unique<world::World>(std::move(*world));
    auto renderer = render::SceneRenderer::create(v.level, assets, loaded->folder);
    if (!renderer) return apps::report(renderer.error());
    v.renderer.emplace(std::move(*renderer));
    v.renderer->set_water_probes({.gpu_time = true});
  }
  gl::RenderTarget target(o.width, o.height);
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  const float far_m = far_plane_for(loaded->level.terrain);
  const double dt_s = 1.0 / 30.0;
  for (int frame = 0; frame < o.frames; ++frame) {
    const double t_s = frame * dt_s;
    const CameraState camera = camera_on_path(**path, t_s, aspect, far_m);
    for (Variant& v : variants) {
      if (frame > 0) v.world->step(dt_s);
      const world::FrameState state = v.world->frame(0, camera, t_s, glm::ivec2(o.width, o.height));
      auto rendered = v.renderer->render(state, target);
      if (!rendered) return apps::report(rendered.error());
      v.world->report(0, *rendered);
      const double ms = v.renderer->read_water_probes().gpu_ms;
      if (frame >= o.warmup_frames) v.water_ms.push_back(ms);
    }
  }
  const TimingStats still = timing_stats(variants[0].water_ms);
  const TimingStats flowing = timing_stats(variants[1].water_ms);
  const double ratio = still.median_ms > 0.0 ? flowing.median_ms / still.median_ms : 0.0;
  std::printf(
      "| level | water | water pass ms (median) | p90 | × still |\n|---|---|---|---|---|\n");
  for (const auto& [label, stats] :
       {std::pair{variants[0].label, still}, std::pair{variants[1].label, flowing}}) {
    std::printf("| %s | %s | %.3f | %.3f | %.3f |\n", loaded->level.name.c_str(), label,
                stats.median_ms, stats.p90_ms, stats.median_ms / std::max(still.median_ms, 1e-9));
  }
  if (o.json_file) {
    nlohmann::ordered_json j = {{"level", o.level_path},
                                {"frames", o.frames - o.warmup_frames},
                                {"size", {o.width, o.height}},
                                {"still_water_ms_median", still.median_ms},
                                {"flow_water_ms_median", flowing.median_ms},
                                {"flow_over_still", ratio}};
    std::ofstream(*o.json_file) << j.dump(2) << "\n";
  }
  return exit_code_after_gl_errors(**context);
}

}  // namespace

int run_flow_suite(std::span<const std::string> args) {
  return apps::run_tool(kFlowCommandLine, {args.begin(), args.end()}, run_flow);
}

}  // namespace tarn::bench
