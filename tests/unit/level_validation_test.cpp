// Every class of bad level input is refused with one `<file>: <place>: <reason>` message and
// no level at all: malformed JSON, wrong types, missing/unreadable/truncated/empty files,
// images of the wrong size or over the limit, non-finite or out-of-range numbers, mask values
// naming no surface, newer versions.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include "level/level_io.h"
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
  j["version"] = 2;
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
  // Poke a NaN into the saved EXR behind the loader's back.
  auto map = level.terrain.heightmap;
  map.values[static_cast<size_t>(5) * map.width + 4] = std::numeric_limits<float>::quiet_NaN();
  auto out = OIIO::ImageOutput::create("terrain.exr");
  OIIO::ImageSpec spec(map.width, map.height, 1, OIIO::TypeDesc::FLOAT);
  ASSERT_TRUE(out->open((dir / "terrain.exr").string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, map.values.data()));
  ASSERT_TRUE(out->close());
  expect_refused("terrain.exr", "pixel (4, 5)", "not a finite number");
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

}  // namespace
}  // namespace tarn
