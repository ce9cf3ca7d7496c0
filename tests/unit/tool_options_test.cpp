// The tools' shared command-line front-end (runtime/apps/common): what every tool's options get
// from one declaration (refusals that name the option, ranges, repeats, --help), run_tool's one
// `error:` line and exit codes, and the options the tools share.

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <regex>
#include <stdexcept>

#include "common/shared_options.h"
#include "schedule/schedule_options.h"
#include "simtool/sim_options.h"
#include "viewer/viewer_options.h"

namespace tarn::apps {
namespace {

// A small tool with one option of each kind.
struct DemoOptions {
  std::string level;
  int count = 1;
  std::optional<double> dt_s;
  bool fast = false;
  std::vector<std::string> tags;
  reflect::ScheduleOverrides schedule;
  reflect::SchedulerTuning tuning;
};

void declare_demo(CLI::App& app, DemoOptions& o) {
  add_positional(app, "LEVEL", o.level, "a level");
  add_number(app, "--count", "N", o.count, NumberRange{1.0, 10.0}, "a whole number of things",
             "how many");
  add_number(app, "--dt", "S", o.dt_s, kTimeStepRangeS, "a time step in seconds", "step");
  add_flag(app, "--fast", o.fast, "go fast");
  add_value(
      app, "--tag", "T", "a tag (repeatable)",
      [&o](const std::string& text) {
        o.tags.push_back(text);
        return std::string();
      },
      Repeats::kYes);
  add_schedule_options(app, o.schedule);
  add_tuning_option(app, o.tuning);
}

Status check_demo(const DemoOptions& o, const OptionGiven&) {
  if (o.level.empty()) return Error{"", "LEVEL", "missing"};
  return Ok{};
}

const ToolInterface<DemoOptions> kDemo{
    .usage = "demo LEVEL [options]",
    .about = "A demo.",
    .declare = declare_demo,
    .check = check_demo,
};

Result<CommandLine<DemoOptions>> parse(std::vector<std::string> args) {
  return parse_command_line(kDemo, args);
}

void expect_refused(std::vector<std::string> args, const std::string& place,
                    const std::string& reason) {
  auto line = parse(args);
  ASSERT_FALSE(line.ok()) << "accepted: " << ::testing::PrintToString(args);
  EXPECT_EQ(line.error().place, place);
  EXPECT_EQ(line.error().reason, reason);
}

TEST(ToolOptions, ParsesEveryKindOfOption) {
  auto line =
      parse({"--count", "3", "lvl", "--dt", "0.5", "--fast", "--tag", "a", "--tag", "b", "--policy",
             "nearest", "--captures", "0", "--budget-ms", "1.5", "--no-interp"});
  ASSERT_TRUE(line.ok()) << line.error().message();
  EXPECT_FALSE(line->help);
  EXPECT_EQ(line->options.level, "lvl");
  EXPECT_EQ(line->options.count, 3);
  EXPECT_EQ(line->options.dt_s, 0.5);
  EXPECT_TRUE(line->options.fast);
  EXPECT_EQ(line->options.tags, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(line->options.schedule.policy, SchedulePolicy::kNearest);
  EXPECT_EQ(line->options.schedule.captures_per_frame, 0);
  EXPECT_EQ(line->options.schedule.budget_ms, 1.5);
  EXPECT_TRUE(line->options.schedule.no_interp);
}

TEST(ToolOptions, UnknownOptionsAndExtraArgumentsAreNamed) {
  expect_refused({"lvl", "--turbo"}, "--turbo", "unknown option (see --help)");
  expect_refused({"--turbo", "lvl"}, "--turbo", "unknown option (see --help)");
  expect_refused({"lvl", "-x"}, "-x", "unknown option (see --help)");
  expect_refused({"lvl", "other"}, "other", "only one LEVEL may be given");
}

TEST(ToolOptions, BadNumbersAreRefusedWithTheirRange) {
  const std::string count = "needs a whole number of things, in [1, 10]";
  expect_refused({"lvl", "--count", "2.5"}, "--count", count);
  expect_refused({"lvl", "--count", "three"}, "--count", count);
  expect_refused({"lvl", "--count", "3x"}, "--count", count);
  expect_refused({"lvl", "--count", ""}, "--count", count);
  expect_refused({"lvl", "--dt", "nan"}, "--dt", "needs a time step in seconds, in (0, 1]");
  expect_refused({"lvl", "--dt", "inf"}, "--dt", "needs a time step in seconds, in (0, 1]");
}

TEST(ToolOptions, OutOfRangeIsRefusedAndTheBoundsAreKept) {
  const std::string count = "needs a whole number of things, in [1, 10]";
  expect_refused({"lvl", "--count", "0"}, "--count", count);
  expect_refused({"lvl", "--count", "11"}, "--count", count);
  expect_refused({"lvl", "--count", "-1"}, "--count", count);
  expect_refused({"lvl", "--dt", "0"}, "--dt", "needs a time step in seconds, in (0, 1]");
  expect_refused({"lvl", "--dt", "1.000001"}, "--dt", "needs a time step in seconds, in (0, 1]");
  expect_refused({"lvl", "--captures", "65"}, "--captures", "needs a capture count, in [0, 64]");
  expect_refused({"lvl", "--budget-ms", "-0.5"}, "--budget-ms", "needs milliseconds, at least 0");
  auto bounds = parse({"lvl", "--count", "10", "--dt", "1", "--captures", "64"});
  ASSERT_TRUE(bounds.ok()) << bounds.error().message();
  EXPECT_EQ(bounds->options.count, 10);
  EXPECT_EQ(bounds->options.dt_s, 1.0);
  EXPECT_TRUE(parse({"lvl", "--count", "1", "--dt", "1e-6"}).ok());
}

TEST(ToolOptions, AnOptionGivenTwiceIsRefusedUnlessRepeatable) {
  expect_refused({"lvl", "--count", "2", "--count", "3"}, "--count", "given more than once");
  expect_refused({"lvl", "--policy", "graded", "--policy", "nearest"}, "--policy",
                 "given more than once");
  auto tags = parse({"lvl", "--tag", "a", "--tag", "a"});
  ASSERT_TRUE(tags.ok()) << tags.error().message();
  EXPECT_EQ(tags->options.tags.size(), 2u);
}

TEST(ToolOptions, AMissingValueIsNamed) {
  expect_refused({"lvl", "--count"}, "--count", "needs a value N");
  // As before CLI11, an option's value is the next argument, whatever it looks like.
  expect_refused({"lvl", "--count", "--fast"}, "--count",
                 "needs a whole number of things, in [1, 10]");
}

TEST(ToolOptions, TuningSetsSchedulerConstantsByName) {
  auto line = parse({"lvl", "--tuning", "blend_parallax_px=0.5", "--tuning", "blend_start_w=1",
                     "--tuning", "coplanar_angle_deg=2.5"});
  ASSERT_TRUE(line.ok()) << line.error().message();
  const reflect::SchedulerTuning& tuning = line->options.tuning;
  EXPECT_EQ(tuning.blend_parallax_px, 0.5);
  EXPECT_EQ(tuning.blend_start_w, 1.0);
  EXPECT_EQ(tuning.coplanar_angle_deg, 2.5f);
  EXPECT_EQ(tuning.distance_scale_m, reflect::SchedulerTuning{}.distance_scale_m);  // untouched
}

TEST(ToolOptions, TuningRefusesUnknownKeysValuesOutOfRangeAndRepeats) {
  expect_refused({"lvl", "--tuning", "blend_parallax_px"}, "--tuning", "needs KEY=VALUE");
  expect_refused({"lvl", "--tuning", "blend_start_w=1.5"}, "--tuning",
                 "blend_start_w needs a number, in [0, 1]");
  expect_refused({"lvl", "--tuning", "distance_scale_m=nan"}, "--tuning",
                 "distance_scale_m needs a number, above 0");
  expect_refused({"lvl", "--tuning", "blend_parallax_px=1", "--tuning", "blend_parallax_px=2"},
                 "--tuning", "blend_parallax_px is given twice");
  auto unknown = parse({"lvl", "--tuning", "occlusion_lag_frames=3"});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().place, "--tuning");
  EXPECT_NE(unknown.error().reason.find("no tuning key occlusion_lag_frames (the keys: "),
            std::string::npos)
      << unknown.error().reason;
  EXPECT_NE(unknown.error().reason.find("blend_parallax_px"), std::string::npos);
}

TEST(ToolOptions, PolicyNamesComeFromTheSchedulePolicies) {
  std::vector<std::string> names;
  for (SchedulePolicy policy : kSchedulePolicies)
    names.emplace_back(to_string(policy));
  expect_refused({"lvl", "--policy", "best"}, "--policy", "must be " + one_of(names));
  for (SchedulePolicy policy : kSchedulePolicies) {
    auto line = parse({"lvl", "--policy", to_string(policy)});
    ASSERT_TRUE(line.ok()) << line.error().message();
    EXPECT_EQ(line->options.schedule.policy, policy);
  }
  EXPECT_NE(help_text(kDemo).find(one_of(names)), std::string::npos);
}

TEST(ToolOptions, HelpSkipsTheChecksAndListsEveryOptionWithItsRange) {
  for (const char* flag : {"--help", "-h"}) {
    auto line = parse({flag});  // no LEVEL: the check does not run
    ASSERT_TRUE(line.ok()) << line.error().message();
    EXPECT_TRUE(line->help);
  }
  const std::string help = help_text(kDemo);
  EXPECT_EQ(help.rfind("usage: demo LEVEL [options]\nA demo.\n", 0), 0u) << help;
  for (const char* part :
       {"--count N", "how many; in [1, 10]", "--dt S", "step; in (0, 1]", "--fast", "--tag T",
        "--policy P", "--captures K", "--no-interp", "LEVEL", "--help"}) {
    EXPECT_NE(help.find(part), std::string::npos) << part << " not in:\n" << help;
  }
}

// run_tool: what reaches stdout and stderr, and the exit code.
struct Outcome {
  int exit_code;
  std::string out, err;
  bool ran;
};

template <typename Run>
Outcome run_demo(std::vector<std::string> args, Run run) {
  bool ran = false;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int exit_code = run_tool(kDemo, args, [&](const DemoOptions& o) {
    ran = true;
    return run(o);
  });
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  return {exit_code, out, err, ran};
}

TEST(ToolOptions, AnUnknownCameraIsQuotedNotEchoedRaw) {
  Level level;
  level.cameras["walk"] = CameraPath{};
  const auto found = find_camera_path(level, "lvl", "walk\x1b[31mred\nnext");
  ASSERT_FALSE(found);
  const std::string message = found.error().message();
  EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find("\\u001b[31mred\\nnext"), std::string::npos) << message;
}

TEST(ToolOptions, RunToolPrintsHelpToStdoutWithExitCode0) {
  const Outcome help = run_demo({"--help"}, [](const DemoOptions&) { return 3; });
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_FALSE(help.ran);
  EXPECT_EQ(help.out, help_text(kDemo));
  EXPECT_EQ(help.err, "");
}

TEST(ToolOptions, RunToolPrintsTheVersionToStdoutWithExitCode0) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--version"}, {"lvl", "--count", "3", "--version"}}) {
    const Outcome version = run_demo(args, [](const DemoOptions&) { return 3; });
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_FALSE(version.ran);
    // The number itself is the CMake project's, which tests/cli/version_cli.sh checks.
    EXPECT_EQ(version.out, version_text(kDemo.usage));
    EXPECT_TRUE(
        std::regex_match(version.out, std::regex("demo \\(tarn\\) [0-9]+\\.[0-9]+\\.[0-9]+\n")))
        << version.out;
    EXPECT_EQ(version.err, "");
  }
  EXPECT_NE(help_text(kDemo).find("--version"), std::string::npos);
}

