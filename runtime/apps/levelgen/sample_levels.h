#pragma once
// The sample levels under levels/, built in memory from a fixed recipe: integer-hashed
// gradient noise, carved basins and hand-placed water features. Building a level twice gives
// identical data, so the committed images are reproducible output, not hand-made art.
//
// Every water feature is checked while it is built: its basin is closed (the flood fill from
// its centre never reaches the edge of its own neighbourhood), its footprint is at least
// kMinFootprintSamples, and no sample belongs to two surfaces. Camera paths are sampled and
// checked to stay above the terrain. A broken recipe throws std::logic_error naming the
// feature or camera; the level itself is not validated here (save_level does that).

#include "level/level.h"

namespace tarn::levelgen {

inline constexpr int kMinFootprintSamples = 20;

// 512 x 512 m of rolling hills (0..80 m, 513 x 513 uint16 samples) with three lakes at
// different altitudes: "Upper lake" (id 1), "Lower lake" (id 2) and a small high "Tarn"
// (id 3). Cameras: "flyby" (about 20 s around the lakes), "overview" and "harbour". Props in
// the lower lake (sample_props.h): a jetty, rocks, a floating crate and a boat on a path.
Level make_twin_lakes();

// 256 x 256 m golf-course slope (0..60 m, 257 x 257 uint16 samples) descending along +z in
// four terraces, with 20 ponds ("Pond 1".."Pond 20", ids 1..20) and 4 stream pieces
// ("Stream 1".."Stream 4", ids 21..24), each at its own level. Cameras: "walk" (about 20 s
// down the slope) and "overview". Graded schedule, 4 captures per frame.
Level make_terraces();

}  // namespace tarn::levelgen
