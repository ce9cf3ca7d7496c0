// Level format v1: save/load round trips, byte-stable saves, backups, image formats and
// the failure paths of saving.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include "level/level_io.h"
#include "level_fixture.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;
using testing::make_small_level;
using testing::read_text;
using testing::ScratchDir;

TEST(LevelIo, SaveThenLoadGivesAnEqualLevel) {
  ScratchDir dir;
  const Level level = make_small_level();
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level, level);
  EXPECT_EQ(loaded->folder, dir.path());
}

TEST(LevelIo, LoadAcceptsTheFolderOrItsLevelJson) {
  ScratchDir dir;
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  auto from_folder = load_level(dir.path());
  auto from_json = load_level(dir / "level.json");
  ASSERT_TRUE(from_folder.ok());
  ASSERT_TRUE(from_json.ok()) << from_json.error().message();
  EXPECT_EQ(from_folder->level, from_json->level);
}

TEST(LevelIo, LoadSaveLoadRoundTripsAndSavingTwiceGivesIdenticalBytes) {
  ScratchDir a, b;
  ASSERT_TRUE(save_level(make_small_level(), a.path()).ok());
  auto first = load_level(a.path());
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(save_level(first->level, b.path()).ok());
  auto second = load_level(b.path());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first->level, second->level);
  for (const char* name : {"level.json", "terrain.png", "water.png"}) {
    EXPECT_EQ(read_text(a / name), read_text(b / name)) << name;
  }
  // Saving again over the same folder writes the very same bytes.
  const std::string json_before = read_text(a / "level.json");
  const std::string mask_before = read_text(a / "water.png");
  ASSERT_TRUE(save_level(first->level, a.path()).ok());
  EXPECT_EQ(read_text(a / "level.json"), json_before);
  EXPECT_EQ(read_text(a / "water.png"), mask_before);
}

TEST(LevelIo, RenderSettingsRoundTripAndDefaultsAreNotWritten) {
  ScratchDir plain, tuned;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, plain.path()).ok());
  EXPECT_EQ(read_text(plain / "level.json").find("\"render\""), std::string::npos);
  level.render.effects.fog = false;
  level.render.effects.detail_normals = false;
  level.render.fresnel_exponent = 3.5;
  ASSERT_TRUE(save_level(level, tuned.path()).ok());
  auto loaded = load_level(tuned.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.render, level.render);
  EXPECT_FALSE(loaded->level.render.effects.fog);
  EXPECT_TRUE(loaded->level.render.effects.reflection);
}

TEST(LevelIo, TerrainMaterialRoundTripsAndWritesOnlyWhatDiffers) {
  ScratchDir tuned;
  Level level = make_small_level();
  level.render.terrain_material.shore_color = {0.30, 0.22, 0.15};  // mud
  level.render.terrain_material.wet_band_m = 0.8;
  ASSERT_TRUE(save_level(level, tuned.path()).ok());
  const std::string text = read_text(tuned / "level.json");
  EXPECT_NE(text.find("\"shore_color\""), std::string::npos);
  EXPECT_NE(text.find("\"wet_band_m\""), std::string::npos);
  EXPECT_EQ(text.find("\"grass_color\""), std::string::npos);
  EXPECT_EQ(text.find("\"detail_scales_m\""), std::string::npos);
  auto loaded = load_level(tuned.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.render, level.render);
}

TEST(LevelIo, ToneBalanceStrengthRoundTripsAndIsWrittenOnlyWhenSet) {
  ScratchDir effects_only, balanced;
  Level level = make_small_level();
  level.render.effects.tone_balance = false;
  ASSERT_TRUE(save_level(level, effects_only.path()).ok());
  const auto effects_json = nlohmann::json::parse(read_text(effects_only / "level.json"));
  EXPECT_FALSE(effects_json["render"]["effects"]["tone_balance"]);
  EXPECT_FALSE(effects_json["render"].contains("tone_balance_strength"));
  level.render.tone_balance_strength = 0.8;
  ASSERT_TRUE(save_level(level, balanced.path()).ok());
  auto loaded = load_level(balanced.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.render, level.render);
  EXPECT_DOUBLE_EQ(loaded->level.render.tone_balance_strength, 0.8);
}

