#include "level/terrain_simplify.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "level/terrain_grid.h"

namespace tarn {

namespace {

// The heightmap extended to a square of `size` = 2^k + 1 samples by repeating its last row and
// column; `real_*` are the heightmap's own sides.
class PaddedHeights {
 public:
  PaddedHeights(const Terrain& terrain) : terrain_(terrain) {
    real_w_ = terrain.heightmap.width;
    real_h_ = terrain.heightmap.height;
    size_ = 2;
    while (size_ < std::max(real_w_, real_h_))
      size_ = (size_ - 1) * 2 + 1;
    heights_.resize(static_cast<size_t>(real_w_) * real_h_);
    for (int j = 0; j < real_h_; ++j)
      for (int i = 0; i < real_w_; ++i)
        heights_[static_cast<size_t>(j) * real_w_ + i] = terrain.sample_height_m(i, j);
  }
  int size() const { return size_; }
  bool real(int i, int j) const { return i < real_w_ && j < real_h_; }
  int real_width() const { return real_w_; }
  int real_height() const { return real_h_; }
  double at(int i, int j) const {
    i = std::min(i, real_w_ - 1);
    j = std::min(j, real_h_ - 1);
    return heights_[static_cast<size_t>(j) * real_w_ + i];
  }

 private:
  const Terrain& terrain_;
  int real_w_ = 0, real_h_ = 0, size_ = 0;
  std::vector<double> heights_;
};

long long edge(glm::ivec2 a, glm::ivec2 b, glm::ivec2 p) {
  return static_cast<long long>(b.x - a.x) * (p.y - a.y) -
         static_cast<long long>(b.y - a.y) * (p.x - a.x);
}

// The largest vertical distance between a real sample inside or on triangle (a, b, c) and the
// triangle's plane through the three corners' heights.
double triangle_error_m(const PaddedHeights& heights, glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
  const long long area = edge(a, b, c);
  if (area == 0) return 0.0;
  const double ha = heights.at(a.x, a.y), hb = heights.at(b.x, b.y), hc = heights.at(c.x, c.y);
  const int min_i = std::min({a.x, b.x, c.x}),
            max_i = std::min(std::max({a.x, b.x, c.x}), heights.real_width() - 1);
  const int min_j = std::min({a.y, b.y, c.y}),
            max_j = std::min(std::max({a.y, b.y, c.y}), heights.real_height() - 1);
  double worst = 0.0;
  for (int j = min_j; j <= max_j; ++j) {
    for (int i = min_i; i <= max_i; ++i) {
      const glm::ivec2 p(i, j);
      const long long wa = edge(b, c, p), wb = edge(c, a, p), wc = edge(a, b, p);
      const bool inside =
          area > 0 ? (wa >= 0 && wb >= 0 && wc >= 0) : (wa <= 0 && wb <= 0 && wc <= 0);
      if (!inside) continue;
      const double plane = (ha * static_cast<double>(wa) + hb * static_cast<double>(wb) +
                            hc * static_cast<double>(wc)) /
                           static_cast<double>(area);
      worst = std::max(worst, std::abs(plane - heights.at(i, j)));
    }
  }
  return worst;
}

// A point where the mesh is clipped: on a segment between two grid points, with the height
// interpolated along it. Computed from the segment's ends in a fixed order, so two triangles
// sharing an edge get the very same point.
glm::dvec3 cut(glm::dvec3 p, glm::dvec3 q, int axis, double at) {
  if (std::make_pair(p.x, p.y) > std::make_pair(q.x, q.y)) std::swap(p, q);
  const double t = (at - p[axis]) / (q[axis] - p[axis]);
  glm::dvec3 r = p + (q - p) * t;
  r[axis] = at;
  return r;
}

// Sutherland-Hodgman against `grid[axis] <= limit`.
std::vector<glm::dvec3> clip(const std::vector<glm::dvec3>& polygon, int axis, double limit) {
  std::vector<glm::dvec3> out;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const glm::dvec3& p = polygon[k];
    const glm::dvec3& q = polygon[(k + 1) % polygon.size()];
    const bool p_in = p[axis] <= limit, q_in = q[axis] <= limit;
    if (p_in) out.push_back(p);
    if (p_in != q_in) out.push_back(cut(p, q, axis, limit));
  }
  return out;
}

}  // namespace