TEST(ToolOptions, RunToolRefusesWithOneErrorLineAndExitCode1) {
  const Outcome refused = run_demo({"lvl", "--count", "0"}, [](const DemoOptions&) { return 0; });
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_FALSE(refused.ran);
  EXPECT_EQ(refused.out, "");
  EXPECT_EQ(refused.err, "error: --count: needs a whole number of things, in [1, 10]\n");
}

TEST(ToolOptions, RunToolPassesTheExitCodeOrReportsTheReturnedError) {
  EXPECT_EQ(run_demo({"lvl"}, [](const DemoOptions& o) { return o.count + 4; }).exit_code, 5);
  const Outcome failed = run_demo({"lvl"}, [](const DemoOptions&) -> Status {
    return Error{"lvl/level.json", "water", "is dry"};
  });
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_EQ(failed.err, "error: lvl/level.json: water: is dry\n");
  EXPECT_EQ(run_demo({"lvl"}, [](const DemoOptions&) -> Status { return Ok{}; }).exit_code, 0);
}

TEST(ToolOptions, RunToolTurnsAThrownErrorIntoOneLine) {
  const Outcome thrown = run_demo({"lvl"}, [](const DemoOptions&) -> int {
    throw std::runtime_error("first line\nsecond line\n");
  });
  EXPECT_EQ(thrown.exit_code, 1);
  EXPECT_EQ(thrown.err, "error: first line; second line\n");
}

