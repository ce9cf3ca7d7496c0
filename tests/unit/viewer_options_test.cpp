// tarn-viewer's command line: the options the README documents, and refusals that name the option.

#include <gtest/gtest.h>

#include "viewer/viewer_options.h"

namespace tarn::viewer {
namespace {

Result<ViewerOptions> parse(std::vector<std::string> args) {
  auto line = apps::parse_command_line(kViewerCommandLine, args);
  if (!line) return line.error();
  EXPECT_FALSE(line->help);
  return line->options;
}

TEST(ViewerOptions, DefaultsForAWindow) {
  auto options = parse({"levels/twin-lakes"});
  ASSERT_TRUE(options.ok());
  EXPECT_EQ(options->level_path, "levels/twin-lakes");
  EXPECT_FALSE(options->headless);
  EXPECT_EQ(options->width, 1280);
  EXPECT_EQ(options->height, 720);
  EXPECT_FALSE(options->frames.has_value());
  EXPECT_FALSE(options->camera.has_value());
}

TEST(ViewerOptions, EveryHeadlessOption) {
  auto options = parse({"--headless", "lvl/level.json", "--size", "320x180", "--camera", "flyby",
                        "--frames", "12", "--dt", "0.02", "--screenshot", "out/x.png"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_TRUE(options->headless);
  EXPECT_EQ(options->level_path, "lvl/level.json");
  EXPECT_EQ(options->width, 320);
  EXPECT_EQ(options->height, 180);
  EXPECT_EQ(options->camera, "flyby");
  EXPECT_EQ(options->frames, 12);
  EXPECT_DOUBLE_EQ(*options->dt_s, 0.02);
  EXPECT_EQ(options->screenshot_png, "out/x.png");
}

TEST(ViewerOptions, DropsAreRepeatable) {
  auto options = parse({"lvl", "--drop", "120,88.5", "--drop", "-3,4"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->drops, (std::vector<DropPoint>{{120.0f, 88.5f}, {-3.0f, 4.0f}}));
  EXPECT_FALSE(options->gpu_water);
  EXPECT_TRUE(parse({"lvl", "--water-sim", "gpu"})->gpu_water);
  EXPECT_FLOAT_EQ(parse({"lvl", "--exposure", "2.5"})->exposure, 2.5f);
}

TEST(ViewerOptions, HelpNeedsNoLevel) {
  auto line = apps::parse_command_line(kViewerCommandLine, {"--help"});
  ASSERT_TRUE(line.ok()) << line.error().message();
  EXPECT_TRUE(line->help);
}

TEST(ViewerOptions, CheckAssetNeedsNoLevel) {
  auto options = parse({"--check-asset", "props/boat.glb"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->check_asset_path, "props/boat.glb");
  EXPECT_FALSE(parse({"--check-asset"}).ok());
}

void expect_refused(std::vector<std::string> args, const std::string& place,
                    const std::string& reason_part) {
  auto options = parse(args);
  ASSERT_FALSE(options.ok());
  EXPECT_EQ(options.error().place, place);
  EXPECT_NE(options.error().reason.find(reason_part), std::string::npos) << options.error().reason;
}

TEST(ViewerOptions, RefusesBadValues) {
  expect_refused({}, "LEVEL", "missing");
  expect_refused({"a", "b"}, "b", "only one LEVEL");
  expect_refused({"a", "--size", "1280"}, "--size", "expected WxH");
  expect_refused({"a", "--size", "10x10"}, "--size", "between 16 and 8192");
  expect_refused({"a", "--size", "640x"}, "--size", "expected WxH");
  expect_refused({"a", "--size"}, "--size", "needs a value");
  expect_refused({"a", "--frames", "0"}, "--frames", "at least 1");
  expect_refused({"a", "--frames", "2.5"}, "--frames", "whole number");
  expect_refused({"a", "--dt", "nan"}, "--dt", "(0, 1]");
  expect_refused({"a", "--dt", "-0.1"}, "--dt", "(0, 1]");
  expect_refused({"a", "--screenshot", "x.jpg"}, "--screenshot", "FILE.png");
  expect_refused({"a", "--turbo"}, "--turbo", "unknown option");
  expect_refused({"a", "--drop", "12"}, "--drop", "X,Z");
  expect_refused({"a", "--water-sim", "tpu"}, "--water-sim", "cpu or gpu");
  expect_refused({"a", "--exposure", "0"}, "--exposure", "[0.01, 100]");
  expect_refused({"a", "--drop", "1,nan"}, "--drop", "X,Z");
}

TEST(ViewerOptions, ScheduleOverridesTraceAndEffects) {
  auto options =
      parse({"lvl", "--policy", "round-robin", "--captures", "3", "--budget-ms", "2.5",
             "--no-interp", "--trace", "out.jsonl", "--effects", "reflection,fog", "--overlay"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->schedule.policy, SchedulePolicy::kRoundRobin);
  EXPECT_EQ(options->schedule.captures_per_frame, 3);
  EXPECT_EQ(options->schedule.budget_ms, 2.5);
  EXPECT_TRUE(options->schedule.no_interp);
  EXPECT_EQ(options->trace_jsonl, "out.jsonl");
  ASSERT_TRUE(options->effects);
  EXPECT_TRUE(options->effects->reflection);
  EXPECT_TRUE(options->effects->fog);
  EXPECT_FALSE(options->effects->refraction);
  EXPECT_FALSE(options->effects->displacement);
  EXPECT_FALSE(options->effects->tone_balance);  // unlisted: off, the newest effects too
  EXPECT_FALSE(options->effects->underwater);
  EXPECT_TRUE(options->overlay);
  auto plain = parse({"lvl"});
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->schedule.policy);
  EXPECT_FALSE(plain->effects);
}

TEST(ViewerOptions, EffectListsAllNoneAndTypos) {
  EXPECT_EQ(parse_effects("all"), WaterEffects{});
  const auto none = parse_effects("none");
  ASSERT_TRUE(none);
  // Every flag, the ones added after the first seven included.
  for (const WaterEffectFlag& effect : kWaterEffectFlags)
    EXPECT_FALSE((*none).*effect.flag) << effect.name;
  // A list leaves out what it does not name (the golden cases name their effects).
  const auto listed = parse_effects("reflection,fog");
  ASSERT_TRUE(listed);
  EXPECT_FALSE(listed->terrain_materials);
  EXPECT_FALSE(listed->shoreline);
  EXPECT_TRUE(listed->fog);
  EXPECT_FALSE(parse_effects("reflection,bloom"));
  EXPECT_FALSE(parse_effects(""));
  EXPECT_FALSE(parse_effects("fog,"));
}

TEST(ViewerOptions, EffectListAllButSome) {
  // "all,-NAME": every effect on except the named ones, the newest included.
  const auto but_fog = parse_effects("all,-fog");
  ASSERT_TRUE(but_fog);
  WaterEffects expected;
  expected.fog = false;
  EXPECT_EQ(*but_fog, expected);
  const auto but_two = parse_effects("all,-caustics,-reflection");
  ASSERT_TRUE(but_two);
  expected = WaterEffects{};
  expected.caustics = false;
  expected.reflection = false;
  EXPECT_EQ(*but_two, expected);
  // After "all" only exclusions, each a known name.
  EXPECT_FALSE(parse_effects("all,fog"));
  EXPECT_FALSE(parse_effects("all,-bloom"));
  EXPECT_FALSE(parse_effects("all,-"));
  EXPECT_FALSE(parse_effects("all,"));
  EXPECT_FALSE(parse_effects("fog,-reflection"));
  EXPECT_FALSE(parse_effects("-fog"));
  expect_refused({"a", "--effects", "glow"}, "--effects", "comma list");
  expect_refused({"a", "--policy", "random"}, "--policy", "graded, every-frame");
  expect_refused({"a", "--captures", "65"}, "--captures", "[0, 64]");
  expect_refused({"a", "--budget-ms", "-1"}, "--budget-ms", "at least 0");
  expect_refused({"a", "--trace"}, "--trace", "FILE.jsonl");
}

TEST(ViewerOptions, HeightsViewTakesMetresAtFullColour) {
  const auto plain = parse({"lvl"});
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->heights_view_m.has_value());
  const auto given = parse({"lvl", "--heights-view", "0.02"});
  ASSERT_TRUE(given.ok()) << given.error().message();
  ASSERT_TRUE(given->heights_view_m.has_value());
  EXPECT_FLOAT_EQ(*given->heights_view_m, 0.02f);
  EXPECT_FALSE(parse({"lvl", "--heights-view"}).ok());
  EXPECT_FALSE(parse({"lvl", "--heights-view", "0"}).ok());
  EXPECT_FALSE(parse({"lvl", "--heights-view", "-1"}).ok());
  EXPECT_FALSE(parse({"lvl", "--heights-view", "nan"}).ok());
  EXPECT_FALSE(parse({"lvl", "--heights-view", "11"}).ok());
}

TEST(ViewerOptions, ReflectionLookupIsPlainUnlessMarchIsAsked) {
  EXPECT_FALSE(parse({"lvl"})->reflection_march);
  EXPECT_FALSE(parse({"lvl", "--reflection-lookup", "plain"})->reflection_march);
  EXPECT_TRUE(parse({"lvl", "--reflection-lookup", "march"})->reflection_march);
  expect_refused({"a", "--reflection-lookup", "trace"}, "--reflection-lookup", "plain or march");
}

TEST(ViewerOptions, WaterLodInPixelsZeroMeansAVertexPerCell) {
  const auto plain = parse({"lvl"});
  ASSERT_TRUE(plain.ok());
  EXPECT_DOUBLE_EQ(plain->water_lod_px, world::kDefaultWaterLodPx);
  const auto off = parse({"lvl", "--water-lod-px", "0"});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_DOUBLE_EQ(off->water_lod_px, 0.0);
  const auto coarse = parse({"lvl", "--water-lod-px", "8"});
  ASSERT_TRUE(coarse.ok()) << coarse.error().message();
  EXPECT_DOUBLE_EQ(coarse->water_lod_px, 8.0);
  EXPECT_FALSE(parse({"lvl", "--water-lod-px", "-1"}).ok());
  EXPECT_FALSE(parse({"lvl", "--water-lod-px", "nan"}).ok());
  EXPECT_FALSE(parse({"lvl", "--water-lod-px", "65"}).ok());
  EXPECT_FALSE(parse({"lvl", "--water-lod-px"}).ok());
}

TEST(ViewerOptions, TerrainErrorBoundInPixelsZeroMeansTheFullMesh) {
  const auto plain = parse({"lvl"});
  ASSERT_TRUE(plain.ok());
  EXPECT_DOUBLE_EQ(plain->terrain_error_px, kDefaultTerrainErrorPx);
  const auto off = parse({"lvl", "--terrain-error-px", "0"});
  ASSERT_TRUE(off.ok()) << off.error().message();
  EXPECT_DOUBLE_EQ(off->terrain_error_px, 0.0);
  const auto coarse = parse({"lvl", "--terrain-error-px", "4.5"});
  ASSERT_TRUE(coarse.ok()) << coarse.error().message();
  EXPECT_DOUBLE_EQ(coarse->terrain_error_px, 4.5);
  EXPECT_FALSE(parse({"lvl", "--terrain-error-px", "-1"}).ok());
  EXPECT_FALSE(parse({"lvl", "--terrain-error-px", "nan"}).ok());
  EXPECT_FALSE(parse({"lvl", "--terrain-error-px", "65"}).ok());
  EXPECT_FALSE(parse({"lvl", "--terrain-error-px"}).ok());
}

TEST(ViewerOptions, SequenceTakesAFolderAndAStride) {
  auto options = parse({"lvl", "--sequence", "frames", "--sequence-every", "5"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->sequence_dir, "frames");
  EXPECT_EQ(options->sequence_every, 5);
  const auto plain = parse({"lvl"});
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->sequence_every, 1);
  EXPECT_FALSE(plain->sequence_dir.has_value());
  EXPECT_FALSE(parse({"lvl", "--sequence"}).ok());
  EXPECT_FALSE(parse({"lvl", "--sequence", ""}).ok());
  EXPECT_FALSE(parse({"lvl", "--sequence-every", "0"}).ok());
  EXPECT_FALSE(parse({"lvl", "--sequence-every", "2.5"}).ok());
  // A stride with nowhere to write is a mistake, not a no-op.
  expect_refused({"lvl", "--sequence-every", "3"}, "--sequence-every", "needs --sequence");
  expect_refused({"lvl", "--sequence-every", "1"}, "--sequence-every", "needs --sequence");
}

}  // namespace
}  // namespace tarn::viewer
