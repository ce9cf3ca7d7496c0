// Level format version 2 (docs/level-format.md, "Versions" and "Flow map"): a level that uses no
// version-2 feature still saves as version 1, byte for byte; a flow map makes it version 2;
// a version-1 file that names a version-2 field is refused; the flow image is checked on load.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "level/level_io.h"
#include "level/level_schema.h"
#include "level_fixture.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::make_small_level;
using testing::read_text;
using testing::ScratchDir;
using testing::write_text;

// A flow map over the level's grid: still everywhere but a stream along +x at 1.5 m/s.
FlowMap stream_flow(const Level& level) {
  FlowMap flow;
  flow.width = level.water.mask.width;
  flow.height = level.water.mask.height;
  flow.velocity_m_s.assign(static_cast<size_t>(flow.width) * flow.height, glm::vec2(0.0f));
  for (int i = 0; i < flow.width; ++i)
    flow.velocity_m_s[static_cast<size_t>(flow.height / 2) * flow.width + i] = {1.5f, -0.25f};
  return flow;
}

// The value the stored encoding gives back for `v` (what a load returns after a save).
glm::vec2 quantised(glm::vec2 v, SampleFormat format) {
  return {schema::flow_from_stored(schema::flow_to_stored(v.x, format), format),
          schema::flow_from_stored(schema::flow_to_stored(v.y, format), format)};
}

FlowMap quantised(FlowMap flow) {
  for (glm::vec2& v : flow.velocity_m_s)
    v = quantised(v, flow.format);
  return flow;
}

int version_in(const fs::path& folder) {
  return json::parse(read_text(folder / "level.json"))["version"].get<int>();
}

TEST(LevelFormatVersion, RequiredVersionIsOneUntilAFlowMapIsUsed) {
  Level level = make_small_level();
  EXPECT_EQ(required_format_version(level), 1);
  level.water.flow = stream_flow(level);
  EXPECT_EQ(required_format_version(level), 2);
  EXPECT_LE(required_format_version(level), kLevelFormatVersion);
}

// Issue 16's render settings are version-2 features: each one away from its default makes
// the level need version 2 (and its save say so); a version-1 effect switched off does not.
TEST(LevelFormatVersion, IssueSixteenRenderSettingsNeedVersionTwo) {
  const Level plain = make_small_level();
  const std::vector<std::pair<std::string, std::function<void(RenderSettings&)>>> changes = {
      {"terrain_material", [](RenderSettings& r) { r.terrain_material.wet_band_m = 0.8; }},
      {"tone_balance_strength", [](RenderSettings& r) { r.tone_balance_strength = 0.9; }},
      {"foam_decay_per_s", [](RenderSettings& r) { r.foam_decay_per_s = 2.0; }},
      {"caustics_depth_m", [](RenderSettings& r) { r.caustics_depth_m = 1.0; }},
      {"effects.terrain_materials", [](RenderSettings& r) { r.effects.terrain_materials = false; }},
      {"effects.shoreline", [](RenderSettings& r) { r.effects.shoreline = false; }},
      {"effects.tone_balance", [](RenderSettings& r) { r.effects.tone_balance = false; }},
      {"effects.underwater", [](RenderSettings& r) { r.effects.underwater = false; }},
      {"effects.foam", [](RenderSettings& r) { r.effects.foam = false; }},
      {"effects.caustics", [](RenderSettings& r) { r.effects.caustics = false; }},
  };
  for (const auto& [what, change] : changes) {
    SCOPED_TRACE(what);
    Level level = plain;
    change(level.render);
    EXPECT_EQ(required_format_version(level), 2);
    ScratchDir out;
    ASSERT_TRUE(save_level(level, out.path(), FileTransaction::Backups::kNone).ok());
    EXPECT_EQ(version_in(out.path()), 2);
    auto loaded = load_level(out.path());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    EXPECT_EQ(loaded->level.render, level.render);
  }
  Level old_effect_off = plain;
  old_effect_off.render.effects.fog = false;
  old_effect_off.render.fresnel_exponent = 3.0;
  EXPECT_EQ(required_format_version(old_effect_off), 1);
}

// A version-1 render section as levels had it before issue 16 (the first seven effects only)
// saves back byte for byte: the newer effects are not added to a version-1 file.
TEST(LevelFormatVersion, VersionOneRenderSectionKeepsItsBytes) {
  ScratchDir folder;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, folder.path(), FileTransaction::Backups::kNone).ok());
  json j = json::parse(read_text(folder / "level.json"));
  ASSERT_EQ(j["version"], 1);
  nlohmann::ordered_json render = {{"effects",
                                    {{"reflection", true},
                                     {"refraction", true},
                                     {"fresnel", true},
                                     {"fog", false},
                                     {"specular", true},
                                     {"detail_normals", true},
                                     {"displacement", true}}},
                                   {"fresnel_exponent", 4.0},
                                   {"distortion", 0.04}};
  nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(read_text(folder / "level.json"));
  ordered["render"] = render;
  write_text(folder / "level.json", ordered.dump(2) + "\n");
  auto loaded = load_level(folder.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_FALSE(loaded->level.render.effects.fog);
  ScratchDir out;
  ASSERT_TRUE(save_level(loaded->level, out.path(), FileTransaction::Backups::kNone).ok());
  // The section written where the saver puts it (before the cameras), with exactly its keys,
  // their order and values; the file stays version 1.
  const auto saved = nlohmann::ordered_json::parse(read_text(out / "level.json"));
  EXPECT_EQ(saved["version"], 1);
  EXPECT_EQ(saved["render"].dump(2), render.dump(2));
}

