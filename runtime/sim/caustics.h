#pragma once
// Caustics: sunlight refracted through a simulated height field onto a flat bed, splatted
// into a light map (the CPU reference of the GPU pass in render/water_surface_effects.cpp;
// docs/water-rendering.md, "Caustics").
//
// Each grid triangle carries the sunlight its still-water footprint receives. Refracted
// through the vertices' normals (2007 eq. 9), it lands on the bed somewhere else, and its
// light spreads over (or focuses into) the area it lands on: intensity = still area / landed
// area. Summed over the map the light is conserved, whatever the waves do, except for light
// that lands outside the map. The map is laid out in the still water's frame: texel t holds
// the light that, through still water, would have reached the bed under t, so a map of still
// water is 1 over every triangle, and a bed point at depth d looks the map up at its own
// position less the still-water shift of the sun's ray over d (still_shift_per_m).

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace tarn::sim {

inline constexpr float kWaterRefractiveIndex = 1.333f;

// GLSL's refract(): the direction `incident` (unit, travelling) takes through a surface of
// unit normal `normal` from air into water; zero on total internal reflection (never from air).
glm::vec3 refract_into_water(glm::vec3 incident, glm::vec3 normal);

// Horizontal metres the sun's ray travels per metre of depth below still water (towards the
// sun's opposite side): the refracted ray's x, z over its -y.
glm::vec2 still_shift_per_m(glm::vec3 towards_sun);

struct CausticsSplat {
  glm::vec3 towards_sun{0.0f, 1.0f, 0.0f};  // unit
  float depth_m = 2.0f;                     // the flat bed's depth below the still level
  int texels_per_cell = 2;                  // the light map's resolution
};

// Where the light through a vertex with unit normal `normal` at height height_m above the still
// level lands on the bed, relative to where it lands through still water (metres in x, z).
glm::vec2 caustic_offset_m(glm::vec3 normal, float height_m, const CausticsSplat& splat);

// A light map: width x height texels, row-major, 1 = the light still water lets through.
struct LightMap {
  int width = 0, height = 0;
  std::vector<float> texels;
  double sum() const;
};

// Splats a width x height grid of heights (metres above the still level, row-major, cell
// cell_m; vertex (i, j) at the centre of texel block (i, j)) onto a map of width x height
// cells of splat.texels_per_cell² texels. Texels are counted where their centre lies inside a
// landed triangle, as a GPU rasterises.
LightMap splat_caustics(std::span<const float> heights, int width, int height, float cell_m,
                        const CausticsSplat& splat);

// The sum of splat_caustics' map for still water: every triangle's area in texels.
double still_light_sum(int width, int height, int texels_per_cell);

}  // namespace tarn::sim
