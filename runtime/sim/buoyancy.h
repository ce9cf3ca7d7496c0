#pragma once
// Buoyancy from floaters (2007 thesis, "Buoyancy", eq. 2-5) acting on a rigid body.
//
// A prop's volume V is shared equally among N floaters, spheres fixed in the body. Each
// step every floater finds how deep it sits below the water surface above it; the
// submerged fraction f of its sphere pushes up with f * V * rho * g / N (eq. 2-3) at the
// floater's position, so tilted bodies get the right-hand torque too. The water moving
// relative to the floater drags it with C * rho * |v| v * A / 2 (eq. 4), A the floater's
// cross-section times f. An optional slip axis (eq. 5) takes part of the relative velocity
// along that body axis away before the drag, so a boat moves freely along its keel and
// resists sideways. Reading of the thesis, which prints eq. 3 and 5 garbled: eq. 5 becomes
// v' = v - s * n (n . v), s in [0, 1]; a floater's submerged fraction f is how much of its
// height (its diameter) is under the surface. (The sphere's cap volume would be the literal
// reading, but its slope is zero when the waterline meets the top or bottom of a layer of
// floaters, so a body floating there would have no restoring force at all and would drift
// off level; the linear share gives a box exactly a box's hydrostatics.)
//
// The quadratic drag vanishes for slow motion and leaves a floating body bobbing for
// minutes, so a linear damping proportional to the submerged volume stands in for the
// energy a real body loses by making waves (the thesis is silent on it).
//
// The body is integrated semi-implicitly (velocities from the forces, then positions from
// the new velocities), which stays stable at dt = 1/60 s for props down to ~10 cm.

#include <span>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace tarn::sim {

struct Floater {
  glm::vec3 offset_m{0.0f};  // from the body's centre of mass, in the body frame
  float radius_m = 0.5f;
};

// counts.x * counts.y * counts.z floaters on a regular grid through an axis-aligned box
// (body frame), each a sphere as tall as its grid cell so a column of them spans the box's
// height: a box's waterline then cuts its floaters as it cuts the box, whatever the counts.
std::vector<Floater> spread_floaters_in_box(glm::vec3 centre_m, glm::vec3 half_extents_m,
                                            glm::ivec3 counts);

struct RigidBody {
  glm::vec3 position_m{0.0f};                     // centre of mass, world
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // body to world
  glm::vec3 velocity_m_s{0.0f};
  glm::vec3 angular_velocity_rad_s{0.0f};  // world frame
  float mass_kg = 1.0f;
  glm::vec3 inertia_kg_m2{1.0f};  // principal moments about the body axes

  glm::vec3 to_world(glm::vec3 offset_body_m) const {
    return position_m + orientation * offset_body_m;
  }
  glm::vec3 velocity_at(glm::vec3 point_m) const {
    return velocity_m_s + glm::cross(angular_velocity_rad_s, point_m - position_m);
  }
};

// A solid box of uniform density: mass and principal moments.
RigidBody make_box_body(glm::vec3 half_extents_m, float density_kg_m3);

// The water a floater sits in: the surface's world height above a point and the water's
// velocity there (the surface's vertical speed; currents could go in x and z).
struct WaterSample {
  float surface_y_m = 0.0f;
  glm::vec3 velocity_m_s{0.0f};
};

class WaterQuery {
 public:
  virtual ~WaterQuery() = default;
  virtual WaterSample at(glm::vec2 point_xz_m) const = 0;
};

// Still water at one height: tests, and surfaces without a simulation.
class FlatWater : public WaterQuery {
 public:
  explicit FlatWater(float surface_y_m) : surface_y_m_(surface_y_m) {}
  WaterSample at(glm::vec2) const override { return {surface_y_m_, glm::vec3(0.0f)}; }

 private:
  float surface_y_m_;
};

struct BuoyancyParams {
  float water_density_kg_m3 = 1000.0f;
  float gravity_m_s2 = 9.81f;
  float drag_coefficient = 1.0f;       // C in eq. 4 (a blunt body: ~1)
  float linear_damping_per_s = 2.0f;   // see the header comment; 0 = the thesis's drag alone
  float angular_damping_per_s = 1.0f;  // the same for rotation, per unit submerged fraction
  glm::vec3 slip_axis_body{0.0f};      // unit body axis (a keel), or zero for none (eq. 5)
  float slip = 0.0f;                   // in [0, 1]: fraction of the velocity along it removed
};

struct FloaterForces {
  glm::vec3 force_n{0.0f};          // buoyancy and drag, not gravity
  glm::vec3 torque_n_m{0.0f};       // about the centre of mass
  float submerged_fraction = 0.0f;  // of the floaters' total volume, 0..1
};

// The floaters' forces on `body` in `water` (eq. 2-5). `volume_m3` is the body's volume V.
FloaterForces floater_forces(const RigidBody& body, std::span<const Floater> floaters,
                             float volume_m3, const BuoyancyParams& params,
                             const WaterQuery& water);

// One semi-implicit Euler step of dt_s under `forces` plus gravity.
void integrate_body(RigidBody& body, const FloaterForces& forces, const BuoyancyParams& params,
                    float dt_s);

// Submerged fraction of a floater of radius r whose lowest point is `depth_m` below the
// surface: 0 above it, depth / 2r, 1 from 2r on (see the header comment).
float floater_submerged_fraction(float depth_m, float radius_m);

}  // namespace tarn::sim