TEST(LevelIo, FoamAndCausticsSettingsAreWrittenOnlyWhenSet) {
  ScratchDir other, tuned;
  Level level = make_small_level();
  // A render section for another reason leaves the foam and caustics keys out at their defaults.
  level.render.fresnel_exponent = 3.5;
  ASSERT_TRUE(save_level(level, other.path()).ok());
  const auto other_json = nlohmann::json::parse(read_text(other / "level.json"));
  EXPECT_FALSE(other_json["render"].contains("foam_decay_per_s"));
  EXPECT_FALSE(other_json["render"].contains("caustics_depth_m"));
  level.render.effects.foam = false;
  level.render.foam_decay_per_s = 2.5;
  level.render.caustics_depth_m = 0.75;
  ASSERT_TRUE(save_level(level, tuned.path()).ok());
  auto loaded = load_level(tuned.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.render, level.render);
  EXPECT_FALSE(loaded->level.render.effects.foam);
  EXPECT_TRUE(loaded->level.render.effects.caustics);
}

TEST(LevelIo, SimulationSettingsRoundTripAndDefaultsAreNotWritten) {
  ScratchDir plain, budgeted;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, plain.path()).ok());
  EXPECT_EQ(read_text(plain / "level.json").find("\"simulation\""), std::string::npos);
  level.simulation.wake_distance_m = 250.0;
  level.simulation.max_cells_per_step = 40000;
  ASSERT_TRUE(save_level(level, budgeted.path()).ok());
  auto loaded = load_level(budgeted.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.simulation, level.simulation);
}

TEST(LevelIo, PropPathAndDensityRoundTripAndDefaultsAreNotWritten) {
  ScratchDir plain, boat;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, plain.path()).ok());
  const auto plain_json = nlohmann::json::parse(read_text(plain / "level.json"));
  EXPECT_FALSE(plain_json["props"][0].contains("path"));
  EXPECT_FALSE(plain_json["props"][0].contains("density"));
  Prop& p = level.props[0];
  p.floating = true;
  p.density_kg_m3 = 300.0;
  p.path.loop = true;
  p.path.keys = {{0.0, {3.0, 1.0, 4.0}}, {2.5, {5.0, 1.0, 4.0}}, {5.0, {3.0, 1.0, 4.0}}};
  ASSERT_TRUE(save_level(level, boat.path()).ok());
  auto loaded = load_level(boat.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.props, level.props);
}

TEST(LevelIo, SavedJsonKeepsDecimalValuesAsWritten) {
  Level level = make_small_level();
  level.water.surfaces[0].level_m = 42.1;
  const std::string text = level_to_json_text(level);
  EXPECT_NE(text.find("\"level_m\": 42.1,"), std::string::npos) << text;
}

TEST(LevelIo, SaveKeepsThePreviousVersionAsBackup) {
  ScratchDir dir;
  Level level = make_small_level();
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  const std::string old_json = read_text(dir / "level.json");
  level.name = "Renamed";
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  EXPECT_EQ(read_text(dir / "level.json.bak"), old_json);
  EXPECT_NE(read_text(dir / "level.json"), old_json);
  EXPECT_TRUE(fs::exists(dir / "water.png.bak"));
  EXPECT_TRUE(fs::exists(dir / "terrain.png.bak"));
}

TEST(LevelIo, SaveLeavesNoTemporaryFiles) {
  ScratchDir dir;
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

TEST(LevelIo, SaveIntoSubfoldersOfTheLevel) {
  ScratchDir dir;
  Level level = make_small_level();
  level.terrain.heightmap_file = "images/terrain.png";
  level.water.mask_file = "images/water.png";
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level, level);
}

