#pragma once
// Integer hashing for deterministic noise: the same bits on every machine, unlike anything
// built on libm, so generated levels, props and the water's detail texture are reproducible.

#include <cstdint>

namespace tarn {

// "lowbias32" finaliser (Wellons' hash prospector): every input bit flips about half the
// output bits, which is what a lattice hash needs.
constexpr uint32_t mix_bits(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}

}  // namespace tarn
