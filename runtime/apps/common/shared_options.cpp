#include "common/shared_options.h"

#include <memory>
#include <set>
#include <type_traits>

#include "core/parse_number.h"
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

namespace {

// One SchedulerTuning field that --tuning may set: its name as in the struct, its range.
struct TuningKey {
  const char* name;
  NumberRange range;
  void (*set)(reflect::SchedulerTuning& tuning, double value);
};

template <auto Field>
void set_field(reflect::SchedulerTuning& tuning, double value) {
  using Value = std::remove_reference_t<decltype(tuning.*Field)>;
  tuning.*Field = static_cast<Value>(value);
}

using reflect::SchedulerTuning;
constexpr NumberRange kPositive{.min = 0.0, .min_open = true};
constexpr NumberRange kNonNegative{.min = 0.0};
constexpr NumberRange kFraction{0.0, 1.0};
const TuningKey kTuningKeys[] = {
    {"coplanar_angle_deg", {0.0, 90.0}, set_field<&SchedulerTuning::coplanar_angle_deg>},
    {"coplanar_offset_m", kNonNegative, set_field<&SchedulerTuning::coplanar_offset_m>},
    {"distance_scale_m", kPositive, set_field<&SchedulerTuning::distance_scale_m>},
    {"staleness_scale_s", kPositive, set_field<&SchedulerTuning::staleness_scale_s>},
    {"motion_scale_m", kPositive, set_field<&SchedulerTuning::motion_scale_m>},
    {"motion_scale_rad", kPositive, set_field<&SchedulerTuning::motion_scale_rad>},
    {"min_grade", kNonNegative, set_field<&SchedulerTuning::min_grade>},
    {"min_area_factor", kFraction, set_field<&SchedulerTuning::min_area_factor>},
    {"unmeasured_capture_ms", kNonNegative, set_field<&SchedulerTuning::unmeasured_capture_ms>},
    {"default_capture_ms_per_megapixel", kNonNegative,
     set_field<&SchedulerTuning::default_capture_ms_per_megapixel>},
    {"cost_smoothing", {0.0, 1.0, true, false}, set_field<&SchedulerTuning::cost_smoothing>},
    {"blend_max_age_s", kNonNegative, set_field<&SchedulerTuning::blend_max_age_s>},
    {"default_frame_s", kTimeStepRangeS, set_field<&SchedulerTuning::default_frame_s>},
    {"blend_parallax_px", kNonNegative, set_field<&SchedulerTuning::blend_parallax_px>},
    {"blend_start_w", kFraction, set_field<&SchedulerTuning::blend_start_w>},
};

}  // namespace

void add_tuning_option(CLI::App& app, reflect::SchedulerTuning& tuning) {
  std::vector<std::string> names;
  for (const TuningKey& key : kTuningKeys)
    names.emplace_back(key.name);
  std::string keys;  // the --help list, a few to a line
  for (size_t k = 0; k < names.size(); ++k)
    keys += (k == 0 ? "" : k % 3 == 0 ? ",\n" : ", ") + names[k];
  // Shared by the option's calls: which keys this command line has set.
  auto given = std::make_shared<std::set<std::string>>();
  add_value(
      app, "--tuning", "KEY=VALUE",
      "a constant of the reflection scheduler (reflection_scheduler.h,\nSchedulerTuning; "
      "repeatable): " +
          keys,
      [&tuning, given, names](const std::string& text) {
        const size_t equals = text.find('=');
        if (equals == std::string::npos) return std::string("needs KEY=VALUE");
        const std::string name = text.substr(0, equals);
        for (const TuningKey& key : kTuningKeys) {
          if (name != key.name) continue;
          const auto value = parse_number<double>(text.substr(equals + 1));
          if (!value || !key.range.contains(*value))
            return name + " needs a number, " + key.range.text();
          if (!given->insert(name).second) return name + " is given twice";
          key.set(tuning, *value);
          return std::string();
        }
        return "no tuning key " + schema::printable(name) + " (the keys: " + one_of(names) + ")";
      },
      Repeats::kYes);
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
