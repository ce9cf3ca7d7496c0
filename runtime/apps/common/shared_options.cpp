#include "common/shared_options.h"

#include "level/level_io.h"
#include "level/level_schema.h"

namespace tarn::apps {

void add_schedule_options(CLI::App& app, reflect::ScheduleOverrides& schedule) {
  std::vector<std::string> policies;
  for (SchedulePolicy policy : kSchedulePolicies)
    policies.emplace_back(to_string(policy));
  add_choice(
      app, "--policy", "P", policies,
      [&schedule](size_t index) { schedule.policy = kSchedulePolicies[index]; },
      "reflection schedule: " + one_of(policies) + "\n(default: the level's)");
  add_number(app, "--captures", "K", schedule.captures_per_frame, kCapturesPerFrameRange,
             "a capture count", "reflection captures per frame (default: the level's)");
  add_number(app, "--budget-ms", "X", schedule.budget_ms, NumberRange{.min = 0.0}, "milliseconds",
             "predicted capture milliseconds per frame, 0 = none\n(default: the level's)");
  add_flag(app, "--no-interp", schedule.no_interp,
           "show each surface's newest capture only, no blending (w = 1)");
  add_number(app, "--share-px", "PX", schedule.share_px,
             NumberRange{schema::kSharePxRange.min, schema::kSharePxRange.max}, "pixels",
             "near-level sharing: show a parallel plane's capture when off by at most\n"
             "PX pixels, 0 = never (default: the level's)");
}

void add_camera_option(CLI::App& app, std::optional<std::string>& camera, const std::string& help) {
  add_text(app, "--camera", "NAME", camera, "needs a camera path name", help);
}

Result<const CameraPath*> find_camera_path(const Level& level, const std::string& level_path,
                                           const std::string& name) {
  const auto path = level.cameras.find(name);
  if (path != level.cameras.end()) return &path->second;
  std::string names;
  for (const auto& [known, unused] : level.cameras)
    names += (names.empty() ? "" : ", ") + schema::printable(known);
  // The name as typed may hold a newline or an escape sequence: quoted, never echoed raw.
  return Error{
      level_json_path(level_path).string(), "--camera " + schema::printable(name),
      "no camera path of that name (the level has: " + (names.empty() ? "none" : names) + ")"};
}

}  // namespace tarn::apps
