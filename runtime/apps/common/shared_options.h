#pragma once
// Options that several tools share, declared once: the reflection schedule overrides (viewer,
// tarn-schedule) and the camera path (viewer, tarn-schedule, tarn-bench reflections), with the
// one "no camera path of that name" refusal.

#include <optional>
#include <string>

#include "common/command_line.h"
#include "level/level.h"
#include "level/level_schema.h"
#include "reflect/reflection_scheduler.h"

namespace tarn::apps {

// Reflection captures per frame a command line may ask for (the level format's own limit of
// schedule.captures_per_frame, docs/level-format.md).
inline constexpr NumberRange kCapturesPerFrameRange{double{schema::kMinCapturesPerFrame},
                                                    double{schema::kMaxCapturesPerFrame}};

// --policy P, --captures K, --budget-ms X, --no-interp: each overrides the level's schedule
// setting of that name. The policy names come from kSchedulePolicies.
void add_schedule_options(CLI::App& app, reflect::ScheduleOverrides& schedule);

// --tuning KEY=VALUE (repeatable): sets one constant of the reflection scheduler's model
// (reflect::SchedulerTuning) by its field name, e.g. --tuning blend_parallax_px=0.5. Each key's
// range is checked; an unknown key, a value out of range or a key given twice is refused.
// occlusion_lag_frames is not a key: it is how late the caller's counts arrive, not a choice.
void add_tuning_option(CLI::App& app, reflect::SchedulerTuning& tuning);

// --camera NAME: one of the level's camera paths (checked by find_camera_path once it is loaded).
void add_camera_option(CLI::App& app, std::optional<std::string>& camera, const std::string& help);

// The level's camera path `name`, or the refusal every tool gives:
// `<level.json>: --camera NAME: no camera path of that name (the level has: a, b)`.
Result<const CameraPath*> find_camera_path(const Level& level, const std::string& level_path,
                                           const std::string& name);

}  // namespace tarn::apps
