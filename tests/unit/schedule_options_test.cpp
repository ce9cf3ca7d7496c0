// tarn-schedule's command line, which checks outside the project rely on.

#include <gtest/gtest.h>

#include "schedule/schedule_options.h"

namespace tarn::schedule {
namespace {

Result<ScheduleToolOptions> parse(std::vector<std::string> args) {
  auto line = apps::parse_command_line(kScheduleCommandLine, args);
  if (!line) return line.error();
  EXPECT_FALSE(line->help);
  return line->options;
}

TEST(ScheduleOptions, EveryOption) {
  auto o = parse({"levels/terraces", "--camera", "walk", "--frames", "600", "--dt", "0.02",
                  "--captures", "3", "--budget-ms", "4.5", "--policy", "round-robin", "--no-interp",
                  "--size", "640x360", "--trace", "t.jsonl"});
  ASSERT_TRUE(o.ok()) << o.error().message();
  EXPECT_EQ(o->level_path, "levels/terraces");
  EXPECT_EQ(o->camera, "walk");
  EXPECT_EQ(o->frames, 600);
  EXPECT_DOUBLE_EQ(o->dt_s, 0.02);
  EXPECT_EQ(o->schedule.captures_per_frame, 3);
  EXPECT_DOUBLE_EQ(*o->schedule.budget_ms, 4.5);
  EXPECT_EQ(o->schedule.policy, SchedulePolicy::kRoundRobin);
  EXPECT_TRUE(o->schedule.no_interp);
  EXPECT_EQ(o->width, 640);
  EXPECT_EQ(o->height, 360);
  EXPECT_EQ(o->trace_file, "t.jsonl");
}

TEST(ScheduleOptions, LevelSettingsApplyUnlessOverridden) {
  auto o = parse({"lvl", "--camera", "c", "--frames", "1", "--trace", "t.jsonl"});
  ASSERT_TRUE(o.ok());
  EXPECT_FALSE(o->schedule.captures_per_frame.has_value());
  EXPECT_FALSE(o->schedule.budget_ms.has_value());
  EXPECT_FALSE(o->schedule.policy.has_value());
  EXPECT_FALSE(o->schedule.no_interp);
  EXPECT_DOUBLE_EQ(o->dt_s, 1.0 / 60.0);
}

TEST(ScheduleOptions, RefusesBadInput) {
  auto refused = [](std::vector<std::string> args, const std::string& place) {
    auto o = parse(args);
    ASSERT_FALSE(o.ok());
    EXPECT_EQ(o.error().place, place);
  };
  refused({"--camera", "c", "--frames", "1", "--trace", "t"}, "LEVEL");
  refused({"lvl", "--frames", "1", "--trace", "t"}, "--camera");
  refused({"lvl", "--camera", "c", "--trace", "t"}, "--frames");
  refused({"lvl", "--camera", "c", "--frames", "1"}, "--trace");
  refused({"lvl", "--camera", "c", "--frames", "0", "--trace", "t"}, "--frames");
  refused({"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--policy", "best"},
          "--policy");
  refused({"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--budget-ms", "-1"},
          "--budget-ms");
  refused({"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--captures", "65"},
          "--captures");
  refused({"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--dt", "nan"}, "--dt");
  refused({"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--warp"}, "--warp");
}

}  // namespace
}  // namespace tarn::schedule
