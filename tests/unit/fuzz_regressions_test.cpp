// The bugs the libFuzzer harnesses (tests/fuzz) found, one test each; the input that found it
// is kept in the harness's corpus (docs/reliability.md lists them).

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "level/level_images.h"
#include "viewer/viewer_options.h"

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(TARN_SOURCE_DIR) / "tests" / "fuzz" / "corpus";

bool has_control_character(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return true;
  }
  return false;
}

}  // namespace

// level_images: a float EXR heightmap holding a NaN sample was accepted, and the NaN became a
// terrain height.
TEST(FuzzRegression, HeightmapWithANonFiniteSampleIsRefusedNamingThePixel) {
  auto loaded = tarn::read_heightmap(kCorpus / "level_images" / "terrain-nan.exr", "terrain.exr");
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message(), "terrain.exr: pixel (0, 0): is not a finite number");
  // The same file without the NaN loads.
  EXPECT_TRUE(tarn::read_heightmap(kCorpus / "level_images" / "terrain-float.exr", "terrain.exr"));
}

// level_images: a 765-byte EXR whose header declares a string attribute of about 2 GB made
// OpenEXR allocate and clear it (a minute and gigabytes under ASan, a fuzzer timeout); the
// header is now walked before OpenImageIO opens the file.
TEST(FuzzRegression, AnExrHeaderAttributeLargerThanTheFileIsRefusedBeforeDecoding) {
  const fs::path bomb = kCorpus / "level_images" / "exr-huge-attribute-timeout.exr";
  ASSERT_LT(fs::file_size(bomb), 1000u);
  auto loaded = tarn::read_heightmap(bomb, "terrain.exr");
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().message().find("more than the file holds"), std::string::npos)
      << loaded.error().message();
  // Valid EXRs (half and float, one and three channels) still pass the walk.
  for (const char* name : {"terrain-half.exr", "terrain-float.exr", "terrain-rgb-float.exr"})
    EXPECT_TRUE(tarn::read_heightmap(kCorpus / "level_images" / name, "terrain.exr")) << name;
}

// level_images: a 484-byte PNG whose chunk declared more bytes than the file holds made libpng
// allocate and clear that much before reading it (25 CPU seconds under ASan, a fuzzer timeout
// in the long run); the chunks are now walked before OpenImageIO opens the file.
TEST(FuzzRegression, APngChunkLongerThanTheFileIsRefusedBeforeDecoding) {
  const fs::path slow = kCorpus / "level_images" / "png-chunk-longer-than-file-timeout.png";
  ASSERT_LT(fs::file_size(slow), 1000u);
  for (const char* shown : {"terrain.png", "water.png"}) {
    const auto problem = [&]() -> std::string {
      if (std::string(shown) == "terrain.png") {
        auto loaded = tarn::read_heightmap(slow, shown);
        return loaded ? "" : loaded.error().message();
      }
      auto loaded = tarn::read_water_mask(slow, shown);
      return loaded ? "" : loaded.error().message();
    }();
    EXPECT_NE(problem.find("more than the file holds"), std::string::npos) << problem;
  }
  // The sample levels' PNGs (16-bit heights, 8-bit masks) still pass the walk.
  const fs::path levels = fs::path(TARN_SOURCE_DIR) / "levels";
  for (const char* level : {"twin-lakes", "terraces"}) {
    EXPECT_TRUE(tarn::read_heightmap(levels / level / "terrain.png", "terrain.png")) << level;
    EXPECT_TRUE(tarn::read_water_mask(levels / level / "water.png", "water.png")) << level;
  }
}

// tool_options: an unknown option or an extra argument was echoed raw, so a control byte (an
// escape sequence, a line break) reached the terminal inside the error line.
TEST(FuzzRegression, AnUnknownOptionOrExtraArgumentIsEchoedEscaped) {
  using tarn::apps::parse_command_line;
  using tarn::viewer::kViewerCommandLine;
  auto unknown = parse_command_line(kViewerCommandLine, {"lvl", "-\x1b[31mred"});
  ASSERT_FALSE(unknown);
  EXPECT_FALSE(has_control_character(unknown.error().message()));
  EXPECT_EQ(unknown.error().message(), "\"-\\u001b[31mred\": unknown option (see --help)");
  auto extra = parse_command_line(kViewerCommandLine, {"lvl", "a\nb"});
  ASSERT_FALSE(extra);
  EXPECT_EQ(extra.error().message(), "\"a\\nb\": only one LEVEL may be given");
  // A refused value is echoed escaped too (the fuzzer's second find: --size "800x-\x80\xd1\x13").
  auto size = parse_command_line(kViewerCommandLine, {"lvl", "--size", "800x-\x13"});
  ASSERT_FALSE(size);
  EXPECT_FALSE(has_control_character(size.error().message()));
  EXPECT_NE(size.error().message().find("got \"800x-\\u0013\""), std::string::npos)
      << size.error().message();
  // CLI11's own messages echo what was typed too: a switch given a value (the long run's find:
  // --headless="\x91\x92\x01...") is shown escaped.
  auto switch_value = parse_command_line(kViewerCommandLine, {"lvl", "--headless=\x91\x01"});
  ASSERT_FALSE(switch_value);
  EXPECT_FALSE(has_control_character(switch_value.error().message()))
      << switch_value.error().message();
  // Plain text is echoed as it is.
  auto plain = parse_command_line(kViewerCommandLine, {"lvl", "--bogus"});
  ASSERT_FALSE(plain);
  EXPECT_EQ(plain.error().message(), "--bogus: unknown option (see --help)");
}
