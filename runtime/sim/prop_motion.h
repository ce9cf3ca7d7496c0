#pragma once
// The props of a level in motion and their effect on the water, with no GL:
//
// - floating props are rigid boxes (their asset's bounds, scaled) carried by floaters on the
//   simulated water (buoyancy.h) and resting on the terrain if they sink;
// - props with a path follow it (a boat), facing along it; a floating one still bobs;
// - every prop crossing a water surface writes its footprint into that surface's simulation
//   each step (disturbances.h: min/max heights of the box relative to the still level and
//   its velocity), and a moving one drops ripples along its track: a V-shaped wake;
// - obstacle props pin the cells under them once (pin_obstacles), so waves reflect off them.
//
// The water belongs to the caller (render::WaterSimulation, or a test); it is passed in as
// SurfaceWater views each step. Time comes in as values.

#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "level/level.h"
#include "sim/buoyancy.h"
#include "sim/disturbances.h"
#include "sim/height_field.h"

namespace tarn::sim {

// A prop asset's axis-aligned bounds in its own frame, before the prop's scale.
struct PropShape {
  glm::vec3 bounds_min_m{-0.5f};
  glm::vec3 bounds_max_m{0.5f};
};

// A footprint push due on a surface whose heights live elsewhere (on the GPU): applied there
// before the surface's next step, as apply_footprint(field, footprint, dt_s) would be.
struct FootprintPush {
  Footprint footprint;
  float dt_s = 0.0f;
};

// One water surface as the props see it. `ripples` may be null (no wakes).
struct SurfaceWater {
  int surface_id = 0;
  float level_m = 0.0f;  // world height of the still surface
  HeightField* field = nullptr;
  RippleLayer* ripples = nullptr;
  // False where props float on the field but must not disturb it (a sleeping surface; a GPU
  // surface while obstacles are pinned): no footprints, no wakes, no pins.
  bool accepts_disturbances = true;
  // Where set (a surface simulated on the GPU, whose field holds only its geometry and still
  // heights), footprints are queued here instead of applied to the field.
  std::vector<FootprintPush>* queued_pushes = nullptr;
};

// An obstacle prop's box where it reaches through a surface's level: the cells under it are
// pinned (surface_domain.h's pin_obstacle), or drawn into a GPU surface's interaction texture.
struct ObstacleBox {
  size_t surface = 0;  // index into the SurfaceWater span it was found in
  glm::vec2 centre_m{0.0f};
  glm::vec2 half_size_m{0.0f};
  float yaw_rad = 0.0f;  // about +Y, as Footprint's
};

struct WakeStyle {
  float min_speed_m_s = 0.4f;  // slower props leave no wake
  float spacing_m = 0.8f;      // between the ripples dropped along the track
  Ripple ripple{{0.0f, 0.0f}, 0.0, 0.04f, 1.2f, 3.0f, 1.5f};  // amplitude per m/s of speed
};

class PropMotion {
 public:
  // shapes[i] is props[i]'s asset bounds, or nullopt where the asset is missing (the prop is
  // then left out: no motion, no footprint).
  PropMotion(const Level& level, std::vector<std::optional<PropShape>> shapes);

  // Pins the cells under every obstacle prop that reaches through a surface's level.
  // Returns the number of cells pinned.
  int pin_obstacles(std::span<SurfaceWater> surfaces) const;
  // Every obstacle prop's box on every surface whose level it reaches through, as it stands
  // now (what pin_obstacles pins, whether or not the surface accepts disturbances).
  std::vector<ObstacleBox> obstacle_boxes(std::span<const SurfaceWater> surfaces) const;

  // Advances every prop from now_s to now_s + dt_s and writes footprints and wakes.
  void step(std::span<SurfaceWater> surfaces, double now_s, float dt_s);

  size_t size() const { return props_.size(); }
  bool present(size_t prop) const { return props_[prop].present; }
  // Asset frame to world, the prop's scale included.
  glm::mat4 model_matrix(size_t prop) const;
  const RigidBody& body(size_t prop) const { return props_[prop].body; }
  // World y of the box's lowest and highest corner.
  glm::vec2 vertical_extent_m(size_t prop) const;

  BuoyancyParams buoyancy;
  WakeStyle wake;

 private:
  struct MovingProp {
    bool present = false;
    bool floating = false;
    bool obstacle = false;
    bool on_path = false;
    PropPath path;
    glm::vec3 box_centre_m{0.0f};  // in the prop frame (scaled): the body's centre of mass
    glm::vec3 half_extents_m{0.5f};
    float scale = 1.0f;
    float volume_m3 = 1.0f;
    std::vector<Floater> floaters;
    RigidBody body;
  };

  void follow_path(MovingProp& p, double t_s, float dt_s) const;
  void rest_on_terrain(MovingProp& p) const;
  void disturb(const MovingProp& p, SurfaceWater& water, glm::vec2 previous_xz_m, double now_s,
               float dt_s) const;

  const Terrain* terrain_;
  std::vector<MovingProp> props_;
};

// The water at a point of one surface: level + simulated height (+ ripples), and the
// simulated vertical velocity.
class SurfaceWaterQuery : public WaterQuery {
 public:
  SurfaceWaterQuery(const SurfaceWater& water, double now_s) : water_(water), now_s_(now_s) {}
  WaterSample at(glm::vec2 point_xz_m) const override;

 private:
  const SurfaceWater& water_;
  double now_s_;
};

}  // namespace tarn::sim
