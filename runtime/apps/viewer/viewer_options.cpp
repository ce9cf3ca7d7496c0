#include "viewer/viewer_options.h"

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
  --drop X,Z            drop a ripple at world point (X, Z) metres on frame 0 (repeatable)
  --water-sim cpu|gpu   where the wave-model water steps (default cpu: repeatable bit for bit)
  --exposure E          scales the HDR scene before tone mapping (default 1)
  --check-asset FILE    load one .gltf/.glb, print a summary line (triangles, bounds,
                        materials) and exit; no LEVEL needed
  --help                this text
)";
}

Result<ViewerOptions> parse_viewer_options(const std::vector<std::string>& args) {
  ViewerOptions options;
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
    } else if (arg == "--frames") {
      auto v = value();
      auto n = v ? parse_number<int>(*v) : std::nullopt;
      if (!n || *n < 1) return fail(arg, "needs a whole number of frames, at least 1");
      options.frames = *n;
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
    } else if (arg.starts_with("-")) {
      return fail(arg, "unknown option (see --help)");
    } else if (options.level_path.empty()) {
      options.level_path = arg;
    } else {
      return fail(arg, "only one LEVEL may be given");
    }
  }
  if (!options.show_help && !options.check_asset_path && options.level_path.empty()) {
    return fail("LEVEL", "missing: give a level folder or its level.json (see --help)");
  }
  return options;
}

}  // namespace tarn::viewer
