#include "schedule/schedule_options.h"

#include "core/parse_number.h"

namespace tarn::schedule {

std::string schedule_usage() {
  return R"(usage: tarn-schedule LEVEL --camera NAME --frames N [options] --trace FILE.jsonl
Runs the reflection scheduler alone along a camera path, with no GPU (capture cost from the
documented model in docs/reflections.md), and writes one JSON line per frame.
  --camera NAME      the level's camera path to follow
  --frames N         frames to plan
  --dt S             seconds per frame (default 1/60)
  --captures K       captures per frame (default: the level's schedule)
  --budget-ms X      predicted capture milliseconds per frame, 0 = none (default: the level's)
  --policy P         graded, every-frame, round-robin or nearest (default: the level's)
  --no-interp        newest capture only, no blending (w = 1)
  --size WxH         the view planned for (default 1280x720)
  --trace FILE.jsonl where the trace goes
)";
}

Result<ScheduleToolOptions> parse_schedule_options(const std::vector<std::string>& args) {
  ScheduleToolOptions o;
  auto fail = [](const std::string& option, const std::string& reason) {
    return Error{"", option, reason};
  };
  for (size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    const bool has_value = k + 1 < args.size();
    auto value = [&]() -> std::string { return has_value ? args[++k] : std::string(); };
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--camera") {
      o.camera = value();
      if (o.camera.empty()) return fail(arg, "needs a camera path name");
    } else if (arg == "--frames") {
      auto v = has_value ? parse_number<int>(value()) : std::nullopt;
      if (!v || *v < 1 || *v > 10'000'000) return fail(arg, "needs a frame count of at least 1");
      o.frames = *v;
    } else if (arg == "--dt") {
      auto v = has_value ? parse_number<double>(value()) : std::nullopt;
      if (!v || *v <= 0.0 || *v > 10.0) return fail(arg, "needs seconds per frame in (0, 10]");
      o.dt_s = *v;
    } else if (arg == "--captures") {
      auto v = has_value ? parse_number<int>(value()) : std::nullopt;
      if (!v || *v < 0 || *v > 64) return fail(arg, "needs a capture count in [0, 64]");
      o.schedule.captures_per_frame = *v;
    } else if (arg == "--budget-ms") {
      auto v = has_value ? parse_number<double>(value()) : std::nullopt;
      if (!v || *v < 0.0) return fail(arg, "needs milliseconds of at least 0");
      o.schedule.budget_ms = *v;
    } else if (arg == "--policy") {
      o.schedule.policy = schedule_policy_named(value());
      if (!o.schedule.policy)
        return fail(arg, "must be graded, every-frame, round-robin or nearest");
    } else if (arg == "--no-interp") {
      o.schedule.no_interp = true;
    } else if (arg == "--size") {
      auto size = parse_pixel_size(value());
      if (!size) return fail(arg, "expected WxH like 1280x720, each side in [16, 8192]");
      o.width = size->width;
      o.height = size->height;
    } else if (arg == "--trace") {
      o.trace_file = value();
      if (o.trace_file.empty()) return fail(arg, "needs a FILE.jsonl path");
    } else if (arg.starts_with("-")) {
      return fail(arg, "unknown option (see --help)");
    } else if (o.level_path.empty()) {
      o.level_path = arg;
    } else {
      return fail(arg, "only one LEVEL may be given");
    }
  }
  if (o.help) return o;
  if (o.level_path.empty()) return fail("LEVEL", "missing: give a level folder or its level.json");
  if (o.camera.empty()) return fail("--camera", "missing: the camera path to follow");
  if (o.frames == 0) return fail("--frames", "missing: how many frames to plan");
  if (o.trace_file.empty()) return fail("--trace", "missing: the FILE.jsonl to write");
  return o;
}

}  // namespace tarn::schedule
