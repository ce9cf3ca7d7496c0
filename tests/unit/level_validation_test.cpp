// Every class of bad level input is refused with one `<file>: <place>: <reason>` message and
// no level at all: malformed JSON, wrong types, missing/unreadable/truncated/empty files,
// images of the wrong size or over the limit, non-finite or out-of-range numbers, mask values
// naming no surface, newer versions.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <tuple>

#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include "level/level_images.h"
#include "level/level_io.h"
#include "level/level_schema.h"
#include "level/water_bounds.h"
#include "level_fixture.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::ScratchDir;
using testing::write_text;

class LevelValidation : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(save_level(testing::make_small_level(), dir.path()).ok()); }

  fs::path json_file() const { return dir / "level.json"; }
  json read_json() const { return json::parse(read_text(json_file())); }
  void write_json(const json& j) const { write_text(json_file(), j.dump(2)); }

  // Loads and expects a refusal whose parts match; returns the error for more checks.
  Error expect_refused(const std::string& file_suffix, const std::string& place,
                       const std::string& reason_part) const {
    auto loaded = load_level(dir.path());
    EXPECT_FALSE(loaded.ok());
    if (loaded.ok()) return {};
    const Error& e = loaded.error();
    EXPECT_TRUE(e.file.ends_with(file_suffix)) << e.message();
    EXPECT_EQ(e.place, place) << e.message();
    EXPECT_NE(e.reason.find(reason_part), std::string::npos) << e.message();
    EXPECT_EQ(e.message().find('\n'), std::string::npos) << "must be one line: " << e.message();
    return e;
  }

  ScratchDir dir;
};

TEST_F(LevelValidation, TheFixtureItselfLoads) {
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
}

// --- level.json as a file ---

TEST_F(LevelValidation, MissingLevelJson) {
  fs::remove(json_file());
  expect_refused("level.json", "file", "not found");
}

TEST_F(LevelValidation, MissingFolder) {
  auto loaded = load_level(dir / "no-such-level");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().reason.find("not found"), std::string::npos);
}

TEST_F(LevelValidation, EmptyLevelJson) {
  write_text(json_file(), "");
  expect_refused("level.json", "file", "is empty");
}

TEST_F(LevelValidation, UnreadableLevelJsonThatIsAFolder) {
  fs::remove(json_file());
  fs::create_directory(json_file());
  expect_refused("level.json", "file", "not a regular file");
}

TEST_F(LevelValidation, UnreadableLevelJsonThatIsAFifoDoesNotHang) {
  fs::remove(json_file());
  ASSERT_EQ(::mkfifo(json_file().c_str(), 0644), 0);
  expect_refused("level.json", "file", "not a regular file");
}