SimplifiedTerrain simplify_terrain(const Terrain& terrain, double max_error_m) {
  const PaddedHeights heights(terrain);
  const int size = heights.size();
  const int tile = size - 1;
  // errors[vertex]: the largest error of any triangle whose long edge's midpoint it is, and of
  // every triangle below those in the hierarchy (Martini's accumulation), so a vertex is needed
  // exactly when some triangle on its side of the hierarchy misses a sample by more than the
  // bound.
  std::vector<double> errors(static_cast<size_t>(size) * size, 0.0);
  const long long smallest = static_cast<long long>(tile) * tile;
  const long long triangles = smallest * 2 - 2;
  const long long last_level = triangles - smallest;
  for (long long t = triangles - 1; t >= 0; --t) {
    // Triangle t's corners: a, b the ends of its long edge, c the right angle.
    long long id = t + 2;
    glm::ivec2 a(0), b(0), c(0);
    if (id & 1) {
      b = glm::ivec2(tile, tile);
      c = glm::ivec2(tile, 0);
    } else {
      a = glm::ivec2(tile, tile);
      c = glm::ivec2(0, tile);
    }
    while ((id >>= 1) > 1) {
      const glm::ivec2 m = (a + b) / 2;
      if (id & 1) {
        b = a;
        a = c;
      } else {
        a = b;
        b = c;
      }
      c = m;
    }
    const glm::ivec2 m = (a + b) / 2;
    double& error = errors[static_cast<size_t>(m.y) * size + m.x];
    error = std::max(error, triangle_error_m(heights, a, b, c));
    // The smallest triangles of the hierarchy (legs of 2 samples' diagonal) have one sample
    // inside, their long edge's midpoint, and no children.
    if (t < last_level) {
      const glm::ivec2 left = (a + c) / 2, right = (b + c) / 2;
      error = std::max({error, errors[static_cast<size_t>(left.y) * size + left.x],
                        errors[static_cast<size_t>(right.y) * size + right.x]});
    }
  }

  // Emit the triangles, in grid coordinates, clipped to the real grid.
  SimplifiedTerrain mesh;
  std::map<std::pair<double, double>, uint32_t> vertex_of;
  auto vertex = [&](const glm::dvec3& p) {
    auto [it, inserted] =
        vertex_of.emplace(std::make_pair(p.x, p.y), static_cast<uint32_t>(mesh.grid_points.size()));
    if (inserted) mesh.grid_points.push_back(p);
    return it->second;
  };
  const double last_i = heights.real_width() - 1, last_j = heights.real_height() - 1;
  auto emit = [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
    auto point = [&](glm::ivec2 g) { return glm::dvec3(g.x, g.y, heights.at(g.x, g.y)); };
    std::vector<glm::dvec3> polygon = {point(a), point(b), point(c)};
    polygon = clip(clip(polygon, 0, last_i), 1, last_j);
    if (polygon.size() < 3) return;
    // Counter-clockwise seen from +Y: in (x, z) = (i, j) that is clockwise in the plane.
    const glm::dvec3 e1 = polygon[1] - polygon[0], e2 = polygon[2] - polygon[0];
    if (e1.x * e2.y - e1.y * e2.x > 0.0) std::reverse(polygon.begin(), polygon.end());
    const uint32_t first = vertex(polygon[0]);
    for (size_t k = 1; k + 1 < polygon.size(); ++k) {
      const uint32_t v1 = vertex(polygon[k]), v2 = vertex(polygon[k + 1]);
      if (v1 == first || v2 == first || v1 == v2) continue;
      mesh.indices.insert(mesh.indices.end(), {first, v1, v2});
    }
  };
  // Iterative, so a large grid cannot exhaust the stack.
  struct Pending {
    glm::ivec2 a, b, c;
  };
  std::vector<Pending> stack = {{{0, 0}, {tile, tile}, {tile, 0}},
                                {{tile, tile}, {0, 0}, {0, tile}}};
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    const glm::ivec2 m = (p.a + p.b) / 2;
    const bool splittable = std::abs(p.a.x - p.c.x) + std::abs(p.a.y - p.c.y) > 1;
    if (splittable && errors[static_cast<size_t>(m.y) * size + m.x] > max_error_m) {
      stack.push_back({p.c, p.a, m});
      stack.push_back({p.b, p.c, m});
    } else {
      emit(p.a, p.b, p.c);
    }
  }
  return mesh;
}

glm::dvec3 grid_point_position_m(const Terrain& terrain, const glm::dvec3& grid_point) {
  const glm::dvec2 spacing = sample_spacing_m(terrain);
  return {grid_point.x * spacing.x, grid_point.z, grid_point.y * spacing.y};
}

}  // namespace tarn
