#pragma once
// The big sample level, "Big Valley": a 4097² heightmap over 2048 m with 138 water surfaces
// (lakes, a chain of ponds down the valley, streams as stepped planar surfaces), props and
// camera paths. It is large (the heightmap alone is tens of megabytes), so it is generated at
// build time (`make big-level`, into build/levels/big-valley) and not committed.

#include "level/level.h"

namespace tarn::levelgen {

inline constexpr int kBigValleySamples = 4097;
inline constexpr int kBigValleySurfaces = 138;  // the lakes, ponds and streams

// Deterministic: the same level, sample for sample, every run. `samples` per side resamples
// the same landscape (tarn-bench scale uses 513, 1025, 2049 and 4097); the water, props and
// cameras are the same at every size. `surfaces` above kBigValleySurfaces (up to the level
// format's 256) adds small hill tarns on the valley sides, ids 139 on, so tarn-bench scale
// can sweep up to 256 surfaces over the same landscape; the first 138 stay as they are.
Level make_big_valley(int samples = kBigValleySamples, int surfaces = kBigValleySurfaces);

}  // namespace tarn::levelgen
