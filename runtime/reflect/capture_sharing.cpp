#include "reflect/capture_sharing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tarn::reflect {

double focal_length_px(const glm::mat4& projection, int view_height_px) {
  // projection[1][1] = cot(fov_y / 2): half the view's height over the focal length.
  return 0.5 * static_cast<double>(projection[1][1]) * view_height_px;
}

double sharing_error_px(double height_difference_m, double distance_m, double focal_px) {
  if (!(distance_m > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 * std::abs(height_difference_m) / distance_m * focal_px;
}

std::vector<size_t> choose_capture_sources(std::span<const SharingCandidate> candidates,
                                           double share_px, double focal_px,
                                           float parallel_angle_deg) {
  std::vector<size_t> source(candidates.size());
  std::iota(source.begin(), source.end(), size_t{0});
  if (!(share_px > 0.0) || !(focal_px > 0.0)) return source;
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    if (candidates[x].nearest_m != candidates[y].nearest_m)
      return candidates[x].nearest_m < candidates[y].nearest_m;
    return candidates[x].id < candidates[y].id;
  });
  const double min_cos = std::cos(glm::radians(static_cast<double>(parallel_angle_deg)));
  std::vector<size_t> hosts;
  for (size_t g : order) {
    const SharingCandidate& c = candidates[g];
    const auto host = std::find_if(hosts.begin(), hosts.end(), [&](size_t h) {
      const SharingCandidate& other = candidates[h];
      if (!other.has_capture) return false;
      if (glm::dot(glm::vec3(c.plane), glm::vec3(other.plane)) < min_cos) return false;
      // Parallel unit normals: the planes' heights differ by the difference of their offsets.
      const double height_difference_m = static_cast<double>(c.plane.w - other.plane.w);
      return sharing_error_px(height_difference_m, c.nearest_m, focal_px) <= share_px;
    });
    if (host != hosts.end()) {
      source[g] = *host;
    } else {
      hosts.push_back(g);
    }
  }
  return source;
}

}  // namespace tarn::reflect
