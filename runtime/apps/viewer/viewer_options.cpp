#include "viewer/viewer_options.h"

#include <algorithm>
#include <cmath>

#include "core/parse_number.h"

namespace tarn::viewer {

std::string viewer_usage() {
  return R"(usage: tarn-viewer LEVEL [options]
  LEVEL                 a level folder or its level.json
  --headless            render without a window (EGL, no display needed)
  --size WxH            frame size in pixels (default 1280x720)
  --camera NAME         follow the level's camera path NAME (default: a view of the whole terrain)
  --frames N            render N frames and stop (headless default 1)
  --dt S                fixed time step in seconds (headless default 1/60; window: real time)
  --screenshot FILE.png write the last frame to FILE.png
  --sequence DIR        write frames as DIR/frame-NNNNN.png (in a window: as shown, HUD and
                        overlay included; headless with --frames and --dt: repeatable)
  --sequence-every K    only every K-th frame of the sequence (default 1)
  --drop X,Z            drop a ripple at world point (X, Z) metres on frame 0 (repeatable)
  --water-sim cpu|gpu   where the wave-model water steps (default cpu: repeatable bit for bit)
  --exposure E          scales the HDR scene before tone mapping (default 1)
  --check-asset FILE    load one .gltf/.glb, print a summary line (triangles, bounds,
                        materials) and exit; no LEVEL needed
  --policy P            reflection schedule: graded, every-frame, round-robin or nearest
                        (default: the level's)
  --captures K          reflection captures per frame, 0..64 (default: the level's)
  --budget-ms X         capture milliseconds per frame, 0 = none (default: the level's)
  --no-interp           show each surface's newest capture only, no blending
  --trace FILE.jsonl    write the reflection plan of every frame, as tarn-schedule does
  --effects LIST        water effects that are on: all, none, or a comma list of reflection,
                        refraction, fresnel, fog, specular, detail_normals, displacement
                        (default: the level's; keys 1-7 toggle them)
  --overlay             start with the reflection overlay shown (key O)
  --heights-view M      colour the water by its simulated height instead of shading it: grey
                        at rest, red above, blue below, full colour at M metres (key H: 0.05)
  --help                this text
)";
}

std::optional<WaterEffects> parse_effects(const std::string& list) {
  WaterEffects all;
  if (list == "all") return all;
  WaterEffects effects{false, false, false, false, false, false, false};
  if (list == "none") return effects;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    const auto named = std::find_if(kWaterEffectFlags.begin(), kWaterEffectFlags.end(),
                                    [&](const WaterEffectFlag& e) { return name == e.name; });
    if (named == kWaterEffectFlags.end()) return std::nullopt;
    effects.*named->flag = true;
    start = comma + 1;
  }
  return effects;
}

Result<ViewerOptions> parse_viewer_options(const std::vector<std::string>& args) {
  ViewerOptions options;
  bool sequence_every_given = false;
  auto fail = [](const std::string& option, const std::string& reason) {
    return Error{"", option, reason};
  };
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    auto value = [&]() -> std::optional<std::string> {
      if (k + 1 >= args.size()) return std::nullopt;
      return args[++k];
    };
    if (arg == "--help" || arg == "-h") {
      options.show_help = true;
    } else if (arg == "--headless") {
      options.headless = true;
    } else if (arg == "--size") {
      auto v = value();
      if (!v) return fail(arg, "needs a value like 1280x720");
      auto size = parse_pixel_size(*v);
      if (!size) {
        return fail(arg, "expected WxH like 1280x720, each side between 16 and 8192 pixels, got '" +
                             *v + "'");
      }
      options.width = size->width;
      options.height = size->height;
    } else if (arg == "--camera") {
      auto v = value();
      if (!v || v->empty()) return fail(arg, "needs a camera path name");
      options.camera = *v;
    } else if (arg == "--frames" || arg == "--sequence-every") {
      auto v = value();
      auto n = v ? parse_number<int>(*v) : std::nullopt;
      if (!n || *n < 1) return fail(arg, "needs a whole number of frames, at least 1");
      if (arg == "--frames") {
        options.frames = *n;
      } else {
        options.sequence_every = *n;
        sequence_every_given = true;
      }
    } else if (arg == "--dt") {
      auto v = value();
      auto dt = v ? parse_number<double>(*v) : std::nullopt;
      if (!dt || !std::isfinite(*dt) || *dt <= 0.0 || *dt > 1.0) {
        return fail(arg, "needs a time step in seconds, in (0, 1]");
      }
      options.dt_s = *dt;
    } else if (arg == "--screenshot") {
      auto v = value();
      if (!v || v->size() < 5 || !v->ends_with(".png")) return fail(arg, "needs a FILE.png path");
      options.screenshot_png = *v;
    } else if (arg == "--sequence") {
      auto v = value();
      if (!v || v->empty()) return fail(arg, "needs a folder for the frames");
      options.sequence_dir = *v;
    } else if (arg == "--drop") {
      auto v = value();
      const size_t comma = v ? v->find(',') : std::string::npos;
      auto x = comma == std::string::npos ? std::nullopt : parse_number<float>(v->substr(0, comma));
      auto z =
          comma == std::string::npos ? std::nullopt : parse_number<float>(v->substr(comma + 1));
      if (!x || !z || !std::isfinite(*x) || !std::isfinite(*z)) {
        return fail(arg, "needs a world point X,Z in metres, like 120,88");
      }
      options.drops.push_back({*x, *z});
    } else if (arg == "--exposure") {
      auto v = value();
      auto e = v ? parse_number<float>(*v) : std::nullopt;
      if (!e || *e < 0.01f || *e > 100.0f) return fail(arg, "needs an exposure in [0.01, 100]");
      options.exposure = *e;
    } else if (arg == "--water-sim") {
      auto v = value();
      if (!v || (*v != "cpu" && *v != "gpu")) return fail(arg, "must be cpu or gpu");
      options.gpu_water = *v == "gpu";
    } else if (arg == "--check-asset") {
      auto v = value();
      if (!v || v->empty()) return fail(arg, "needs a .gltf or .glb FILE");
      options.check_asset_path = *v;
    } else if (arg == "--policy") {
      auto v = value();
      options.schedule.policy = v ? schedule_policy_named(*v) : std::nullopt;
      if (!options.schedule.policy)
        return fail(arg, "must be graded, every-frame, round-robin or nearest");
    } else if (arg == "--captures") {
      auto v = value();
      auto n = v ? parse_number<int>(*v) : std::nullopt;
      if (!n || *n < 0 || *n > 64) return fail(arg, "needs a capture count in [0, 64]");
      options.schedule.captures_per_frame = *n;
    } else if (arg == "--budget-ms") {
      auto v = value();
      auto ms = v ? parse_number<double>(*v) : std::nullopt;
      if (!ms || !std::isfinite(*ms) || *ms < 0.0)
        return fail(arg, "needs milliseconds of at least 0");
      options.schedule.budget_ms = *ms;
    } else if (arg == "--no-interp") {
      options.schedule.no_interp = true;
    } else if (arg == "--trace") {
      auto v = value();
      if (!v || v->empty()) return fail(arg, "needs a FILE.jsonl path");
      options.trace_jsonl = *v;
    } else if (arg == "--effects") {
      auto v = value();
      auto effects = v ? parse_effects(*v) : std::nullopt;
      if (!effects) {
        return fail(arg,
                    "needs all, none, or a comma list of reflection, refraction, fresnel, "
                    "fog, specular, detail_normals, displacement");
      }
      options.effects = *effects;
    } else if (arg == "--overlay") {
      options.overlay = true;
    } else if (arg == "--heights-view") {
      auto v = value();
      auto m = v ? parse_number<float>(*v) : std::nullopt;
      if (!m || !std::isfinite(*m) || *m <= 0.0f || *m > 10.0f)
        return fail(arg, "needs metres at full colour, in (0, 10]");
      options.heights_view_m = *m;
    } else if (arg.starts_with("-")) {
      return fail(arg, "unknown option (see --help)");
    } else if (options.level_path.empty()) {
      options.level_path = arg;
    } else {
      return fail(arg, "only one LEVEL may be given");
    }
  }
  if (sequence_every_given && !options.sequence_dir) {
    return fail("--sequence-every", "needs --sequence DIR to say where the frames go");
  }
  if (!options.show_help && !options.check_asset_path && options.level_path.empty()) {
    return fail("LEVEL", "missing: give a level folder or its level.json (see --help)");
  }
  return options;
}

}  // namespace tarn::viewer
