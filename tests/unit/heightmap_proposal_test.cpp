// File > New from heightmap's proposal (editor/model/heightmap_proposal.h): the terrain's size
// from the image's samples and a cell size, its heights from the image's values.

#include "model/heightmap_proposal.h"

#include <gtest/gtest.h>

#include "level/level_images.h"
#include "level/level_io.h"
#include "level_fixture.h"
#include "model/document.h"

namespace tarn::editor {
namespace {

using testing::ScratchDir;

// A w x h image whose values run from `low` to `high` along x.
Heightmap ramp(int w, int h, float low, float high, SampleFormat format) {
  Heightmap map;
  map.width = w;
  map.height = h;
  map.format = format;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
      map.values.push_back(low + (high - low) * static_cast<float>(i) / static_cast<float>(w - 1));
  return map;
}

TEST(HeightmapProposal, SizeIsTheImagesCellsTimesTheCellSize) {
  // 257 samples per side lie on both edges: 256 cells.
  const HeightmapProposal proposal =
      propose_new_level(ramp(257, 129, 0.25f, 0.75f, SampleFormat::kUint16), 2.0);
  EXPECT_EQ(proposal.width_samples, 257);
  EXPECT_EQ(proposal.height_samples, 129);
  EXPECT_EQ(proposal.size_m, glm::dvec2(512.0, 256.0));
  EXPECT_EQ(proposal.size_text(), "257 \u00d7 129 samples, 2.00 m apart = 512.0 \u00d7 256.0 m");
  // Another cell size: the size follows, the heights stay.
  const HeightmapProposal finer = with_cell_size(proposal, 0.5);
  EXPECT_EQ(finer.size_m, glm::dvec2(128.0, 64.0));
  EXPECT_EQ(finer.height_m, proposal.height_m);
}

TEST(HeightmapProposal, NormalisedValuesSpanTheReliefFromZero) {
  // 16-bit values 0.25..0.75 over a 512 m terrain: lowest at 0 m, highest 512 / 8 = 64 m up.
  const HeightmapProposal proposal =
      propose_new_level(ramp(257, 257, 0.25f, 0.75f, SampleFormat::kUint16), 2.0);
  EXPECT_FALSE(proposal.values_are_metres);
  const auto height_of = [&](double value) {
    return proposal.height_m.x + (proposal.height_m.y - proposal.height_m.x) * value;
  };
  EXPECT_NEAR(height_of(0.25), 0.0, 1e-9);
  EXPECT_NEAR(height_of(0.75), 64.0, 1e-9);
  EXPECT_EQ(proposal.height_text(), "values 0.250-0.750 of full scale: ground 0.0-64.0 m");
  // Not the old fixed 0-80 m whatever the image.
  EXPECT_NE(proposal.height_m, glm::dvec2(0.0, 80.0));
}

TEST(HeightmapProposal, FloatValuesOutsideZeroToOneAreMetres) {
  const HeightmapProposal proposal =
      propose_new_level(ramp(65, 65, 12.5f, 87.25f, SampleFormat::kFloat), 1.0);
  EXPECT_TRUE(proposal.values_are_metres);
  EXPECT_EQ(proposal.height_m, glm::dvec2(0.0, 1.0));  // a sample's height is its value
  EXPECT_EQ(proposal.height_text(), "values are heights in metres: 12.5-87.2 m");
  // Floats within [0, 1] are normalised, as 16-bit samples are.
  EXPECT_FALSE(
      propose_new_level(ramp(65, 65, 0.1f, 0.9f, SampleFormat::kHalf), 1.0).values_are_metres);
}

TEST(HeightmapProposal, AFlatImageStaysAtZeroAndInsideTheHeightRange) {
  for (const double cell_m : {1.0, 1000.0}) {
    const HeightmapProposal proposal =
        propose_new_level(ramp(9, 9, 0.5f, 0.5f, SampleFormat::kUint8), cell_m);
    EXPECT_NEAR(proposal.height_m.x + (proposal.height_m.y - proposal.height_m.x) * 0.5, 0.0, 1e-6);
    EXPECT_GT(proposal.height_m.y, proposal.height_m.x);
    EXPECT_TRUE(schema::kHeightRangeM.contains(proposal.height_m.x)) << cell_m;
    EXPECT_TRUE(schema::kHeightRangeM.contains(proposal.height_m.y)) << cell_m;
  }
}

TEST(HeightmapProposal, AProposedLevelFromARealImageValidatesAndSaves) {
  ScratchDir dir;
  ASSERT_TRUE(write_heightmap(ramp(33, 17, 0.2f, 0.6f, SampleFormat::kUint16), dir / "hills.png",
                              "hills.png")
                  .ok());
  auto read = read_heightmap(dir / "hills.png", "hills.png");
  ASSERT_TRUE(read.ok()) << read.error().message();
  const HeightmapProposal proposal = propose_new_level(*read, kDefaultNewCellM);
  NewLevelOptions options;
  options.size_m = proposal.size_m;
  options.height_m = proposal.height_m;
  auto level = new_level_from_heightmap(std::move(*read), dir / "hills.png", options);
  ASSERT_TRUE(level.ok()) << level.error().message();
  EXPECT_EQ(level->terrain.size_m, glm::dvec2(32.0, 16.0));
  // The lowest column at 0 m, the highest at 32 / 8 = 4 m (16-bit rounding aside).
  EXPECT_NEAR(level->terrain.sample_height_m(0, 0), 0.0, 1e-3);
  EXPECT_NEAR(level->terrain.sample_height_m(32, 0), 4.0, 1e-3);
  Document document = Document::create_untitled(std::move(*level), SessionConfig{}, 0.0);
  ASSERT_TRUE(document.save_as(dir / "hills").ok());
  EXPECT_TRUE(load_level(dir / "hills").ok());
}

}  // namespace
}  // namespace tarn::editor
