#include "render/detail_normal_map.h"

#include <cmath>

#include "core/integer_hash.h"

namespace tarn::render {

namespace {

uint32_t hash(uint32_t x, uint32_t y, uint32_t seed) {
  return mix_bits(x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu);
}

// One of eight unit gradients, picked by the lattice point's hash.
glm::vec2 gradient(int x, int y, int period, uint32_t seed) {
  static const glm::vec2 kGradients[8] = {
      {1.0f, 0.0f},       {-1.0f, 0.0f},       {0.0f, 1.0f},        {0.0f, -1.0f},
      {0.7071f, 0.7071f}, {-0.7071f, 0.7071f}, {0.7071f, -0.7071f}, {-0.7071f, -0.7071f}};
  const auto wrap = [period](int v) {
    return static_cast<uint32_t>(((v % period) + period) % period);
  };
  return kGradients[hash(wrap(x), wrap(y), seed) & 7u];
}

float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// Perlin gradient noise at p (lattice units), periodic with `period` lattice cells.
float periodic_perlin(glm::vec2 p, int period, uint32_t seed) {
  const int x0 = static_cast<int>(std::floor(p.x));
  const int y0 = static_cast<int>(std::floor(p.y));
  const glm::vec2 f = p - glm::vec2(x0, y0);
  auto corner = [&](int dx, int dy) {
    return glm::dot(gradient(x0 + dx, y0 + dy, period, seed), f - glm::vec2(dx, dy));
  };
  const float u = fade(f.x), v = fade(f.y);
  const float bottom = corner(0, 0) + (corner(1, 0) - corner(0, 0)) * u;
  const float top = corner(0, 1) + (corner(1, 1) - corner(0, 1)) * u;
  return bottom + (top - bottom) * v;
}

}  // namespace

std::vector<float> build_detail_heights(const DetailNoiseSpec& spec) {
  std::vector<float> heights(static_cast<size_t>(spec.size) * spec.size, 0.0f);
  for (int j = 0; j < spec.size; ++j) {
    for (int i = 0; i < spec.size; ++i) {
      float sum = 0.0f, amplitude = 1.0f;
      int period = spec.base_period;
      for (int octave = 0; octave < spec.octaves; ++octave) {
        const glm::vec2 p =
            glm::vec2(i, j) * (static_cast<float>(period) / static_cast<float>(spec.size));
        sum += amplitude * periodic_perlin(p, period, spec.seed + static_cast<uint32_t>(octave));
        amplitude *= 0.5f;
        period *= 2;
      }
      heights[static_cast<size_t>(j) * spec.size + i] = sum;
    }
  }
  return heights;
}

std::vector<glm::vec2> build_detail_slopes(const DetailNoiseSpec& spec) {
  const std::vector<float> h = build_detail_heights(spec);
  const int n = spec.size;
  auto at = [&](int i, int j) { return h[static_cast<size_t>((j + n) % n) * n + (i + n) % n]; };
  std::vector<glm::vec2> slopes(h.size());
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      slopes[static_cast<size_t>(j) * n + i] = {(at(i + 1, j) - at(i - 1, j)) * 0.5f,
                                                (at(i, j + 1) - at(i, j - 1)) * 0.5f};
    }
  }
  // Unit RMS per component: the shader's layer strengths are then the typical tilt.
  double sum_squares = 0.0;
  for (const glm::vec2& s : slopes)
    sum_squares += double(s.x) * s.x + double(s.y) * s.y;
  const auto scale =
      static_cast<float>(1.0 / std::sqrt(sum_squares / (2.0 * static_cast<double>(slopes.size()))));
  for (glm::vec2& s : slopes)
    s *= scale;
  return slopes;
}

gl::Texture make_detail_slope_texture(const DetailNoiseSpec& spec) {
  const std::vector<glm::vec2> slopes = build_detail_slopes(spec);
  const int levels = static_cast<int>(std::floor(std::log2(static_cast<float>(spec.size)))) + 1;
  gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), levels, GL_RG16F, spec.size, spec.size);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture.get(), 0, 0, 0, spec.size, spec.size, GL_RG, GL_FLOAT, slopes.data());
  glGenerateTextureMipmap(texture.get());
  glTextureParameteri(texture.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

}  // namespace tarn::render