// Every sample level and the golden levels: load, save into a fresh folder, and every file is
// byte for byte the one in the repository (they use no version-2 feature).
TEST(LevelFormatVersion, VersionOneLevelsSaveByteIdentical) {
  const fs::path source(TARN_SOURCE_DIR);
  std::vector<fs::path> levels;
  for (const fs::path& root : {source / "levels", source / "tests/golden/levels"})
    for (const auto& entry : fs::directory_iterator(root))
      // The version-1 ones: all but the stream golden level, which has a flow map.
      if (fs::exists(entry.path() / "level.json") && version_in(entry.path()) == 1)
        levels.push_back(entry.path());
  ASSERT_GE(levels.size(), 5u);
  for (const fs::path& folder : levels) {
    SCOPED_TRACE(folder.string());
    auto loaded = load_level(folder);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    ScratchDir out;
    ASSERT_TRUE(save_level(loaded->level, out.path(), FileTransaction::Backups::kNone).ok());
    const Level& level = loaded->level;
    for (const std::string& name :
         {std::string("level.json"), level.terrain.heightmap_file, level.water.mask_file}) {
      EXPECT_EQ(read_text(out / name), read_text(folder / name)) << name;
    }
    EXPECT_FALSE(fs::exists(out / "flow.png"));
  }
}

TEST(LevelFormatVersion, PaintingAFlowMakesTheSaveVersionTwo) {
  ScratchDir dir;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  EXPECT_EQ(version_in(dir.path()), 1);
  const std::string v1_json = read_text(dir / "level.json");
  EXPECT_EQ(v1_json.find("\"flow\""), std::string::npos);

  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok());
  loaded->level.water.flow = stream_flow(loaded->level);
  ASSERT_TRUE(save_level(loaded->level, dir.path()).ok());
  EXPECT_EQ(version_in(dir.path()), 2);
  const json saved = json::parse(read_text(dir / "level.json"));
  // Into a folder that holds a level the new image gets a content name, like the others.
  const std::string flow_name = saved["water"]["flow"].get<std::string>();
  EXPECT_TRUE(flow_name.starts_with("flow-")) << flow_name;
  EXPECT_TRUE(fs::exists(dir / flow_name));
  // The .bak of level.json is the version-1 file.
  EXPECT_EQ(read_text(dir / "level.json.bak"), v1_json);

  auto reloaded = load_level(dir.path());
  ASSERT_TRUE(reloaded.ok()) << reloaded.error().message();
  EXPECT_EQ(reloaded->level.water.flow, quantised(stream_flow(level)));

  // Taking the flow away again gives a version-1 file and sweeps the flow image.
  reloaded->level.water.flow = {};
  ASSERT_TRUE(save_level(reloaded->level, dir.path()).ok());
  EXPECT_EQ(version_in(dir.path()), 1);
  EXPECT_FALSE(fs::exists(dir / flow_name));
}

TEST(LevelFormatVersion, VersionTwoRoundTripsByteIdenticalIn16And8Bits) {
  for (const SampleFormat format : {SampleFormat::kUint16, SampleFormat::kUint8}) {
    SCOPED_TRACE(to_string(format));
    ScratchDir a, b;
    Level level = make_small_level();
    level.water.flow = stream_flow(level);
    level.water.flow.format = format;
    ASSERT_TRUE(save_level(level, a.path()).ok());
    auto first = load_level(a.path());
    ASSERT_TRUE(first.ok()) << first.error().message();
    EXPECT_EQ(first->level.water.flow, quantised(level.water.flow));
    EXPECT_EQ(first->level.water.flow.format, format);
    ASSERT_TRUE(save_level(first->level, b.path()).ok());
    auto second = load_level(b.path());
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->level, first->level);
    for (const char* name : {"level.json", "terrain.png", "water.png", "flow.png"})
      EXPECT_EQ(read_text(a / name), read_text(b / name)) << name;
    // Saving the same level again keeps the flow file and its name.
    ASSERT_TRUE(save_level(first->level, a.path()).ok());
    EXPECT_EQ(json::parse(read_text(a / "level.json"))["water"]["flow"], "flow.png");
  }
}