TEST(ToolOptions, CameraPathErrorListsTheLevelsPaths) {
  Level level;
  level.cameras["walk"] = CameraPath{};
  level.cameras["overview"] = CameraPath{};
  auto found = find_camera_path(level, "levels/x", "walk");
  ASSERT_TRUE(found.ok());
  EXPECT_EQ(*found, &level.cameras.at("walk"));
  auto missing = find_camera_path(level, "levels/x", "nowhere");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message(),
            "levels/x/level.json: --camera nowhere: no camera path of that name (the level has: "
            "overview, walk)");
  EXPECT_NE(find_camera_path(Level{}, "levels/x", "a").error().reason.find("(the level has: none)"),
            std::string::npos);
}

// One --dt range for every tool that takes a time step.
TEST(ToolOptions, EveryToolTakesTheOneTimeStepRange) {
  const std::string refusal_part = kTimeStepRangeS.text();
  // Each tool's refusal of `dt`, or an empty Error when it is accepted.
  auto viewer = [](std::string dt) {
    auto line = parse_command_line(viewer::kViewerCommandLine, {"lvl", "--dt", dt});
    return line ? Error{} : line.error();
  };
  auto schedule = [](std::string dt) {
    auto line =
        parse_command_line(schedule::kScheduleCommandLine,
                           {"lvl", "--camera", "c", "--frames", "1", "--trace", "t", "--dt", dt});
    return line ? Error{} : line.error();
  };
  auto sim = [](std::string dt) {
    auto line = parse_command_line(
        simtool::kSimCommandLine,
        {"--model", "wave", "--size", "8", "--steps", "1", "--out", "u.exr", "--dt", dt});
    return line ? Error{} : line.error();
  };
  for (const Error& accepted : {viewer("1"), schedule("1"), sim("1"), viewer("0.001")})
    EXPECT_EQ(accepted.message(), "");
  for (const Error& refused :
       {viewer("1.5"), schedule("1.5"), sim("1.5"), viewer("0"), schedule("0"), sim("0")}) {
    EXPECT_EQ(refused.place, "--dt");
    EXPECT_NE(refused.reason.find(refusal_part), std::string::npos) << refused.reason;
  }
}

}  // namespace
}  // namespace tarn::apps
