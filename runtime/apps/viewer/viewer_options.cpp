#include "viewer/viewer_options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <sstream>
#include <string_view>
#include <vector>

#include "common/shared_options.h"
#include "core/parse_number.h"

namespace tarn::viewer {

std::optional<WaterEffects> parse_effects(const std::string& list) {
  // The comma-separated names, each checked against kWaterEffectFlags.
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    names.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  const auto flag_named = [](std::string_view name) -> const WaterEffectFlag* {
    const auto named = std::find_if(kWaterEffectFlags.begin(), kWaterEffectFlags.end(),
                                    [&](const WaterEffectFlag& e) { return name == e.name; });
    return named == kWaterEffectFlags.end() ? nullptr : &*named;
  };
  WaterEffects effects;  // every effect on
  if (names.front() == "all") {
    // "all,-NAME,...": every effect but the named ones, so a case written as "all but one"
    // stays that when effects are added.
    for (size_t k = 1; k < names.size(); ++k) {
      if (names[k].empty() || names[k][0] != '-') return std::nullopt;
      const WaterEffectFlag* named = flag_named(std::string_view(names[k]).substr(1));
      if (!named) return std::nullopt;
      effects.*named->flag = false;
    }
    return effects;
  }
  for (const WaterEffectFlag& effect : kWaterEffectFlags)
    effects.*effect.flag = false;
  if (list == "none") return effects;
  for (const std::string& name : names) {
    const WaterEffectFlag* named = flag_named(name);
    if (!named) return std::nullopt;
    effects.*named->flag = true;
  }
  return effects;
}

namespace {

// The effect names --effects takes, comma separated, in the order of kWaterEffectFlags.
std::string effect_names() {
  std::string names;
  for (const WaterEffectFlag& effect : kWaterEffectFlags)
    names += (names.empty() ? "" : ", ") + std::string(effect.name);
  return names;
}

void declare(CLI::App& app, ViewerOptions& o) {
  apps::add_positional(app, "LEVEL", o.level_path, "a level folder or its level.json");
  apps::add_flag(app, "--headless", o.headless, "render without a window (EGL, no display needed)");
  apps::add_size_option(app, o.width, o.height, "frame size in pixels (default 1280x720)");
  apps::add_camera_option(
      app, o.camera, "follow the level's camera path NAME\n(default: a view of the whole terrain)");
  apps::add_number(app, "--frames", "N", o.frames, apps::NumberRange{.min = 1},
                   "a whole number of frames", "render N frames and stop (headless default 1)");
  apps::add_number(app, "--dt", "S", o.dt_s, apps::kTimeStepRangeS, "a time step in seconds",
                   "fixed time step in seconds\n(headless default 1/60; window: real time)");
  apps::add_text(app, "--screenshot", "FILE.png", o.screenshot_png, "needs a FILE.png path",
                 "write the last frame to FILE.png", ".png");
  apps::add_text(app, "--sequence", "DIR", o.sequence_dir, "needs a folder for the frames",
                 "write frames as DIR/frame-NNNNN.png (in a window: as shown,\nHUD and overlay "
                 "included; headless with --frames and --dt: repeatable)");
  apps::add_number(app, "--sequence-every", "K", o.sequence_every, apps::NumberRange{.min = 1},
                   "a whole number of frames", "only every K-th frame of the sequence (default 1)");
  apps::add_value(
      app, "--drop", "X,Z", "drop a ripple at world point (X, Z) metres on frame 0 (repeatable)",
      [&o](const std::string& text) {
        const size_t comma = text.find(',');
        const auto x =
            comma == std::string::npos ? std::nullopt : parse_number<float>(text.substr(0, comma));
        const auto z =
            comma == std::string::npos ? std::nullopt : parse_number<float>(text.substr(comma + 1));
        if (!x || !z) return std::string("needs a world point X,Z in metres, like 120,88");
        o.drops.push_back({*x, *z});
        return std::string();
      },
      apps::Repeats::kYes);
  apps::add_choice(
      app, "--water-sim", "cpu|gpu", {"cpu", "gpu"},
      [&o](size_t index) { o.gpu_water = index == 1; },
      "where the wave-model water steps\n(default cpu: repeatable bit for bit)");
  apps::add_number(app, "--exposure", "E", o.exposure, apps::NumberRange{0.01, 100.0},
                   "an exposure", "scales the HDR scene before tone mapping (default 1)");
  std::ostringstream default_error;
  default_error << kDefaultTerrainErrorPx;
  apps::add_number(app, "--terrain-error-px", "PX", o.terrain_error_px,
                   apps::NumberRange{0.0, kMaxTerrainErrorPx}, "an error bound in pixels",
                   "the terrain LOD's screen-space error bound at the view's size\n(default " +
                       default_error.str() + "; 0 draws the full mesh, no LOD)");
  std::ostringstream default_water_lod;
  default_water_lod << world::kDefaultWaterLodPx;
  apps::add_number(app, "--water-lod-px", "PX", o.water_lod_px,
                   apps::NumberRange{0.0, world::kMaxWaterLodPx}, "a size in pixels",
                   "the pixels of the view's height a drawn water cell may cover:\nfar "
                   "surfaces are drawn coarse (default " +
                       default_water_lod.str() + "; 0: a vertex per cell)");
  apps::add_text(app, "--check-asset", "FILE", o.check_asset_path, "needs a .gltf or .glb FILE",
                 "load one .gltf/.glb, print a summary line (triangles, bounds,\nmaterials) and "
                 "exit; no LEVEL needed");
  apps::add_schedule_options(app, o.schedule);
  apps::add_flag(app, "--no-occlusion", o.no_occlusion,
                 "plan reflections by the surfaces' bounds, not by the water pixels\n"
                 "the GPU counted on screen (occlusion)");
  apps::add_text(app, "--trace", "FILE.jsonl", o.trace_jsonl, "needs a FILE.jsonl path",
                 "write the reflection plan of every frame, as tarn-schedule does");
  apps::add_value(app, "--effects", "LIST",
                  "water effects that are on: all, none, all,-NAME,... (all but those),\n"
                  "or a comma list of " +
                      effect_names() + "\n(default: the level's; keys 1-9 toggle them)",
                  [&o](const std::string& text) {
                    const auto effects = parse_effects(text);
                    if (!effects)
                      return "needs all, none, all,-NAME,... or a comma list of " + effect_names();
                    o.effects = *effects;
                    return std::string();
                  });
  apps::add_flag(app, "--overlay", o.overlay, "start with the reflection overlay shown (key O)");
  apps::add_number(app, "--heights-view", "M", o.heights_view_m,
                   apps::NumberRange{0.0, 10.0, true, false}, "metres at full colour",
                   "colour the water by its simulated height instead of shading\nit: grey at "
                   "rest, red above, blue below, full colour at M metres");
  apps::add_choice(
      app, "--reflection-lookup", "plain|march", {"plain", "march"},
      [&o](size_t index) { o.reflection_march = index == 1; },
      "how the water finds its reflection in a capture: project the\nwater point (plain, the "
      "default) or march the reflected ray\nthrough the capture's depth (right parallax for a "
      "stale capture)");
  apps::add_flag(app, "--memory-report", o.memory_report,
                 "headless: print resident memory after the warm-up (the first\ntenth of the "
                 "frames) and its largest growth after it");
}

Status check(const ViewerOptions& o, const apps::OptionGiven& given) {
  if (given("--sequence-every") && !o.sequence_dir) {
    return Error{"", "--sequence-every", "needs --sequence DIR to say where the frames go"};
  }
  if (o.memory_report && !o.headless) {
    return Error{"", "--memory-report", "works with --headless only"};
  }
  if (!o.check_asset_path && o.level_path.empty()) {
    return Error{"", "LEVEL", "missing: give a level folder or its level.json (see --help)"};
  }
  return Ok{};
}

}  // namespace

const apps::ToolInterface<ViewerOptions> kViewerCommandLine{
    .usage = "tarn-viewer LEVEL [options]",
    .about = "",
    .declare = declare,
    .check = check,
};

}  // namespace tarn::viewer