TEST(FlowEncoding, MiddleValueIsStillAndEndsAreTheRange) {
  for (const SampleFormat format : {SampleFormat::kUint16, SampleFormat::kUint8}) {
    const uint16_t top = format == SampleFormat::kUint8 ? 255 : 65535;
    const uint16_t middle = format == SampleFormat::kUint8 ? 128 : 32768;
    EXPECT_EQ(schema::flow_from_stored(middle, format), 0.0f);
    EXPECT_EQ(schema::flow_to_stored(0.0f, format), middle);
    EXPECT_FLOAT_EQ(schema::flow_from_stored(top, format), schema::kMaxFlowSpeedMPerS);
    EXPECT_FLOAT_EQ(schema::flow_from_stored(1, format), -schema::kMaxFlowSpeedMPerS);
    EXPECT_FLOAT_EQ(schema::flow_from_stored(0, format), -schema::kMaxFlowSpeedMPerS);
    EXPECT_EQ(schema::flow_to_stored(1e9f, format), top);
    EXPECT_EQ(schema::flow_to_stored(-1e9f, format), 1);
  }
}

class FlowRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    Level level = make_small_level();
    level.water.flow = stream_flow(level);
    ASSERT_TRUE(save_level(level, dir.path()).ok());
  }
  json read_json() const { return json::parse(read_text(dir / "level.json")); }
  void write_json(const json& j) const { write_text(dir / "level.json", j.dump(2)); }
  Error refused() const {
    auto loaded = load_level(dir.path());
    EXPECT_FALSE(loaded.ok());
    if (loaded.ok()) return {};
    EXPECT_EQ(loaded.error().message().find('\n'), std::string::npos);
    return loaded.error();
  }
  void write_flow_image(int w, int h, int channels, OIIO::TypeDesc type) const {
    std::vector<uint16_t> pixels(static_cast<size_t>(w) * h * channels, 32768);
    auto out = OIIO::ImageOutput::create("flow.png");
    ASSERT_TRUE(out->open((dir / "flow.png").string(), OIIO::ImageSpec(w, h, channels, type)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, pixels.data()));
    ASSERT_TRUE(out->close());
  }
  ScratchDir dir;
};

TEST_F(FlowRefusal, TheFixtureLoads) {
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_FALSE(loaded->level.water.flow.empty());
}

TEST_F(FlowRefusal, AVersionTwoKeyInAVersionOneFileIsRefusedByName) {
  json j = read_json();
  j["version"] = 1;
  write_json(j);
  const Error e = refused();
  EXPECT_EQ(e.place, "water.flow");
  EXPECT_NE(e.reason.find("version 2 field"), std::string::npos) << e.message();
  EXPECT_NE(e.reason.find("\"version\": 1"), std::string::npos) << e.message();
}

TEST_F(FlowRefusal, AMissingFlowImageIsRefused) {
  fs::remove(dir / "flow.png");
  const Error e = refused();
  EXPECT_TRUE(e.file.ends_with("flow.png")) << e.message();
  EXPECT_NE(e.reason.find("not found"), std::string::npos) << e.message();
}

TEST_F(FlowRefusal, AFlowImageOfTheWrongSizeIsRefused) {
  write_flow_image(5, 4, 2, OIIO::TypeDesc::UINT16);
  const Error e = refused();
  EXPECT_TRUE(e.file.ends_with("flow.png")) << e.message();
  EXPECT_EQ(e.place, "image size");
  EXPECT_NE(e.reason.find("does not match"), std::string::npos) << e.message();
}

TEST_F(FlowRefusal, AFlowImageOfTheWrongChannelCountIsRefused) {
  const Level level = make_small_level();
  write_flow_image(level.water.mask.width, level.water.mask.height, 3, OIIO::TypeDesc::UINT16);
  const Error e = refused();
  EXPECT_EQ(e.place, "pixel format");
  EXPECT_NE(e.reason.find("two-channel"), std::string::npos) << e.message();
}

TEST_F(FlowRefusal, AFlowPathOutsideTheFolderOrNamingAnotherImageIsRefused) {
  json j = read_json();
  j["water"]["flow"] = "../flow.png";
  write_json(j);
  EXPECT_EQ(refused().place, "water.flow");
  j["water"]["flow"] = j["water"]["mask"];
  write_json(j);
  EXPECT_NE(refused().reason.find("different file"), std::string::npos);
  j["water"]["flow"] = "flow.exr";
  write_json(j);
  EXPECT_NE(refused().reason.find(".png"), std::string::npos);
}

TEST(FlowValidation, OutOfRangeOrNanVelocityInMemoryIsRefusedAndNotSaved) {
  ScratchDir dir;
  Level level = make_small_level();
  level.water.flow = stream_flow(level);
  level.water.flow.velocity_m_s[3] = {11.0f, 0.0f};
  Status saved = save_level(level, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().place, "pixel (3, 0) x");
  level.water.flow.velocity_m_s[3] = {0.0f, std::nanf("")};
  saved = save_level(level, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().place, "pixel (3, 0) z");
  EXPECT_FALSE(fs::exists(dir / "level.json"));
  level.water.flow.velocity_m_s.pop_back();
  saved = save_level(level, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().place, "image size");
}

}  // namespace
}  // namespace tarn
