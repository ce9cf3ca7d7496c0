#include "sim/surface_domain.h"

#include <algorithm>
#include <cmath>

#include "level/level_schema.h"
#include "level/water_bounds.h"

namespace tarn::sim {

SimParams sim_params_of(const WaterSurface& surface) {
  SimParams p;
  p.model = surface.sim.model == SimModel::kColumns ? Model::kColumns : Model::kWave;
  p.cell_m = static_cast<float>(surface.sim.cell_m);
  p.wave_speed = static_cast<float>(surface.sim.wave_speed);
  p.damping = static_cast<float>(surface.sim.damping);
  return p;
}

Result<HeightField> make_surface_field(const Level& level, const WaterSurface& surface) {
  // Only this surface's bounds; callers building every surface use the overload below with
  // one painted_bounds() pass for all of them.
  return make_surface_field(level, surface, painted_bounds_of(level.water.mask, surface.id));
}

Result<HeightField> make_surface_field(const Level& level, const WaterSurface& surface,
                                       const MaskBounds& bounds) {
  const std::string place = "water.surfaces[id " + std::to_string(surface.id) + "].sim";
  const SimParams params = sim_params_of(surface);
  if (Status valid = validate(params, place); !valid) return valid.error();
  if (bounds.empty()) return Error{"", place, "the surface has no painted water to simulate"};

  const WaterMask& mask = level.water.mask;
  const Terrain& terrain = level.terrain;
  const double sample_dx = terrain.size_m.x / (mask.width - 1);
  const double sample_dz = terrain.size_m.y / (mask.height - 1);
  // The grid the level schema budgets for (validate_simulation_budget), sized in doubles so a
  // tiny cell is reported as too many cells rather than overflowing.
  const double h = params.cell_m;
  const schema::SimulationGrid grid = schema::simulation_grid(terrain, bounds, h);
  if (grid.cells() > static_cast<double>(schema::kMaxSimulationCells)) {
    return Error{"", place,
                 "a grid of " + std::to_string(grid.width) + "x" + std::to_string(grid.height) +
                     " cells is over the budget of " + std::to_string(schema::kMaxSimulationCells) +
                     " cells"};
  }
  const glm::dvec2 lo = grid.origin_m;
  const int width = static_cast<int>(grid.width);
  const int height = static_cast<int>(grid.height);
  auto field = HeightField::create(width, height, params, glm::vec2(lo));
  if (!field) return Error{"", place, field.error().reason};

  // The level's flow under each free cell: that of the mask sample which makes it this
  // surface's (flow on other samples is not this water's).
  const FlowMap& flow = level.water.flow;
  const bool has_flow_map = flow.width == mask.width && flow.height == mask.height;
  std::vector<glm::vec2> cell_flow_m_s;
  if (has_flow_map) cell_flow_m_s.assign(static_cast<size_t>(width) * height, glm::vec2(0.0f));
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const double x = lo.x + i * h;
      const double z = lo.y + j * h;
      const int si = static_cast<int>(std::lround(x / sample_dx));
      const int sj = static_cast<int>(std::lround(z / sample_dz));
      const bool painted = si >= 0 && sj >= 0 && si < mask.width && sj < mask.height &&
                           mask.at(si, sj) == surface.id;
      const bool under_water = terrain.height_at_m(x, z) < surface.level_m;
      field->set_pinned(i, j, !(painted && under_water));
      if (has_flow_map && painted)
        cell_flow_m_s[static_cast<size_t>(j) * width + i] = flow.at(si, sj);
    }
  }
  field->set_flow(cell_flow_m_s);
  return field;
}

int pin_obstacle(HeightField& field, glm::vec2 centre_m, glm::vec2 half_size_m, float yaw_rad) {
  const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const float h = field.params().cell_m;
  int pinned = 0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      const glm::vec2 d =
          field.origin_m() + glm::vec2(static_cast<float>(i), static_cast<float>(j)) * h - centre_m;
      const glm::vec2 local(c * d.x + s * d.y, -s * d.x + c * d.y);
      if (std::abs(local.x) <= half_size_m.x && std::abs(local.y) <= half_size_m.y &&
          !field.is_pinned(i, j)) {
        field.set_pinned(i, j, true);
        ++pinned;
      }
    }
  }
  return pinned;
}

}  // namespace tarn::sim
