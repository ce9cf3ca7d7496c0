#pragma once
// The level's images through OpenImageIO: the heightmap in any format it reads (PNG 8/16-bit,
// EXR, TIFF, ...), the water mask as a single-channel 16-bit image. Sizes are checked from
// the header before any pixel memory is allocated.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "level/level.h"

namespace tarn {

// `shown` is the path as messages print it. Multi-channel heightmaps use their first channel.
Result<Heightmap> read_heightmap(const std::filesystem::path& path, const std::string& shown);
Result<WaterMask> read_water_mask(const std::filesystem::path& path, const std::string& shown);
// A two-channel (grey+alpha) 8- or 16-bit PNG, decoded to m/s with schema::flow_from_stored.
Result<FlowMap> read_flow_map(const std::filesystem::path& path, const std::string& shown);

// Write to `temp`, choosing the file format from `final_name`'s extension.
Status write_heightmap(const Heightmap& heightmap, const std::filesystem::path& temp,
                       const std::string& final_name);
Status write_water_mask(const WaterMask& mask, const std::filesystem::path& temp,
                        const std::string& final_name);
// In the sample type the map was read with (schema::flow_to_stored).
Status write_flow_map(const FlowMap& flow, const std::filesystem::path& temp,
                      const std::string& final_name);

}  // namespace tarn