TEST(LevelIo, FailedSaveWithAFileInTheWayOfAnImageFolderKeepsTheOldLevelIntact) {
  ScratchDir dir;
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  const std::string json_before = read_text(dir / "level.json");
  const std::string mask_before = read_text(dir / "water.png");
  Level changed = make_small_level();
  changed.name = "Changed";
  changed.water.mask.ids[0] = 1;
  changed.water.mask_file = "images/water.png";
  testing::write_text(dir / "images", "x");  // a file where the mask's folder should go
  Status saved = save_level(changed, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().message().find("images"), std::string::npos);
  EXPECT_EQ(read_text(dir / "level.json"), json_before);
  EXPECT_EQ(read_text(dir / "water.png"), mask_before);
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(loaded->level.name, "Small");
}

TEST(LevelIo, FailedSaveWithAFolderInTheWayOfAnImageWritesNothing) {
  // Into a folder without a level the images keep their names, so a folder can be in the way.
  ScratchDir dir;
  Level level = make_small_level();
  level.water.mask_file = "blocked.png";
  fs::create_directory(dir / "blocked.png");
  Status saved = save_level(level, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().message().find("blocked.png"), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 1);
}

TEST(LevelIo, JsonNestedDeeperThan64IsRefusedAtOnce) {
  // Found by fuzzing (tests/fuzz/corpus/level_json/deep-arrays-timeout.json): 30,000 nested
  // arrays took 37 s to refuse, the parser's places growing with the square of the depth.
  ScratchDir dir;
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  testing::write_text(dir / "level.json", std::string(30000, '[') + std::string(30000, ']'));
  const auto start = std::chrono::steady_clock::now();
  auto loaded = load_level(dir.path());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().reason.find("nests deeper than 64"), std::string::npos)
      << loaded.error().message();
  EXPECT_LT(seconds, 1.0);
  EXPECT_LT(loaded.error().message().size(), 200u);
}

TEST(LevelIo, ASyntaxErrorQuotesAShortExcerptOfALongToken) {
  // An unterminated string: nlohmann's "last read" is the whole rest of the file.
  ScratchDir dir;
  ASSERT_TRUE(save_level(make_small_level(), dir.path()).ok());
  // The token is '"', 58 a's, then an é whose two bytes straddle the 60-byte cut.
  const std::string long_token = std::string(58, 'a') + "\xc3\xa9" + std::string(200000, 'b');
  testing::write_text(dir / "level.json", "{\"version\": 1, \"name\": \"" + long_token);
  auto loaded = load_level(dir.path());
  ASSERT_FALSE(loaded.ok());
  const std::string message = loaded.error().message();
  EXPECT_LT(message.size(), 300u) << message.substr(0, 300);
  EXPECT_EQ(message.find('\n'), std::string::npos);
  EXPECT_NE(message.find("line 1, column"), std::string::npos) << message;
  EXPECT_NE(message.find("last read: '\"aaaa"), std::string::npos) << message;
  EXPECT_NE(message.find("more bytes not shown"), std::string::npos) << message;
  EXPECT_EQ(message.find('\xc3'), std::string::npos) << "half a UTF-8 character: " << message;
  // A short token is quoted whole, as nlohmann gives it.
  testing::write_text(dir / "level.json", "{\"version\": 1, \"name\": nope}");
  auto short_token = load_level(dir.path());
  ASSERT_FALSE(short_token.ok());
  EXPECT_NE(short_token.error().reason.find("last read: '\"name\": no'"), std::string::npos)
      << short_token.error().message();
  EXPECT_EQ(short_token.error().reason.find("not shown"), std::string::npos);
}

TEST(LevelIo, FailedSaveIntoAFileInsteadOfAFolderReportsIt) {
  ScratchDir dir;
  testing::write_text(dir / "not-a-folder", "x");
  Status saved = save_level(make_small_level(), dir / "not-a-folder");
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(read_text(dir / "not-a-folder"), "x");
}

