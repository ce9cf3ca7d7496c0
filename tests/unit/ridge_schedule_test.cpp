// Occlusion on the ridge level (levels/ridge), through tarn-schedule's traces with the CPU
// estimate: the ridge hides the northern ponds from the climb until the eye nears the crest.
// No capture goes to water that is fully hidden, and water that comes into view with nothing
// recent to show (no capture, or one older than blend_max_age_s) is captured within 2 frames
// (the urgency rule, runtime/reflect/reflection_scheduler.h), or shown from the capture of a
// near-level group (sharing, the same header).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "reflect/reflection_scheduler.h"
#include "schedule/schedule_run.h"

namespace tarn::schedule {
namespace {

namespace fs = std::filesystem;

constexpr double kDt_s = 0.05;
constexpr int kFrames = 720;  // the whole 36 s climb

// One frame of a trace: the groups captured, and per group the visible water pixels summed
// over its surfaces (null counts as 0: then visibility came from the bounds alone).
struct TraceFrame {
  double t_s = 0.0;
  std::set<int> captured;
  std::map<int, double> group_visible_px;
  std::map<int, int> group_source;  // the group whose capture it shows (near-level sharing)
};

std::vector<TraceFrame> plan_climb(bool occlusion) {
  const fs::path file = fs::temp_directory_path() / ("tarn-ridge-" + std::to_string(occlusion) +
                                                     "-" + std::to_string(::getpid()) + ".jsonl");
  ScheduleToolOptions o;
  o.level_path = TARN_SOURCE_DIR "/levels/ridge";
  o.camera = "climb";
  o.frames = kFrames;
  o.dt_s = kDt_s;
  o.trace_file = file.string();
  o.no_occlusion = !occlusion;
  EXPECT_EQ(run_schedule(o), 0);
  std::vector<TraceFrame> frames;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    TraceFrame frame;
    frame.t_s = j.at("t").get<double>();
    for (const auto& id : j.at("captured"))
      frame.captured.insert(id.get<int>());
    for (const auto& s : j.at("surfaces")) {
      const double px = s.at("visible_px").is_null() ? 0.0 : s.at("visible_px").get<double>();
      frame.group_visible_px[s.at("group").get<int>()] += px;
      frame.group_source[s.at("group").get<int>()] = s.at("source").get<int>();
    }
    frames.push_back(std::move(frame));
  }
  fs::remove(file);
  EXPECT_EQ(frames.size(), static_cast<size_t>(kFrames));
  return frames;
}

// Each trace is planned once per test run (a few seconds each under the sanitizers).
const std::vector<TraceFrame>& climb_trace(bool occlusion) {
  static const std::vector<TraceFrame> with = plan_climb(true), without = plan_climb(false);
  return occlusion ? with : without;
}

TEST(RidgeSchedule, HiddenWaterIsNeverCaptured) {
  const std::vector<TraceFrame>& seen = climb_trace(true);
  int hidden_group_frames = 0, hidden_captures = 0, captures = 0;
  for (const TraceFrame& frame : seen) {
    for (const auto& [group, px] : frame.group_visible_px) {
      if (px > 0.0) continue;
      ++hidden_group_frames;
      if (frame.captured.count(group)) ++hidden_captures;
    }
    captures += static_cast<int>(frame.captured.size());
  }
  EXPECT_GT(hidden_group_frames, kFrames);  // the ridge hides ponds for much of the climb
  EXPECT_GT(captures, 300);
  EXPECT_EQ(hidden_captures, 0);

  // By the bounds alone the hidden ponds do take captures: what the estimate saves.
  const std::vector<TraceFrame>& bounds = climb_trace(false);
  int wasted = 0;
  for (size_t f = 0; f < bounds.size(); ++f) {
    for (int group : bounds[f].captured) {
      if (!(seen[f].group_visible_px.at(group) > 0.0)) ++wasted;
    }
  }
  EXPECT_GT(wasted, 100);
}

TEST(RidgeSchedule, WaterComingIntoViewIsCapturedWithinTwoFrames) {
  const std::vector<TraceFrame>& frames = climb_trace(true);
  const double max_age_s = reflect::SchedulerTuning{}.blend_max_age_s;
  std::map<int, double> last_capture_s;  // by group
  int arrivals = 0;
  std::set<int> arrived_groups;
  for (size_t f = 1; f < frames.size(); ++f) {
    for (int group : frames[f - 1].captured)
      last_capture_s[group] = frames[f - 1].t_s;
    for (const auto& [group, px] : frames[f].group_visible_px) {
      const bool appears = px > 0.0 && !(frames[f - 1].group_visible_px.at(group) > 0.0);
      const auto last = last_capture_s.find(group);
      const bool stale = last == last_capture_s.end() || frames[f].t_s - last->second > max_age_s;
      if (!appears || !stale) continue;
      ++arrivals;
      arrived_groups.insert(group);
      // Captured itself, or shown from a near-level group's capture (a host has one).
      auto shown = [&](size_t k) {
        return frames[k].captured.count(group) || frames[k].group_source.at(group) != group;
      };
      const bool captured = shown(f) || (f + 1 < frames.size() && shown(f + 1));
      EXPECT_TRUE(captured) << "group " << group << " came into view at frame " << f << " (t "
                            << frames[f].t_s << " s) and was neither captured nor shown from "
                            << "a near-level group's capture by frame " << f + 1;
    }
  }
  // The northern ponds (ids 8..19) come into view as the eye nears the crest.
  int northern = 0;
  for (int group : arrived_groups)
    northern += group >= 8 ? 1 : 0;
  EXPECT_GE(northern, 6) << arrivals << " arrivals";
}

}  // namespace
}  // namespace tarn::schedule
