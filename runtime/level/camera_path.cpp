#include "level/camera_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace tarn {

namespace {

// Uniform Catmull-Rom between p1 and p2 at s in [0, 1]; passes through every key exactly.
glm::dvec3 catmull_rom(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, glm::dvec3 p3, double s) {
  const double s2 = s * s;
  const double s3 = s2 * s;
  return 0.5 * ((2.0 * p1) + (-p0 + p2) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * s2 +
                (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * s3);
}

}  // namespace

double camera_path_duration_s(const CameraPath& path) {
  assert(!path.keys.empty());
  return path.keys.back().t_s - path.keys.front().t_s;
}

CameraPose sample_camera_path(const CameraPath& path, double t_s) {
  assert(!path.keys.empty());
  const auto& keys = path.keys;
  const int n = static_cast<int>(keys.size());
  const double t0 = keys.front().t_s;
  const double duration = camera_path_duration_s(path);
  if (path.loop && duration > 0.0) {
    t_s = t0 + std::fmod(std::fmod(t_s - t0, duration) + duration, duration);
  }
  if (n == 1 || t_s <= t0) return {keys.front().position_m, keys.front().look_at_m};
  if (t_s >= keys.back().t_s) return {keys.back().position_m, keys.back().look_at_m};

  // Segment k spans keys[k] .. keys[k + 1].
  auto upper = std::upper_bound(keys.begin(), keys.end(), t_s,
                                [](double t, const CameraKey& key) { return t < key.t_s; });
  const int k = static_cast<int>(upper - keys.begin()) - 1;
  const double s = (t_s - keys[k].t_s) / (keys[k + 1].t_s - keys[k].t_s);

  // Neighbours for the tangents: on a loop they wrap (the last key repeats the first); at the
  // ends of an open path a phantom key mirrors the second one through the end key, so evenly
  // spaced keys on a line give uniform motion right up to the ends.
  auto neighbour = [&](int index, int inner, int end) -> CameraPose {
    if (path.loop) {
      const CameraKey& key = keys[((index % (n - 1)) + (n - 1)) % (n - 1)];
      return {key.position_m, key.look_at_m};
    }
    if (index >= 0 && index < n) return {keys[index].position_m, keys[index].look_at_m};
    return {2.0 * keys[end].position_m - keys[inner].position_m,
            2.0 * keys[end].look_at_m - keys[inner].look_at_m};
  };
  const CameraPose a = neighbour(k - 1, 1, 0);
  const CameraKey& b = keys[k];
  const CameraKey& c = keys[k + 1];
  const CameraPose d = neighbour(k + 2, n - 2, n - 1);
  return {catmull_rom(a.position_m, b.position_m, c.position_m, d.position_m, s),
          catmull_rom(a.look_at_m, b.look_at_m, c.look_at_m, d.look_at_m, s)};
}

}  // namespace tarn