TEST(LevelIo, SaveRefusesAnInvalidLevelAndWritesNothing) {
  ScratchDir dir;
  Level level = make_small_level();
  level.water.surfaces[0].level_m = std::numeric_limits<double>::quiet_NaN();
  Status saved = save_level(level, dir.path());
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().place, "water.surfaces[0].level_m");
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

// Heightmaps in any format OpenImageIO writes: each is read and saved back in its format.
class HeightmapFormat : public ::testing::TestWithParam<std::tuple<const char*, SampleFormat>> {};

TEST_P(HeightmapFormat, LoadsAndRoundTrips) {
  const auto [file, format] = GetParam();
  ScratchDir dir, copy;
  Level level = make_small_level();
  level.terrain.heightmap_file = file;
  level.terrain.heightmap.format = format;
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  auto first = load_level(dir.path());
  ASSERT_TRUE(first.ok()) << first.error().message();
  EXPECT_EQ(first->level.terrain.heightmap.format, format);
  // Stored at the format's precision: 8-bit and half quantise, 16-bit and float are exact.
  const float step = format == SampleFormat::kUint8  ? 1.0f / 255.0f
                     : format == SampleFormat::kHalf ? 1.0f / 2048.0f
                                                     : 0.0f;
  const auto& original = level.terrain.heightmap.values;
  const auto& read = first->level.terrain.heightmap.values;
  ASSERT_EQ(read.size(), original.size());
  for (size_t k = 0; k < read.size(); ++k)
    ASSERT_NEAR(read[k], original[k], step * 0.5f + 1e-7f);
  // From then on the level round-trips exactly, byte for byte.
  ASSERT_TRUE(save_level(first->level, copy.path()).ok());
  auto second = load_level(copy.path());
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->level, first->level);
  EXPECT_EQ(read_text(dir / file), read_text(copy / file));
}

INSTANTIATE_TEST_SUITE_P(Formats, HeightmapFormat,
                         ::testing::Values(std::tuple{"terrain.png", SampleFormat::kUint16},
                                           std::tuple{"terrain8.png", SampleFormat::kUint8},
                                           std::tuple{"terrain.exr", SampleFormat::kHalf},
                                           std::tuple{"terrain-float.exr", SampleFormat::kFloat},
                                           std::tuple{"terrain.tif", SampleFormat::kUint16}));

TEST(LevelIo, SavingExrAndTiffHeightmapsASecondLaterGivesIdenticalBytes) {
  // OpenEXR and TIFF headers carry a date; it must not be the clock's.
  for (const char* file : {"terrain.exr", "terrain.tif"}) {
    ScratchDir a, b;
    Level level = make_small_level();
    level.terrain.heightmap_file = file;
    level.terrain.heightmap.format = SampleFormat::kFloat;
    ASSERT_TRUE(save_level(level, a.path()).ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    ASSERT_TRUE(save_level(level, b.path()).ok());
    EXPECT_EQ(read_text(a / file), read_text(b / file)) << file;
  }
}

TEST(LevelIo, HeightsAreScaledIntoTheHeightRange) {
  Level level = make_small_level();
  const Heightmap& map = level.terrain.heightmap;
  EXPECT_DOUBLE_EQ(level.terrain.sample_height_m(3, 2), -2.0 + 12.0 * map.at(3, 2));
  // Bilinear between samples: halfway along x between samples 0 and 1 of row 0.
  const double dx = level.terrain.size_m.x / (map.width - 1);
  EXPECT_NEAR(level.terrain.height_at_m(0.5 * dx, 0.0),
              0.5 * (level.terrain.sample_height_m(0, 0) + level.terrain.sample_height_m(1, 0)),
              1e-9);
}

}  // namespace
}  // namespace tarn
