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

// 1024 x 1024 m rolling plateau (about 30..50 m, 513 x 513 uint16 samples 2 m apart) with 144
// ponds ("Pond 1".."Pond 144") on a jittered 12 x 12 grid, every one at its own level (more
// than 5 cm from every other: each is its own reflection group), ids nearest first to the
// stretch of road the first 10 s of "drive" cross, so the level cut to its first N surfaces
// keeps the N the camera sees best. Cameras: "drive" (40 s north along the road at 20 m/s,
// 4 m up), "flyover" (25 s along the diagonal at 50 m/s, 60 m up) and "overview". Variant 0 is
// levels/many-ponds; other variants move the rolls and the ponds (other heights, other places).
Level make_many_ponds(int variant = 0);

// 512 x 512 m: a plain in the south, an east-west ridge across the middle (crest about 52 m,
// 30-40 m above the ground either side) and lower ground in the north; 7 ponds south of the
// ridge (ids 1..7) and 12 behind it (ids 8..19), each at its own level. Cameras: "climb" (36 s
// across the plain and up the ridge at 7.5 m/s, 2 m over the ground: the northern ponds are hidden
// until the eye nears the crest, then come into view) and "overview".
Level make_ridge();

}  // namespace tarn::levelgen
