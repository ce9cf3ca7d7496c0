#include "sim/buoyancy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tarn::sim {

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
}  // namespace

std::vector<Floater> spread_floaters_in_box(glm::vec3 centre_m, glm::vec3 half_extents_m,
                                            glm::ivec3 counts) {
  counts = glm::max(counts, glm::ivec3(1));
  const glm::vec3 cell = 2.0f * half_extents_m / glm::vec3(counts);
  std::vector<Floater> floaters;
  floaters.reserve(static_cast<size_t>(counts.x) * counts.y * counts.z);
  for (int k = 0; k < counts.z; ++k) {
    for (int j = 0; j < counts.y; ++j) {
      for (int i = 0; i < counts.x; ++i) {
        const glm::vec3 index(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f,
                              static_cast<float>(k) + 0.5f);
        floaters.push_back({centre_m - half_extents_m + index * cell, 0.5f * cell.y});
      }
    }
  }
  return floaters;
}

RigidBody make_box_body(glm::vec3 half_extents_m, float density_kg_m3) {
  const glm::vec3 size = 2.0f * half_extents_m;
  RigidBody body;
  body.mass_kg = density_kg_m3 * size.x * size.y * size.z;
  const glm::vec3 sq = size * size;
  body.inertia_kg_m2 = body.mass_kg / 12.0f * glm::vec3(sq.y + sq.z, sq.x + sq.z, sq.x + sq.y);
  return body;
}

float floater_submerged_fraction(float depth_m, float radius_m) {
  return std::clamp(depth_m / (2.0f * radius_m), 0.0f, 1.0f);
}

FloaterForces floater_forces(const RigidBody& body, std::span<const Floater> floaters,
                             float volume_m3, const BuoyancyParams& params,
                             const WaterQuery& water) {
  FloaterForces out;
  if (floaters.empty()) return out;
  const float n = static_cast<float>(floaters.size());
  const float rho = params.water_density_kg_m3;
  const float share_m3 = volume_m3 / n;  // eq. 3: each floater carries V / N
  const glm::vec3 slip_axis = glm::length(params.slip_axis_body) > 0.0f
                                  ? body.orientation * glm::normalize(params.slip_axis_body)
                                  : glm::vec3(0.0f);
  float submerged_sum = 0.0f;
  for (const Floater& f : floaters) {
    const glm::vec3 p = body.to_world(f.offset_m);
    const WaterSample w = water.at(glm::vec2(p.x, p.z));
    const float fraction =
        floater_submerged_fraction(w.surface_y_m - (p.y - f.radius_m), f.radius_m);
    if (fraction <= 0.0f) continue;
    submerged_sum += fraction;
    const float submerged_m3 = fraction * share_m3;
    // Eq. 2: the weight of the displaced water, straight up.
    glm::vec3 force(0.0f, submerged_m3 * rho * params.gravity_m_s2, 0.0f);

    glm::vec3 relative = w.velocity_m_s - body.velocity_at(p);
    if (params.slip > 0.0f && slip_axis != glm::vec3(0.0f)) {
      relative -= params.slip * slip_axis * glm::dot(slip_axis, relative);  // eq. 5
    }
    const float area_m2 = fraction * kPi * f.radius_m * f.radius_m;
    force += 0.5f * params.drag_coefficient * rho * area_m2 * glm::length(relative) * relative;
    force += params.linear_damping_per_s * rho * submerged_m3 * relative;

    out.force_n += force;
    out.torque_n_m += glm::cross(p - body.position_m, force);
  }
  out.submerged_fraction = submerged_sum / n;
  // Rotation loses energy to the water too; the floaters' drag alone barely damps a slow roll.
  out.torque_n_m -=
      params.angular_damping_per_s * out.submerged_fraction *
      (body.orientation *
       (body.inertia_kg_m2 * (glm::inverse(body.orientation) * body.angular_velocity_rad_s)));
  return out;
}

void integrate_body(RigidBody& body, const FloaterForces& forces, const BuoyancyParams& params,
                    float dt_s) {
  const glm::vec3 gravity(0.0f, -params.gravity_m_s2, 0.0f);
  body.velocity_m_s += (forces.force_n / body.mass_kg + gravity) * dt_s;
  // Angular acceleration in the body frame, where the inertia is diagonal.
  const glm::quat to_body = glm::inverse(body.orientation);
  const glm::vec3 torque_body = to_body * forces.torque_n_m;
  body.angular_velocity_rad_s += body.orientation * (torque_body / body.inertia_kg_m2) * dt_s;

  body.position_m += body.velocity_m_s * dt_s;
  const glm::quat spin(0.0f, body.angular_velocity_rad_s.x, body.angular_velocity_rad_s.y,
                       body.angular_velocity_rad_s.z);
  body.orientation = glm::normalize(body.orientation + 0.5f * dt_s * (spin * body.orientation));
}

}  // namespace tarn::sim
