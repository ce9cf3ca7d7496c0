#pragma once
// The big sample level, "Big Valley": a 4097² heightmap over 2048 m with 138 water surfaces
// (lakes, a chain of ponds down the valley, streams as stepped planar surfaces), props and
// camera paths. It is large (the heightmap alone is tens of megabytes), so it is generated at
// build time (`make big-level`, into build/levels/big-valley) and not committed.

#include "level/level.h"

namespace tarn::levelgen {

inline constexpr int kBigValleySamples = 4097;

// Deterministic: the same level, sample for sample, every run. `samples` per side resamples
// the same landscape (tarn-bench scale uses 513, 1025, 2049 and 4097); the water, props and
// cameras are the same at every size.
Level make_big_valley(int samples = kBigValleySamples);

}  // namespace tarn::levelgen