TEST_F(LevelValidation, UnreadableLevelJsonWithoutPermission) {
  fs::permissions(json_file(), fs::perms::none);
  fs::permissions(dir.path(), fs::perms::all);  // the folder stays readable, the file does not
  // Root reads any file, so the load runs in a child process that has given up root.
  EXPECT_EXIT(
      {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) std::_Exit(2);
        auto loaded = load_level(dir.path());
        const bool refused = !loaded.ok() && loaded.error().place == "file" &&
                             loaded.error().reason.find("Permission denied") != std::string::npos;
        std::_Exit(refused ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(LevelValidation, MalformedJson) {
  write_text(json_file(), "{\n  \"format\": \"tarn-level\",\n  \"version\": 1,,\n}");
  const Error e = expect_refused("level.json", "line 3, column 16", "invalid JSON");
  EXPECT_NE(e.reason.find("syntax error"), std::string::npos) << e.reason;
}

TEST_F(LevelValidation, TruncatedJson) {
  const std::string text = read_text(json_file());
  write_text(json_file(), text.substr(0, text.find("\"water\"")));
  const Error e = expect_refused("level.json", "line 16, column 3", "invalid JSON");
  EXPECT_NE(e.reason.find("unexpected end of input"), std::string::npos) << e.reason;
}

TEST_F(LevelValidation, TopLevelNotAnObject) {
  write_text(json_file(), "[1, 2]");
  expect_refused("level.json", "(top level)", "must be an object");
}

// --- versions and format ---

TEST_F(LevelValidation, NewerVersion) {
  json j = read_json();
  j["version"] = kLevelFormatVersion + 1;
  j["a_field_from_the_future"] = true;
  write_json(j);
  expect_refused("level.json", "version", "newer than this program");
}

TEST_F(LevelValidation, WrongFormatName) {
  json j = read_json();
  j["format"] = "some-other-format";
  write_json(j);
  expect_refused("level.json", "format", "must be \"tarn-level\"");
}

// --- wrong types, missing and unknown fields ---

TEST_F(LevelValidation, WrongTypeNumberAsString) {
  json j = read_json();
  j["water"]["surfaces"][1]["level_m"] = "high";
  write_json(j);
  expect_refused("level.json", "water.surfaces[1].level_m", "must be a number, is a string");
}

TEST_F(LevelValidation, WrongTypeVectorLength) {
  json j = read_json();
  j["terrain"]["size_m"] = {512};
  write_json(j);
  expect_refused("level.json", "terrain.size_m", "array of 2 numbers");
}

TEST_F(LevelValidation, WrongTypeNonIntegerId) {
  json j = read_json();
  j["water"]["surfaces"][0]["id"] = 1.5;
  write_json(j);
  expect_refused("level.json", "water.surfaces[0].id", "must be an integer");
}

TEST_F(LevelValidation, WrongTypeBoolean) {
  json j = read_json();
  j["props"][0]["floating"] = "yes";
  write_json(j);
  expect_refused("level.json", "props[0].floating", "must be true or false");
}

TEST_F(LevelValidation, PropPathTimesMustIncrease) {
  json j = read_json();
  j["props"][0]["path"] = {
      {"keys", {{{"t", 0}, {"pos", {1, 2, 3}}}, {{"t", 0}, {"pos", {2, 2, 3}}}}}};
  write_json(j);
  expect_refused("level.json", "props[0].path.keys[1].t", "increase strictly");
}

TEST_F(LevelValidation, LoopingPropPathMustEndWhereItStarts) {
  json j = read_json();
  j["props"][0]["path"] = {
      {"loop", true}, {"keys", {{{"t", 0}, {"pos", {1, 2, 3}}}, {{"t", 1}, {"pos", {2, 2, 3}}}}}};
  write_json(j);
  expect_refused("level.json", "props[0].path.keys", "must end where it starts");
}

TEST_F(LevelValidation, PropPathKeyNeedsAPosition) {
  json j = read_json();
  j["props"][0]["path"] = {{"keys", {{{"t", 0}}}}};
  write_json(j);
  expect_refused("level.json", "props[0].path.keys[0].pos", "");
}

TEST_F(LevelValidation, PropDensityMustBePositive) {
  json j = read_json();
  j["props"][0]["density"] = -5;
  write_json(j);
  expect_refused("level.json", "props[0].density", "");
}

TEST_F(LevelValidation, UnknownEnumValue) {
  json j = read_json();
  j["schedule"]["policy"] = "random";
  write_json(j);
  expect_refused("level.json", "schedule.policy", "graded, every-frame, round-robin, nearest");
}

TEST_F(LevelValidation, UnknownRenderEffectIsRefused) {
  json j = read_json();
  j["render"]["effects"]["bloom"] = true;
  write_json(j);
  expect_refused("level.json", "render.effects.bloom", "is not a known field");
}

TEST_F(LevelValidation, FresnelExponentOutOfRange) {
  json j = read_json();
  j["render"]["fresnel_exponent"] = 40.0;
  write_json(j);
  expect_refused("level.json", "render.fresnel_exponent", "must be in");
}

TEST_F(LevelValidation, TerrainMaterialOutOfRangeOrUnknownIsRefused) {
  json j = read_json();
  j["render"]["terrain_material"]["rock_slope_deg"] = 0.0;  // every flat field rock
  write_json(j);
  expect_refused("level.json", "render.terrain_material.rock_slope_deg", "must be greater than 0");
  j["render"]["terrain_material"] = {{"grass_color", {0.2, 1.5, 0.1}}};
  write_json(j);
  expect_refused("level.json", "render.terrain_material.grass_color[1]", "must be in");
  j["render"]["terrain_material"] = {{"wet_band_m", -0.1}};
  write_json(j);
  expect_refused("level.json", "render.terrain_material.wet_band_m", "must be in");
  j["render"]["terrain_material"] = {{"detail_scales_m", {4.0}}};
  write_json(j);
  expect_refused("level.json", "render.terrain_material.detail_scales_m", "array of 2");
  j["render"]["terrain_material"] = {{"sand_color", {0.5, 0.5, 0.5}}};
  write_json(j);
  expect_refused("level.json", "render.terrain_material.sand_color", "is not a known field");
}

TEST_F(LevelValidation, ToneBalanceStrengthOutOfRangeIsRefused) {
  json j = read_json();
  j["render"]["tone_balance_strength"] = 1.5;
  write_json(j);
  expect_refused("level.json", "render.tone_balance_strength", "must be in");
}

TEST_F(LevelValidation, FoamDecayAndCausticsDepthOutOfRangeAreRefused) {
  json j = read_json();
  j["render"]["foam_decay_per_s"] = 0.0;
  write_json(j);
  expect_refused("level.json", "render.foam_decay_per_s", "must be in");
  j = read_json();
  j["render"].erase("foam_decay_per_s");
  j["render"]["caustics_depth_m"] = 50.0;
  write_json(j);
  expect_refused("level.json", "render.caustics_depth_m", "must be in");
}

TEST_F(LevelValidation, SimulationBudgetOutOfRangeOrUnknownIsRefused) {
  json j = read_json();
  j["simulation"]["max_cells_per_step"] = -1;
  write_json(j);
  expect_refused("level.json", "simulation.max_cells_per_step", "must be in");
  j["simulation"]["max_cells_per_step"] = 1.5;
  write_json(j);
  expect_refused("level.json", "simulation.max_cells_per_step", "must be an integer");
  j["simulation"]["max_cells_per_step"] = 1000;
  j["simulation"]["wake_distance_m"] = -3.0;
  write_json(j);
  expect_refused("level.json", "simulation.wake_distance_m", "must be in");
  j["simulation"].erase("wake_distance_m");
  j["simulation"]["sleep"] = true;
  write_json(j);
  expect_refused("level.json", "simulation.sleep", "is not a known field");
}

TEST_F(LevelValidation, MissingRequiredField) {
  json j = read_json();
  j["terrain"].erase("heightmap");
  write_json(j);
  expect_refused("level.json", "terrain.heightmap", "is missing");
}

TEST_F(LevelValidation, UnknownFieldIsATypoNotSilentlyDropped) {
  json j = read_json();
  j["water"]["surfaces"][0]["levle_m"] = 3;
  write_json(j);
  expect_refused("level.json", "water.surfaces[0].levle_m", "not a known field");
}

// --- numbers: NaN/Inf, negative, zero, out of range ---

TEST_F(LevelValidation, InfiniteNumber) {
  // JSON has no NaN or Inf literal; an overflowing literal is how one would sneak in.
  std::string text = read_text(json_file());
  const std::string from = "\"level_m\": 4.25";
  text.replace(text.find(from), from.size(), "\"level_m\": 1e999");
  write_text(json_file(), text);
  expect_refused("level.json", "JSON", "number overflow parsing '1e999'");
}

TEST_F(LevelValidation, InfiniteNumberInMemoryIsRefusedOnSave) {
  Level level = testing::make_small_level();
  level.cameras["overview"].keys[1].position_m.y = std::numeric_limits<double>::infinity();
  Status saved = save_level(level, dir / "copy");
  ASSERT_FALSE(saved.ok());
  EXPECT_EQ(saved.error().place, "cameras.overview.keys[1].pos[1]");
  EXPECT_NE(saved.error().reason.find("finite"), std::string::npos);
}

TEST_F(LevelValidation, NanHeightInAFloatHeightmap) {
  Level level = testing::make_small_level();
  level.terrain.heightmap_file = "terrain.exr";
  level.terrain.heightmap.format = SampleFormat::kFloat;
  ASSERT_TRUE(save_level(level, dir.path()).ok());
  // Poke a NaN into the saved EXR behind the loader's back (saved over the fixture's level,
  // the changed heightmap has a content name: terrain-<hash>.exr).
  const std::string exr = read_json()["terrain"]["heightmap"].get<std::string>();
  auto map = level.terrain.heightmap;
  map.values[static_cast<size_t>(5) * map.width + 4] = std::numeric_limits<float>::quiet_NaN();
  auto out = OIIO::ImageOutput::create("terrain.exr");
  OIIO::ImageSpec spec(map.width, map.height, 1, OIIO::TypeDesc::FLOAT);
  ASSERT_TRUE(out->open((dir / exr).string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, map.values.data()));
  ASSERT_TRUE(out->close());
  expect_refused(exr, "pixel (4, 5)", "not a finite number");
}

TEST_F(LevelValidation, NegativeSize) {
  json j = read_json();
  j["terrain"]["size_m"] = {-512, 512};
  write_json(j);
  expect_refused("level.json", "terrain.size_m[0]", "greater than 0");
}

TEST_F(LevelValidation, ZeroSize) {
  json j = read_json();
  j["terrain"]["size_m"] = {512, 0};
  write_json(j);
  expect_refused("level.json", "terrain.size_m[1]", "greater than 0");
}

TEST_F(LevelValidation, EmptyHeightRange) {
  json j = read_json();
  j["terrain"]["height_m"] = {10, 10};
  write_json(j);
  expect_refused("level.json", "terrain.height_m", "maximum must be above the minimum");
}

TEST_F(LevelValidation, DampingOutOfRange) {
  json j = read_json();
  j["water"]["surfaces"][0]["sim"]["damping"] = 1.5;
  write_json(j);
  expect_refused("level.json", "water.surfaces[0].sim.damping", "(0, 1]");
}

TEST_F(LevelValidation, DuplicateSurfaceId) {
  json j = read_json();
  j["water"]["surfaces"][1]["id"] = 1;
  write_json(j);
  expect_refused("level.json", "water.surfaces[1].id", "already used by water.surfaces[0]");
}

TEST_F(LevelValidation, CameraKeysOutOfOrder) {
  json j = read_json();
  j["cameras"]["overview"]["keys"][1]["t"] = 0;
  write_json(j);
  expect_refused("level.json", "cameras.overview.keys[1].t", "increase strictly");
}

TEST_F(LevelValidation, HeightmapAndMaskMustBeDifferentFiles) {
  json j = read_json();
  j["water"]["mask"] = "./terrain.png";
  write_json(j);
  expect_refused("level.json", "water.mask", "different file from terrain.heightmap");
}

TEST_F(LevelValidation, PathEscapingTheLevelFolder) {
  json j = read_json();
  j["water"]["mask"] = "../elsewhere/water.png";
  write_json(j);
  expect_refused("level.json", "water.mask", "inside the level folder");
}

// --- images: missing, empty, truncated, wrong kind, wrong size, over the limit ---

TEST_F(LevelValidation, MissingHeightmap) {
  fs::remove(dir / "terrain.png");
  expect_refused("terrain.png", "file", "not found");
}

TEST_F(LevelValidation, EmptyMask) {
  write_text(dir / "water.png", "");
  expect_refused("water.png", "file", "is empty");
}

TEST_F(LevelValidation, TruncatedHeightmap) {
  const std::string bytes = read_text(dir / "terrain.png");
  write_text(dir / "terrain.png", bytes.substr(0, bytes.size() * 2 / 3));
  auto loaded = load_level(dir.path());
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(loaded.error().file.ends_with("terrain.png")) << loaded.error().message();
  EXPECT_EQ(loaded.error().message().find('\n'), std::string::npos);
}

TEST_F(LevelValidation, HeightmapThatIsNotAnImage) {
  write_text(dir / "terrain.png", "this is not a PNG file at all");
  auto loaded = load_level(dir.path());
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(loaded.error().file.ends_with("terrain.png"));
  EXPECT_EQ(loaded.error().place, "image");
}

TEST_F(LevelValidation, MaskOfTheWrongSize) {
  WaterMask small;
  small.width = 8;
  small.height = 6;
  small.ids.assign(48, 0);
  auto out = OIIO::ImageOutput::create("water.png");
  ASSERT_TRUE(
      out->open((dir / "water.png").string(), OIIO::ImageSpec(8, 6, 1, OIIO::TypeDesc::UINT16)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, small.ids.data()));
  ASSERT_TRUE(out->close());
  expect_refused("water.png", "image size", "8x6 does not match the heightmap's 16x12");
}

TEST_F(LevelValidation, MaskThatIsEightBit) {
  std::vector<uint8_t> pixels(16 * 12, 0);
  auto out = OIIO::ImageOutput::create("water.png");
  ASSERT_TRUE(
      out->open((dir / "water.png").string(), OIIO::ImageSpec(16, 12, 1, OIIO::TypeDesc::UINT8)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_TRUE(out->close());
  expect_refused("water.png", "pixel format", "single-channel 16-bit");
}

// Rewrites the width and height in a PNG's IHDR chunk (and its CRC), leaving the pixel data
// as small as it was: a header that claims a huge image.
void patch_png_size(const fs::path& path, uint32_t width, uint32_t height) {
  std::string bytes = read_text(path);
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  auto put_be32 = [&](size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k)
      bytes[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xff);
  };
  put_be32(16, width);
  put_be32(20, height);
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  put_be32(29, static_cast<uint32_t>(crc));
  write_text(path, bytes);
}

TEST_F(LevelValidation, HeightmapOverTheSizeLimitIsRefusedBeforeAllocating) {
  // 60000 x 60000 floats would be 14 GB: refusing from the header is the only way this test
  // passes quickly (and under ASan, at all).
  patch_png_size(dir / "terrain.png", 60000, 60000);
  expect_refused("terrain.png", "image size", "60000x60000 is over the limit of 8192");
}

TEST_F(LevelValidation, MaskOverTheSizeLimit) {
  patch_png_size(dir / "water.png", 9000, 12);
  expect_refused("water.png", "image size", "over the limit");
}

TEST_F(LevelValidation, MaskValueNamingNoSurface) {
  Level level = testing::make_small_level();
  level.water.mask.ids[static_cast<size_t>(3) * level.water.mask.width + 10] = 99;
  auto out = OIIO::ImageOutput::create("water.png");
  ASSERT_TRUE(
      out->open((dir / "water.png").string(), OIIO::ImageSpec(16, 12, 1, OIIO::TypeDesc::UINT16)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, level.water.mask.ids.data()));
  ASSERT_TRUE(out->close());
  expect_refused("water.png", "pixel (10, 3)", "value 99 names no surface");
}

TEST_F(LevelValidation, MissingAssetIsOnlyAWarning) {
  auto loaded = load_level(dir.path());
  ASSERT_TRUE(loaded.ok());
  ASSERT_EQ(loaded->warnings.size(), 1u);
  EXPECT_NE(loaded->warnings[0].find("props/rock.glb"), std::string::npos);
}

// --- issue 14: hostile inputs, each refused with one line by the level schema ---

// Sets one field of the saved level.json (a JSON pointer) and expects the load refused there.
class HostileLevel : public LevelValidation {
 protected:
  void set(const std::string& pointer, const json& value) const {
    json j = read_json();
    j[json::json_pointer(pointer)] = value;
    write_json(j);
  }
};

TEST_F(HostileLevel, FloatingPropScaledAMillionfoldIsRefused) {
  set("/props/0/floating", true);
  set("/props/0/scale", 1e9);
  expect_refused("level.json", "props[0].scale", "must be in [0.01, 100]");
}

TEST_F(HostileLevel, PropYawOutOfRangeIsRefused) {
  set("/props/0/yaw_deg", 1e39);
  expect_refused("level.json", "props[0].yaw_deg", "must be in [-360, 360]");
}

TEST_F(HostileLevel, LoopedPathWithKeyTimesAtTheEdgesOfDoubleIsRefused) {
  set("/props/0/floating", true);
  set("/props/0/path", json{{"loop", true},
                            {"keys",
                             {{{"t", -1.7e308}, {"pos", {3.0, 1.0, 4.0}}},
                              {{"t", 1.7e308}, {"pos", {3.0, 1.0, 4.0}}}}}});
  expect_refused("level.json", "props[0].path.keys[0].t", "must be in [-1e+06, 1e+06]");
}

TEST_F(HostileLevel, PathKeysCloserThanAMillisecondAreRefused) {
  set("/props/0/path",
      json{{"loop", false},
           {"keys",
            {{{"t", 0.0}, {"pos", {3.0, 1.0, 4.0}}}, {{"t", 1e-300}, {"pos", {5.0, 1.0, 4.0}}}}}});
  expect_refused("level.json", "props[0].path.keys[1].t", "at least 0.001 s after");
}

TEST_F(HostileLevel, WaveSpeedOfAMillionKilometresASecondIsRefused) {
  set("/water/surfaces/0/sim/wave_speed", 1e9);
  expect_refused("level.json", "water.surfaces[0].sim.wave_speed", "must be in [0.01, 100]");
}

TEST_F(HostileLevel, CellSizeBelowTheRangeIsRefused) {
  set("/water/surfaces/0/sim/cell_m", 0.0034);
  expect_refused("level.json", "water.surfaces[0].sim.cell_m", "must be in [0.05, 1000]");
}

TEST_F(HostileLevel, HeightRangeAtTheEdgesOfDoubleIsRefused) {
  set("/terrain/height_m", {-1.7e308, 1.7e308});
  expect_refused("level.json", "terrain.height_m[0]", "must be in [-20000, 20000]");
}

TEST_F(HostileLevel, MoreSurfacesThanTheLimitAreRefused) {
  json j = read_json();
  json surfaces = json::array();
  for (int id = 1; id <= schema::kMaxSurfaces + 1; ++id)
    surfaces.push_back({{"id", id}, {"name", "s"}, {"level_m", 1.0}});
  j["water"]["surfaces"] = surfaces;
  write_json(j);
  expect_refused("level.json", "water.surfaces", "more than the limit of 256");
}

TEST_F(HostileLevel, SixtyFiveThousandOneSampleSurfacesAreRefusedBeforeTheMaskIsRead) {
  // Issue 14's hang: 65,535 surfaces of one sample each, once a pass over the whole mask per
  // surface. Generated here: a 256x256 mask holding every id 1..65535 once and a surface for
  // each. The surface count is refused from level.json alone, before either image is opened.
  json j = read_json();
  WaterMask mask{256, 256, std::vector<uint16_t>(256 * 256, 0)};
  json surfaces = json::array();
  for (int id = 1; id <= schema::kMaxSurfaceId; ++id) {
    mask.ids[static_cast<size_t>(id - 1)] = static_cast<uint16_t>(id);
    surfaces.push_back({{"id", id}, {"name", "s"}, {"level_m", 1.0}});
  }
  j["water"]["surfaces"] = surfaces;
  write_json(j);
  const fs::path mask_file = dir / j["water"]["mask"].get<std::string>();
  ASSERT_TRUE(write_water_mask(mask, mask_file, mask_file.filename().string()).ok());
  expect_refused("level.json", "water.surfaces", "more than the limit of 256");
  // The same answer with images no reader could take: neither image was read.
  write_text(mask_file, "not a png");
  write_text(dir / j["terrain"]["heightmap"].get<std::string>(), "not an image");
  expect_refused("level.json", "water.surfaces", "more than the limit of 256");
}

TEST_F(HostileLevel, SimulationOverTheCellBudgetIsRefusedNamingTheFile) {
  // 100 km of terrain at 1 m cells: the upper pond's painted bounds alone need ~2e9 cells.
  set("/terrain/size_m", {100000.0, 100000.0});
  const Error e = expect_refused("level.json", "water.surfaces[0].sim.cell_m", "over the budget");
  EXPECT_NE(e.reason.find(std::to_string(schema::kMaxSimulationCells)), std::string::npos);
}

TEST_F(HostileLevel, ASimulationGridWiderThanATextureIsRefusedNamingTheSurface) {
  // A 100 km strip 24 m wide at 1 m cells: a few million cells, within the level's budget, but
  // over 100,000 cells wide, more than a height texture can be (glTexStorage2D refused it).
  set("/terrain/size_m", {100000.0, 24.0});
  set("/water/surfaces/0/sim/cell_m", 1.0);
  const Error e = expect_refused("level.json", "water.surfaces[0].sim.cell_m", "cells per side");
  EXPECT_NE(e.reason.find(std::to_string(schema::kMaxSimulationGridSide)), std::string::npos);
}

TEST_F(HostileLevel, DuplicateKeysAreRefusedNotLastWins) {
  std::string text = read_text(json_file());
  const std::string from = "\"version\": 1";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"version\": 7, \"version\": 1");
  write_text(json_file(), text);
  expect_refused("level.json", "version", "is given twice");
}

TEST_F(HostileLevel, DuplicateKeysDeepInsideArePlacedExactly) {
  std::string text = read_text(json_file());
  const std::string from = "\"level_m\": 1.1";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"level_m\": 1.1, \"level_m\": 2.0");
  write_text(json_file(), text);
  expect_refused("level.json", "water.surfaces[1].level_m", "is given twice");
}

TEST_F(HostileLevel, JsonFollowedByANulAndGarbageIsRefused) {
  std::string text = read_text(json_file());
  text += std::string(1, '\0') + "garbage";
  write_text(json_file(), text);
  expect_refused(
      "level.json",
      "line " + std::to_string(std::count(text.begin(), text.end(), '\n') + 1) + ", column 1",
      "NUL byte");
}

TEST_F(HostileLevel, PathWithAnEmbeddedNulIsRefused) {
  set("/terrain/heightmap", std::string("terrain.png\0junk", 16));
  const Error e = expect_refused("level.json", "terrain.heightmap", "control characters");
  EXPECT_NE(e.reason.find("\\u0000"), std::string::npos) << e.reason;
}

TEST_F(HostileLevel, ControlCharactersInEchoedKeysAndNamesAreEscaped) {
  json j = read_json();
  j["bad\nkey\x1b[31m"] = 1;
  write_json(j);
  const Error e = expect_refused("level.json", "\"bad\\nkey\\u001b[31m\"", "not a known field");
  EXPECT_EQ(e.message().find('\x1b'), std::string::npos) << e.message();

  j.erase("bad\nkey\x1b[31m");
  j["cameras"]["evil\x1b]0;x\x07"] = j["cameras"]["overview"];
  j["cameras"]["evil\x1b]0;x\x07"]["fov_deg"] = 500.0;
  write_json(j);
  const Error camera =
      expect_refused("level.json", "cameras.\"evil\\u001b]0;x\\u0007\".fov_deg", "must be in");
  EXPECT_EQ(camera.message().find('\x1b'), std::string::npos) << camera.message();
}

TEST_F(HostileLevel, NonFiniteHeightQueriesStayOnTheTerrain) {
  // PropMotion::rest_on_terrain asks for the ground under a body that a diverged step left at
  // NaN; the query must not index outside the heightmap (ASan catches it when it does).
  const Level level = testing::make_small_level();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(level.terrain.height_at_m(nan, nan), level.terrain.sample_height_m(0, 0));
  EXPECT_TRUE(std::isfinite(level.terrain.height_at_m(inf, -inf)));
  EXPECT_TRUE(std::isfinite(level.terrain.height_at_m(nan, 1e300)));
}

TEST_F(HostileLevel, ATinyCellCountsAsTooManyCellsNotTooFew) {
  // The grid's sides are computed in doubles and capped: a cell of 1e-9 m over the pond once
  // overflowed int and read as "needs at least 3x3 cells".
  const Level level = testing::make_small_level();
  const std::vector<MaskBounds> bounds = painted_bounds(level.water);
  const schema::SimulationGrid grid = schema::simulation_grid(level.terrain, bounds[0], 1e-9);
  EXPECT_GT(grid.width, 3);
  EXPECT_GT(grid.height, 3);
  EXPECT_GT(grid.cells(), static_cast<double>(schema::kMaxSimulationCells));
  std::vector<WaterSurface> surfaces = level.water.surfaces;
  surfaces[0].sim.cell_m = 1e-9;
  const Status budget =
      schema::validate_simulation_budget(level.terrain, surfaces, bounds, "level.json");
  ASSERT_FALSE(budget.ok());
  EXPECT_NE(budget.error().reason.find("over the budget"), std::string::npos);
}

TEST_F(HostileLevel, OneSurfacesBoundsMatchTheOnePassBoundsOfAll) {
  // make_surface_field for one surface scans for its id alone; the one-pass painted_bounds
  // serves callers that build every surface. Both must agree, on a mask wider than a block.
  Level level = testing::make_small_level();
  WaterMask& mask = level.water.mask;
  mask.width = 203;
  mask.height = 37;
  mask.ids.assign(static_cast<size_t>(mask.width) * mask.height, 0);
  level.water.surfaces.clear();
  for (int id = 1; id <= 40; ++id) {
    WaterSurface s;
    s.id = id;
    level.water.surfaces.push_back(s);
  }
  for (size_t k = 0; k < mask.ids.size(); k += 7)
    mask.ids[k] = static_cast<uint16_t>((k * 2654435761u) % 41);  // 0..40, 40 only now and then
  mask.ids.back() = 40;
  const std::vector<MaskBounds> all = painted_bounds(level.water);
  ASSERT_EQ(all.size(), level.water.surfaces.size());
  for (const MaskBounds& b : all) {
    const MaskBounds one = painted_bounds_of(mask, b.id);
    EXPECT_EQ(one.id, b.id);
    EXPECT_EQ(one.empty(), b.empty()) << b.id;
    if (b.empty()) continue;
    EXPECT_EQ(one.min_i, b.min_i) << b.id;
    EXPECT_EQ(one.max_i, b.max_i) << b.id;
    EXPECT_EQ(one.min_j, b.min_j) << b.id;
    EXPECT_EQ(one.max_j, b.max_j) << b.id;
  }
  EXPECT_EQ(all.back().max_i, mask.width - 1);
  EXPECT_EQ(all.back().max_j, mask.height - 1);
}

// --- issue 14: images and paths ---

TEST_F(HostileLevel, HeightmapThatIsAnHlsPlaylistIsNeverOpened) {
  // OpenImageIO hands a .mp4 to its FFmpeg reader, and FFmpeg follows a playlist's entries
  // (and hangs on this one); only the documented formats get as far as a reader.
  const std::string playlist = "#EXTM3U\n#EXT-X-TARGETDURATION:1\n#EXTINF:1,\n/dev/zero\n";
  write_text(dir / "terrain.mp4", playlist);
  set("/terrain/heightmap", "terrain.mp4");
  expect_refused("level.json", "terrain.heightmap", "must be a .png, .tif, .tiff or .exr image");
  // The same bytes under an accepted name: the first bytes are checked before any reader.
  set("/terrain/heightmap", "terrain.png");
  write_text(dir / "terrain.png", playlist);
  expect_refused("terrain.png", "image", "does not start like a png file");
}

TEST_F(HostileLevel, MaskThatIsAMovieIsRefusedByName) {
  set("/water/mask", "water.mov");
  expect_refused("level.json", "water.mask", "must be a .png image");
}

TEST_F(HostileLevel, SymlinkedLevelJsonIsRefused) {
  fs::rename(json_file(), dir / "real.json");
  fs::create_symlink(dir / "real.json", json_file());
  expect_refused("level.json", "file", "is a symbolic link");
}

TEST_F(HostileLevel, SymlinkedImagesAreRefused) {
  fs::rename(dir / "terrain.png", dir / "elsewhere.png");
  fs::create_symlink("elsewhere.png", dir / "terrain.png");
  expect_refused("terrain.png", "file", "is a symbolic link");
}

TEST_F(HostileLevel, ImagesInASymlinkedSubFolderAreRefused) {
  ScratchDir outside;
  fs::copy_file(dir / "water.png", outside / "water.png");
  fs::create_directory_symlink(outside.path(), dir / "images");
  set("/water/mask", "images/water.png");
  expect_refused("images", "file", "is a symbolic link");
}

TEST_F(HostileLevel, SymlinkedPropAssetIsRefused) {
  fs::create_directories(dir / "props");
  fs::create_symlink("/etc/passwd", dir / "props/rock.glb");
  expect_refused("rock.glb", "props[0].asset", "is a symbolic link");
}

TEST_F(HostileLevel, PalettePngHeightmapIsRefused) {
  std::string bytes = read_text(dir / "terrain.png");
  ASSERT_EQ(bytes.substr(12, 4), "IHDR");
  bytes[24] = 8;  // bit depth 8, colour type 3: palette (with no PLTE at all)
  bytes[25] = 3;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
  for (int k = 0; k < 4; ++k)
    bytes[29 + k] = static_cast<char>((crc >> (24 - 8 * k)) & 0xff);
  write_text(dir / "terrain.png", bytes);
  expect_refused("terrain.png", "image", "palette");
}

TEST_F(HostileLevel, HeightmapsCutShortAreRefused) {
  // A TIFF reader that meets the end of the file inside an LZW strip fills the rest with
  // zeros and returns success; only the reader's error state tells. Every accepted format,
  // cut to 3000 bytes (or half, if smaller), must be refused.
  const int side = 512;
  std::vector<float> values(static_cast<size_t>(side) * side);
  for (size_t k = 0; k < values.size(); ++k)
    values[k] = static_cast<float>((k * 2654435761u) % 65536) / 65535.0f;
  const std::vector<std::tuple<std::string, OIIO::TypeDesc, std::string>> files = {
      {"terrain-lzw.tif", OIIO::TypeDesc::UINT16, "lzw"},
      {"terrain-plain.tif", OIIO::TypeDesc::UINT16, "none"},
      {"terrain-float.tif", OIIO::TypeDesc::FLOAT, "lzw"},
      {"terrain.exr", OIIO::TypeDesc::HALF, "zip"},
      {"terrain16.png", OIIO::TypeDesc::UINT16, ""},
      {"terrain8.png", OIIO::TypeDesc::UINT8, ""}};
  for (const auto& [file, type, compression] : files) {
    SCOPED_TRACE(file);
    auto out = OIIO::ImageOutput::create(file);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(side, side, 1, type);
    if (!compression.empty()) spec.attribute("compression", compression);
    ASSERT_TRUE(out->open((dir / file).string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data()));
    ASSERT_TRUE(out->close());
    ASSERT_TRUE(read_heightmap(dir / file, file).ok());
    const std::string whole = read_text(dir / file);
    ASSERT_GT(whole.size(), 1000u);
    write_text(dir / file, whole.substr(0, std::min<size_t>(3000, whole.size() / 2)));
    auto read = read_heightmap(dir / file, file);
    ASSERT_FALSE(read.ok()) << "a cut-short heightmap was read";
    EXPECT_EQ(read.error().message().find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace tarn

namespace tarn {
namespace {

// Issue 14's "traces print "grade": null for importance or weights of 1e308": such a level is
// refused at load, naming the field, so no plan ever multiplies them.
TEST_F(LevelValidation, ImportanceOrAWeightOf1e308IsRefused) {
  json j = read_json();
  j["water"]["surfaces"][0]["reflection"]["importance"] = 1e308;
  write_json(j);
  expect_refused("level.json", "water.surfaces[0].reflection.importance", "must be in");
  j = read_json();
  j["water"]["surfaces"][0]["reflection"]["importance"] = 1.0;
  j["schedule"]["weights"]["distance"] = 1e308;
  write_json(j);
  expect_refused("level.json", "schedule.weights.distance", "must be in");
}

}  // namespace
}  // namespace tarn
