#include "sim/prop_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "level/camera_path.h"
#include "sim/surface_domain.h"

namespace tarn::sim {

namespace {

constexpr float kNoWaterY = -std::numeric_limits<float>::infinity();

// Whether the cell nearest to point_xz_m is free water of `field`.
bool free_at(const HeightField& field, glm::vec2 point_xz_m) {
  const glm::vec2 g = (point_xz_m - field.origin_m()) / field.params().cell_m;
  if (!(g.x >= -0.5f && g.y >= -0.5f && g.x < static_cast<float>(field.width()) - 0.5f &&
        g.y < static_cast<float>(field.height()) - 0.5f)) {
    return false;
  }
  return !field.is_pinned(static_cast<int>(std::lround(g.x)), static_cast<int>(std::lround(g.y)));
}

SurfaceWater* water_under(std::span<SurfaceWater> surfaces, glm::vec2 point_xz_m) {
  for (SurfaceWater& s : surfaces) {
    if (s.field != nullptr && free_at(*s.field, point_xz_m)) return &s;
  }
  return nullptr;
}

class NoWater : public WaterQuery {
 public:
  WaterSample at(glm::vec2) const override { return {kNoWaterY, glm::vec3(0.0f)}; }
};

// A prop path as a camera path whose look-at points are unused, so both share one sampler.
CameraPath as_camera_path(const PropPath& path) {
  CameraPath camera;
  camera.loop = path.loop;
  for (const PropPathKey& k : path.keys) {
    camera.keys.push_back({k.t_s, k.position_m, k.position_m + glm::dvec3(0.0, 0.0, 1.0)});
  }
  return camera;
}

glm::vec3 path_position(const PropPath& path, double t_s) {
  return glm::vec3(sample_camera_path(as_camera_path(path), t_s).position_m);
}

glm::quat yaw_rotation(float yaw_rad) {
  return glm::angleAxis(yaw_rad, glm::vec3(0, 1, 0));
}

std::array<glm::vec3, 8> box_corners(const RigidBody& body, glm::vec3 half) {
  std::array<glm::vec3, 8> corners;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 sign((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f);
    corners[k] = body.to_world(sign * half);
  }
  return corners;
}

}  // namespace

WaterSample SurfaceWaterQuery::at(glm::vec2 p) const {
  if (water_.field == nullptr || !free_at(*water_.field, p)) return {kNoWaterY, glm::vec3(0.0f)};
  const HeightField& f = *water_.field;
  float y = water_.level_m + f.height_at(p);
  if (water_.ripples != nullptr) y += water_.ripples->height_at(p, now_s_);
  // The surface's vertical speed at the nearest cell: water rising under a floater lifts it.
  const glm::vec2 g = (p - f.origin_m()) / f.params().cell_m;
  const int i = std::clamp(static_cast<int>(std::lround(g.x)), 0, f.width() - 1);
  const int j = std::clamp(static_cast<int>(std::lround(g.y)), 0, f.height() - 1);
  const float v = f.velocities()[static_cast<size_t>(j) * f.width() + i];
  return {y, glm::vec3(0.0f, v, 0.0f)};
}

PropMotion::PropMotion(const Level& level, std::vector<std::optional<PropShape>> shapes)
    : terrain_(&level.terrain) {
  props_.resize(level.props.size());
  for (size_t i = 0; i < level.props.size(); ++i) {
    const Prop& prop = level.props[i];
    MovingProp& p = props_[i];
    if (i >= shapes.size() || !shapes[i]) continue;
    p.present = true;
    p.floating = prop.floating;
    p.obstacle = prop.obstacle;
    p.on_path = !prop.path.keys.empty();
    p.path = prop.path;
    p.scale = static_cast<float>(prop.scale);
    const glm::vec3 lo = shapes[i]->bounds_min_m * p.scale;
    const glm::vec3 hi = shapes[i]->bounds_max_m * p.scale;
    p.box_centre_m = 0.5f * (lo + hi);
    // A flat asset (a decal, a single quad) still gets a thin box to float with.
    p.half_extents_m = glm::max(0.5f * (hi - lo), glm::vec3(0.01f));
    const glm::vec3 size = 2.0f * p.half_extents_m;
    p.volume_m3 = size.x * size.y * size.z;
    // About four floaters along the longer horizontal side, two at least along each, two
    // layers: enough for pitch and roll, few enough to be cheap.
    const float spacing = std::max(size.x, size.z) / 4.0f;
    const glm::ivec3 counts(std::clamp(static_cast<int>(std::lround(size.x / spacing)), 2, 4), 2,
                            std::clamp(static_cast<int>(std::lround(size.z / spacing)), 2, 4));
    p.floaters = spread_floaters_in_box(glm::vec3(0.0f), p.half_extents_m, counts);
    p.body = make_box_body(p.half_extents_m, static_cast<float>(prop.density_kg_m3));
    const float yaw = glm::radians(static_cast<float>(prop.yaw_deg));
    p.body.orientation = yaw_rotation(yaw);
    const glm::vec3 origin =
        p.on_path ? path_position(p.path, p.path.keys.front().t_s) : glm::vec3(prop.position_m);
    p.body.position_m = origin + p.body.orientation * p.box_centre_m;
    if (p.on_path) follow_path(p, p.path.keys.front().t_s, 0.0f);
  }
}

std::vector<ObstacleBox> PropMotion::obstacle_boxes(std::span<const SurfaceWater> surfaces) const {
  std::vector<ObstacleBox> boxes;
  for (size_t i = 0; i < props_.size(); ++i) {
    const MovingProp& p = props_[i];
    if (!p.present || !p.obstacle) continue;
    const glm::vec2 extent = vertical_extent_m(i);
    const glm::vec3 x_axis = p.body.orientation * glm::vec3(1, 0, 0);
    const float yaw_xz = std::atan2(x_axis.z, x_axis.x);
    for (size_t k = 0; k < surfaces.size(); ++k) {
      const SurfaceWater& s = surfaces[k];
      if (s.field == nullptr || extent.x > s.level_m || extent.y < s.level_m) continue;
      boxes.push_back({k, glm::vec2(p.body.position_m.x, p.body.position_m.z),
                       glm::vec2(p.half_extents_m.x, p.half_extents_m.z), yaw_xz});
    }
  }
  return boxes;
}

int PropMotion::pin_obstacles(std::span<SurfaceWater> surfaces) const {
  int pinned = 0;
  for (const ObstacleBox& box : obstacle_boxes(surfaces)) {
    SurfaceWater& s = surfaces[box.surface];
    if (!s.accepts_disturbances) continue;
    pinned += pin_obstacle(*s.field, box.centre_m, box.half_size_m, box.yaw_rad);
  }
  return pinned;
}

glm::mat4 PropMotion::model_matrix(size_t prop) const {
  const MovingProp& p = props_[prop];
  // Body frame: centred on the box; the asset's origin sits at -box_centre from it.
  return glm::translate(glm::mat4(1.0f), p.body.position_m) * glm::mat4_cast(p.body.orientation) *
         glm::translate(glm::mat4(1.0f), -p.box_centre_m) *
         glm::scale(glm::mat4(1.0f), glm::vec3(p.scale));
}

glm::vec2 PropMotion::vertical_extent_m(size_t prop) const {
  const MovingProp& p = props_[prop];
  glm::vec2 extent(std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest());
  for (const glm::vec3& c : box_corners(p.body, p.half_extents_m)) {
    extent = glm::vec2(std::min(extent.x, c.y), std::max(extent.y, c.y));
  }
  return extent;
}

void PropMotion::follow_path(MovingProp& p, double t_s, float dt_s) const {
  // Heading from the path's direction a little either side of t_s.
  constexpr double kLookS = 0.05;
  const glm::vec3 ahead = path_position(p.path, t_s + kLookS);
  const glm::vec3 behind = path_position(p.path, t_s - kLookS);
  const glm::vec3 origin = path_position(p.path, t_s);
  const glm::vec2 direction(ahead.x - behind.x, ahead.z - behind.z);
  if (glm::length(direction) > 1e-5f) {
    // The asset's +X points along the path (right-handed yaw about +Y: +X turns towards -Z).
    p.body.orientation = yaw_rotation(std::atan2(-direction.y, direction.x));
  }
  p.body.angular_velocity_rad_s = glm::vec3(0.0f);
  const glm::vec3 centre = origin + p.body.orientation * p.box_centre_m;
  const glm::vec3 previous = p.body.position_m;
  if (p.floating) {
    // The path steers in x and z; buoyancy keeps the height.
    p.body.position_m.x = centre.x;
    p.body.position_m.z = centre.z;
  } else {
    p.body.position_m = centre;
  }
  if (dt_s > 0.0f) {
    const glm::vec3 v = (p.body.position_m - previous) / dt_s;
    p.body.velocity_m_s = p.floating ? glm::vec3(v.x, p.body.velocity_m_s.y, v.z) : v;
  }
}

void PropMotion::rest_on_terrain(MovingProp& p) const {
  if (terrain_->heightmap.width < 2 || terrain_->heightmap.height < 2) return;
  // A body that has left the numbers (a diverged step) has no ground under it to rest on.
  const glm::vec3& at = p.body.position_m;
  if (!std::isfinite(at.x) || !std::isfinite(at.y) || !std::isfinite(at.z)) return;
  const float ground =
      static_cast<float>(terrain_->height_at_m(p.body.position_m.x, p.body.position_m.z));
  const float bottom = vertical_extent_m(static_cast<size_t>(&p - props_.data())).x;
  if (bottom >= ground) return;
  // Sunk to the bed (or dropped on land): it stops there, sliding and turning to a halt.
  p.body.position_m.y += ground - bottom;
  p.body.velocity_m_s =
      glm::vec3(0.5f * p.body.velocity_m_s.x, std::max(0.0f, p.body.velocity_m_s.y),
                0.5f * p.body.velocity_m_s.z);
  p.body.angular_velocity_rad_s *= 0.5f;
}

void PropMotion::disturb(const MovingProp& p, SurfaceWater& water, glm::vec2 previous_xz_m,
                         double now_s, float dt_s) const {
  const glm::vec2 extent = vertical_extent_m(static_cast<size_t>(&p - props_.data()));
  Footprint fp;
  fp.centre_m = glm::vec2(p.body.position_m.x, p.body.position_m.z);
  fp.half_size_m = glm::vec2(p.half_extents_m.x, p.half_extents_m.z);
  const glm::vec3 x_axis = p.body.orientation * glm::vec3(1, 0, 0);
  fp.yaw_rad = std::atan2(x_axis.z, x_axis.x);
  fp.bottom_m = extent.x - water.level_m;
  fp.top_m = extent.y - water.level_m;
  fp.velocity_m_s = p.body.velocity_m_s;
  // Only a prop that crosses the surface pushes water (one wholly under or over it does not).
  if (fp.bottom_m < 0.0f && fp.top_m > 0.0f) {
    if (water.queued_pushes != nullptr) {
      water.queued_pushes->push_back({fp, dt_s});
    } else {
      apply_footprint(*water.field, fp, dt_s);
    }
    const glm::vec2 track = fp.centre_m - previous_xz_m;
    const float speed = glm::length(track) / std::max(dt_s, 1e-6f);
    if (water.ripples != nullptr && speed >= wake.min_speed_m_s) {
      Ripple style = wake.ripple;
      style.amplitude_m *= std::min(speed, 6.0f);
      // Dropped at the bow so the V opens from the front of the prop.
      const glm::vec2 bow = track / std::max(glm::length(track), 1e-6f) * fp.half_size_m.x;
      water.ripples->add_wake(previous_xz_m + bow, fp.centre_m + bow, now_s, now_s + dt_s, style,
                              wake.spacing_m);
    }
  }
}

void PropMotion::step(std::span<SurfaceWater> surfaces, double now_s, float dt_s) {
  const double next_s = now_s + static_cast<double>(dt_s);
  for (MovingProp& p : props_) {
    if (!p.present || (!p.floating && !p.on_path)) continue;
    const glm::vec2 previous_xz(p.body.position_m.x, p.body.position_m.z);
    SurfaceWater* water = water_under(surfaces, previous_xz);
    if (p.floating) {
      FloaterForces forces;
      if (water != nullptr) {
        forces = floater_forces(p.body, p.floaters, p.volume_m3, buoyancy,
                                SurfaceWaterQuery(*water, now_s));
      } else {
        forces = floater_forces(p.body, p.floaters, p.volume_m3, buoyancy, NoWater());
      }
      integrate_body(p.body, forces, buoyancy, dt_s);
    }
    if (p.on_path) follow_path(p, next_s, dt_s);
    if (p.floating) rest_on_terrain(p);
    if (water != nullptr && water->accepts_disturbances) {
      disturb(p, *water, previous_xz, now_s, dt_s);
    }
  }
}

}  // namespace tarn::sim
