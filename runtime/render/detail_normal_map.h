#pragma once
// The water's small ripples: a tileable fBm (Perlin gradient noise) height field, stored as
// its slopes. The water shader samples it in several layers that move at different speeds
// and repeat at prime-ratio scales, so no repeat lines up with another (2008 §3.4.1).

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_objects.h"

namespace tarn::render {

struct DetailNoiseSpec {
  int size = 256;        // texels per side; the tile repeats exactly after this many
  int base_period = 4;   // gradient-lattice cells across the tile in the first octave
  int octaves = 5;       // each doubles the lattice and halves the amplitude
  uint32_t seed = 1237;  // integer hashing only: the same spec gives the same bytes anywhere
};

// Height (unit amplitude at the first octave) per texel, row-major, periodic in both axes.
std::vector<float> build_detail_heights(const DetailNoiseSpec& spec);
// d(height)/d(texel) along x and z by periodic central differences, scaled to unit RMS,
// row-major.
std::vector<glm::vec2> build_detail_slopes(const DetailNoiseSpec& spec);

// The slopes as a mipmapped, repeating RG16F texture.
gl::Texture make_detail_slope_texture(const DetailNoiseSpec& spec = {});

}  // namespace tarn::render
