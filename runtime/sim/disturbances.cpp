#include "sim/disturbances.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tarn::sim {

namespace {

constexpr float kFadedM = 1e-4f;
constexpr float kPi = std::numbers::pi_v<float>;

// Crest at the ring radius, troughs either side, zero one width away.
float ring_profile(float offset_m, float width_m) {
  if (std::abs(offset_m) >= width_m) return 0.0f;
  const float window = 0.5f * (1.0f + std::cos(kPi * offset_m / width_m));
  return window * std::cos(2.0f * kPi * offset_m / width_m);
}

float ripple_height(const Ripple& r, glm::vec2 point_m, double now_s) {
  const auto age = static_cast<float>(now_s - r.born_s);
  if (age < 0.0f) return 0.0f;
  const float radius = r.speed_m_s * age;
  const float distance = glm::length(point_m - r.centre_m);
  // Exponential decay in time, and a ring's energy spreads over its growing circumference.
  const float amplitude =
      r.amplitude_m * std::exp(-age / r.decay_s) / std::sqrt(1.0f + radius / r.width_m);
  return amplitude * ring_profile(distance - radius, r.width_m);
}

}  // namespace

void RippleLayer::add_wake(glm::vec2 from_m, glm::vec2 to_m, double t0_s, double t1_s,
                           const Ripple& style, float spacing_m) {
  const float length = glm::length(to_m - from_m);
  const int count = std::max(1, static_cast<int>(length / std::max(spacing_m, 0.05f)));
  for (int k = 0; k < count; ++k) {
    const float s = (static_cast<float>(k) + 0.5f) / static_cast<float>(count);
    Ripple r = style;
    r.centre_m = glm::mix(from_m, to_m, s);
    r.born_s = t0_s + (t1_s - t0_s) * s;
    ripples_.push_back(r);
  }
}

void RippleLayer::expire(double now_s) {
  std::erase_if(ripples_, [now_s](const Ripple& r) {
    return r.amplitude_m * std::exp(-static_cast<float>(now_s - r.born_s) / r.decay_s) < kFadedM;
  });
}

float RippleLayer::height_at(glm::vec2 point_m, double now_s) const {
  float sum = 0.0f;
  for (const Ripple& r : ripples_)
    sum += ripple_height(r, point_m, now_s);
  return sum;
}

void RippleLayer::accumulate(const HeightField& geometry, std::span<float> heights,
                             double now_s) const {
  const float h = geometry.params().cell_m;
  const glm::vec2 origin = geometry.origin_m();
  const int w = geometry.width();
  for (const Ripple& r : ripples_) {
    const auto age = static_cast<float>(now_s - r.born_s);
    if (age < 0.0f) continue;
    // Only the cells within one width of the ring can change.
    const float reach = r.speed_m_s * age + r.width_m;
    const int i0 = std::max(0, static_cast<int>((r.centre_m.x - reach - origin.x) / h));
    const int i1 = std::min(w - 1, static_cast<int>((r.centre_m.x + reach - origin.x) / h) + 1);
    const int j0 = std::max(0, static_cast<int>((r.centre_m.y - reach - origin.y) / h));
    const int j1 = std::min(geometry.height() - 1,
                            static_cast<int>((r.centre_m.y + reach - origin.y) / h) + 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (geometry.is_pinned(i, j)) continue;
        const glm::vec2 p = origin + glm::vec2(static_cast<float>(i), static_cast<float>(j)) * h;
        heights[static_cast<size_t>(j) * w + i] += ripple_height(r, p, now_s);
      }
    }
  }
}

FootprintCells footprint_cells(glm::vec2 origin_m, float cell_m, int width, int height,
                               const Footprint& fp) {
  const float radius = glm::length(fp.half_size_m) + 2.0f * cell_m;
  // Range-checked as floats: a footprint far off the grid must not wrap round as an int.
  const auto cell = [&](float world_m, float origin) {
    return std::clamp((world_m - origin) / cell_m, -1.0f, static_cast<float>(width + height));
  };
  FootprintCells cells;
  cells.i0 = std::max(1, static_cast<int>(cell(fp.centre_m.x - radius, origin_m.x)));
  cells.i1 = std::min(width - 2, static_cast<int>(cell(fp.centre_m.x + radius, origin_m.x)) + 1);
  cells.j0 = std::max(1, static_cast<int>(cell(fp.centre_m.y - radius, origin_m.y)));
  cells.j1 = std::min(height - 2, static_cast<int>(cell(fp.centre_m.y + radius, origin_m.y)) + 1);
  return cells;
}

void apply_footprint(HeightField& field, const Footprint& fp, float dt_s) {
  const float h = field.params().cell_m;
  const glm::vec2 origin = field.origin_m();
  const float c = std::cos(fp.yaw_rad), s = std::sin(fp.yaw_rad);
  // Local coordinates of a world point in the footprint's rectangle.
  auto local = [&](glm::vec2 p) {
    const glm::vec2 d = p - fp.centre_m;
    return glm::vec2(c * d.x + s * d.y, -s * d.x + c * d.y);
  };
  const glm::vec2 velocity_xz(fp.velocity_m_s.x, fp.velocity_m_s.z);
  const float speed = glm::length(velocity_xz);
  const glm::vec2 ahead = speed > 1e-4f ? velocity_xz / speed : glm::vec2(0.0f);
  const FootprintCells cells = footprint_cells(origin, h, field.width(), field.height(), fp);
  const int i0 = cells.i0, i1 = cells.i1, j0 = cells.j0, j1 = cells.j1;
  std::span<float> u = field.heights();

  // Water the object sweeps through this step: the horizontal motion pushes it down inside,
  // a downward vertical motion too.
  std::vector<std::pair<size_t, float>> pushed;
  std::vector<size_t> bow, rim;
  float removed = 0.0f;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      if (field.is_pinned(i, j)) continue;
      const glm::vec2 p = origin + glm::vec2(static_cast<float>(i), static_cast<float>(j)) * h;
      const glm::vec2 q = local(p);
      const size_t k = static_cast<size_t>(j) * field.width() + i;
      const bool inside = std::abs(q.x) <= fp.half_size_m.x && std::abs(q.y) <= fp.half_size_m.y;
      if (inside) {
        const float submerged = std::clamp(u[k] - fp.bottom_m, 0.0f, fp.top_m - fp.bottom_m);
        if (submerged <= 0.0f) continue;
        const float sweep = (speed + std::max(-fp.velocity_m_s.y, 0.0f)) * dt_s;
        const float dent = std::min(submerged, 0.5f * sweep * submerged / std::max(h, 1e-3f));
        pushed.emplace_back(k, dent);
        removed += dent;
      } else {
        // Just outside the rectangle: the rim, and the part of it the object moves towards,
        // the bow.
        const glm::vec2 edge = glm::abs(q) - fp.half_size_m;
        if (std::max(edge.x, edge.y) > 1.5f * h) continue;
        rim.push_back(k);
        if (speed > 1e-4f && glm::dot(p - fp.centre_m, ahead) > 0.0f) bow.push_back(k);
      }
    }
  }
  // The pushed-away volume goes ahead of the object, or all round it when it only sinks (or
  // its bow is shore); with nowhere to go, nothing is pushed, so volume is always conserved.
  const std::vector<size_t>& raised = bow.empty() ? rim : bow;
  if (raised.empty() || removed <= 0.0f) return;
  for (const auto& [k, dent] : pushed)
    u[k] -= dent;
  const float raise = removed / static_cast<float>(raised.size());
  for (size_t k : raised)
    u[k] += raise;
}

}  // namespace tarn::sim
