#include "model/heightmap_proposal.h"

#include <algorithm>
#include <cstdio>

namespace tarn::editor {

namespace {

// An image spanning less of its scale than this is stretched no further (an image of one value
// would otherwise be stretched without end): at most 256 times the relief over the full scale.
constexpr double kMinSpread = 1.0 / 256.0;

}  // namespace

HeightmapProposal with_cell_size(HeightmapProposal proposal, double cell_m) {
  proposal.cell_m = cell_m;
  proposal.size_m = {(proposal.width_samples - 1) * cell_m, (proposal.height_samples - 1) * cell_m};
  return proposal;
}

HeightmapProposal propose_new_level(const Heightmap& heightmap, double cell_m) {
  HeightmapProposal proposal;
  proposal.width_samples = heightmap.width;
  proposal.height_samples = heightmap.height;
  proposal = with_cell_size(proposal, cell_m);
  if (!heightmap.values.empty()) {
    const auto [lowest, highest] =
        std::minmax_element(heightmap.values.begin(), heightmap.values.end());
    proposal.lowest_value = *lowest;
    proposal.highest_value = *highest;
  }
  const bool floats =
      heightmap.format == SampleFormat::kHalf || heightmap.format == SampleFormat::kFloat;
  proposal.values_are_metres =
      floats && (proposal.lowest_value < 0.0f || proposal.highest_value > 1.0f);
  if (proposal.values_are_metres) {
    proposal.height_m = {0.0, 1.0};
    return proposal;
  }
  const double relief_m = kReliefPerSide * std::max(proposal.size_m.x, proposal.size_m.y);
  const double spread = proposal.highest_value - proposal.lowest_value;
  // Metres per unit of sample value: the image's spread becomes the relief, and black and white
  // stay within the heights a level may hold.
  const double span_m =
      std::min(relief_m / std::max(spread, kMinSpread), schema::kHeightRangeM.max);
  proposal.height_m.x = -proposal.lowest_value * span_m;
  proposal.height_m.y = proposal.height_m.x + span_m;
  return proposal;
}

std::string HeightmapProposal::size_text() const {
  char text[160];
  std::snprintf(text, sizeof text, "%d \u00d7 %d samples, %.2f m apart = %.1f \u00d7 %.1f m",
                width_samples, height_samples, cell_m, size_m.x, size_m.y);
  return text;
}

std::string HeightmapProposal::height_text() const {
  char text[160];
  if (values_are_metres) {
    std::snprintf(text, sizeof text, "values are heights in metres: %.1f-%.1f m", lowest_value,
                  highest_value);
  } else {
    const double low_m = height_m.x + (height_m.y - height_m.x) * lowest_value;
    const double high_m = height_m.x + (height_m.y - height_m.x) * highest_value;
    std::snprintf(text, sizeof text, "values %.3f-%.3f of full scale: ground %.1f-%.1f m",
                  lowest_value, highest_value, low_m, high_m);
  }
  return text;
}

}  // namespace tarn::editor
