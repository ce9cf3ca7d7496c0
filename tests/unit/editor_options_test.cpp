// tarn-editor's command line: the options the README documents, and refusals that name the option.

#include <gtest/gtest.h>

#include "ui/editor_options.h"

namespace tarn::editor {
namespace {

Result<EditorOptions> parse(std::vector<std::string> args) {
  auto line = apps::parse_command_line(kEditorCommandLine, args);
  if (!line) return line.error();
  EXPECT_FALSE(line->help);
  return line->options;
}

TEST(EditorOptions, NoArgumentsOpenNothingAt1280x720) {
  auto options = parse({});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_TRUE(options->level_path.empty());
  EXPECT_EQ(options->width, 1280);
  EXPECT_EQ(options->height, 720);
  EXPECT_DOUBLE_EQ(options->autosave_interval_s, 120.0);
}

TEST(EditorOptions, LevelAndEveryOption) {
  auto options = parse({"levels/twin-lakes", "--size", "960x540", "--autosave", "30"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->level_path, "levels/twin-lakes");
  EXPECT_EQ(options->width, 960);
  EXPECT_EQ(options->height, 540);
  EXPECT_DOUBLE_EQ(options->autosave_interval_s, 30.0);
}

TEST(EditorOptions, OptionsMayComeBeforeTheLevel) {
  auto options = parse({"--size", "640x480", "lvl/level.json"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_EQ(options->level_path, "lvl/level.json");
  EXPECT_EQ(options->width, 640);
}

TEST(EditorOptions, AutosaveZeroTurnsItOff) {
  auto options = parse({"--autosave", "0"});
  ASSERT_TRUE(options.ok()) << options.error().message();
  EXPECT_DOUBLE_EQ(options->autosave_interval_s, 0.0);
}

TEST(EditorOptions, Help) {
  auto line = apps::parse_command_line(kEditorCommandLine, {"--help"});
  ASSERT_TRUE(line.ok()) << line.error().message();
  EXPECT_TRUE(line->help);
  EXPECT_NE(apps::help_text(kEditorCommandLine).find("--size WxH"), std::string::npos);
}

// Each refusal names the option it is about.
TEST(EditorOptions, BadInputIsRefusedNamingTheOption) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--size"}, "--size"},
      {{"--size", "1280"}, "--size"},
      {{"--size", "10x10"}, "--size"},
      {{"--size", "1280x720x3"}, "--size"},
      {{"--autosave"}, "--autosave"},
      {{"--autosave", "-5"}, "--autosave"},
      {{"--autosave", "0.5"}, "--autosave"},
      {{"--autosave", "nan"}, "--autosave"},
      {{"--autosave", "2m"}, "--autosave"},
      {{"--frobnicate"}, "--frobnicate"},
      {{"a", "b"}, "b"},
  };
  for (const auto& [args, option] : cases) {
    auto options = parse(args);
    ASSERT_FALSE(options.ok()) << "accepted: " << args.front();
    EXPECT_EQ(options.error().place, option);
    EXPECT_FALSE(options.error().reason.empty());
  }
}

}  // namespace
}  // namespace tarn::editor
