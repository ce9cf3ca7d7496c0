#include "sim/caustics.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace tarn::sim {

glm::vec3 refract_into_water(glm::vec3 incident, glm::vec3 normal) {
  const float eta = 1.0f / kWaterRefractiveIndex;
  const float cos_i = glm::dot(normal, incident);
  const float k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
  if (k < 0.0f) return glm::vec3(0.0f);
  return eta * incident - (eta * cos_i + std::sqrt(k)) * normal;
}

glm::vec2 still_shift_per_m(glm::vec3 towards_sun) {
  const glm::vec3 t = refract_into_water(-towards_sun, glm::vec3(0.0f, 1.0f, 0.0f));
  return glm::vec2(t.x, t.z) / std::max(-t.y, 1e-3f);
}

glm::vec2 caustic_offset_m(glm::vec3 normal, float height_m, const CausticsSplat& splat) {
  const glm::vec3 t = refract_into_water(-splat.towards_sun, normal);
  // The ray leaves the vertex at height_m and goes down to the bed at -depth_m.
  const float down_m = std::max(height_m + splat.depth_m, 0.0f);
  const glm::vec2 landed = glm::vec2(t.x, t.z) * (down_m / std::max(-t.y, 1e-3f));
  return landed - still_shift_per_m(splat.towards_sun) * splat.depth_m;
}

double LightMap::sum() const {
  double total = 0.0;
  for (float t : texels)
    total += t;
  return total;
}

namespace {

// Twice the signed area of (a, b, c).
float edge(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether p lies on the inner side of edge a -> b of a triangle wound with positive area. A
// centre exactly on the edge counts for one of the two triangles sharing it (each sees the
// edge the other way round), as a rasteriser's fill rule has it.
bool covers(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
  const float e = edge(a, b, p);
  if (e != 0.0f) return e > 0.0f;
  const glm::vec2 d = b - a;
  return d.y > 0.0f || (d.y == 0.0f && d.x < 0.0f);
}

// Adds `intensity` to every texel whose centre lies in triangle (a, b, c) (texel units).
void fill_triangle(LightMap& map, glm::vec2 a, glm::vec2 b, glm::vec2 c, float intensity) {
  const float area2 = edge(a, b, c);
  if (area2 == 0.0f) return;
  if (area2 < 0.0f) std::swap(b, c);  // folded over: count it the same way round
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
  const int x1 = std::min(map.width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
  const int y1 = std::min(map.height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 p(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
      if (covers(a, b, p) && covers(b, c, p) && covers(c, a, p))
        map.texels[static_cast<size_t>(y) * map.width + x] += intensity;
    }
  }
}

}  // namespace

LightMap splat_caustics(std::span<const float> heights, int width, int height, float cell_m,
                        const CausticsSplat& splat) {
  const int tpc = splat.texels_per_cell;
  LightMap map{width * tpc, height * tpc,
               std::vector<float>(static_cast<size_t>(width) * tpc * height * tpc, 0.0f)};
  const auto h = [&](int i, int j) {
    i = std::clamp(i, 0, width - 1);
    j = std::clamp(j, 0, height - 1);
    return heights[static_cast<size_t>(j) * width + i];
  };
  // Each vertex's landing point in texels.
  std::vector<glm::vec2> landed(static_cast<size_t>(width) * height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const glm::vec3 normal = glm::normalize(
          glm::vec3(h(i - 1, j) - h(i + 1, j), 2.0f * cell_m, h(i, j - 1) - h(i, j + 1)));
      const glm::vec2 offset_cells = caustic_offset_m(normal, h(i, j), splat) / cell_m;
      landed[static_cast<size_t>(j) * width + i] =
          (glm::vec2(static_cast<float>(i), static_cast<float>(j)) + 0.5f + offset_cells) *
          static_cast<float>(tpc);
    }
  }
  const float still_area = 0.5f * static_cast<float>(tpc * tpc);
  for (int j = 0; j + 1 < height; ++j) {
    for (int i = 0; i + 1 < width; ++i) {
      const size_t v = static_cast<size_t>(j) * width + i, below = v + width;
      // The water grid's two triangles per quad (render/water_renderer.cpp).
      for (const auto& [a, b, c] : {std::array<size_t, 3>{v, below, v + 1},
                                    std::array<size_t, 3>{v + 1, below, below + 1}}) {
        const float area = 0.5f * std::abs(edge(landed[a], landed[b], landed[c]));
        if (area > 0.0f) fill_triangle(map, landed[a], landed[b], landed[c], still_area / area);
      }
    }
  }
  return map;
}

double still_light_sum(int width, int height, int texels_per_cell) {
  return static_cast<double>(width - 1) * (height - 1) * texels_per_cell * texels_per_cell;
}

}  // namespace tarn::sim
