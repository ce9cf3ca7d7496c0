#pragma once
// The terrain, drawn one of two ways: the full mesh built from the heightmap (every sample a
// vertex, up to 1025 per side), or level-of-detail patches (runtime/level/terrain_lod.h) of
// one shared grid whose heights come from a height texture uploaded once, lit with a normal
// texture of the full-resolution heights.

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "level/shore_field.h"
#include "level/terrain_lod.h"
#include "level/terrain_mesh.h"
#include "reflect/view_geometry.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"
#include "world/frame_state.h"

namespace tarn::render {

// How finely one pass draws the terrain.
struct TerrainDetail {
  // The LOD's screen-space error bound in the pass's pixels; 0 draws the full mesh.
  double error_px = 0.0;
  // The pass's viewport height / (2 tan(fov_y / 2)): pixels per unit of slope.
  double pixels_per_unit_slope = 0.0;

  static TerrainDetail of(const CameraState& camera, int viewport_height_px, double error_px) {
    return {error_px, viewport_height_px / (2.0 * std::tan(glm::radians(camera.fov_y_deg) / 2.0))};
  }
};

// Reflection captures draw the terrain with this many times the main view's error bound (in
// their own pixels): the water's ripples and Fresnel hide more than a direct view does.
inline constexpr double kCaptureTerrainErrorBias = 2.0;

// A water surface whose simulated heights the terrain's wet band follows: its heights texture
// (R32F, texel (i, j) = cell (i, j)), grid and still level.
struct WetBandSurface {
  GLuint heights = 0;
  glm::vec2 origin_m{0.0f};  // world x, z of cell (0, 0)'s centre
  float cell_m = 1.0f;
  glm::ivec2 size{0};  // cells
  float level_m = 0.0f;
};
// The most surfaces one terrain pass follows the ripples of (the shader's sampler array); the
// band of any other stays at its still level.
inline constexpr size_t kMaxWetBandSurfaces = 4;

class TerrainRenderer {
 public:
  static Result<TerrainRenderer> create(const Terrain& terrain);
  // Takes the frame's render settings (the material and its switch) and, when the mask or a
  // surface's level changed since the last call, recomputes the shore field
  // (level/shore_field.h) and uploads it.
  void sync(const world::FrameState& frame);
  // The surfaces whose ripples the wet band follows this frame (the first
  // kMaxWetBandSurfaces are taken).
  void set_wet_band_surfaces(std::vector<WetBandSurface> surfaces) {
    if (surfaces.size() > kMaxWetBandSurfaces) surfaces.resize(kMaxWetBandSurfaces);
    wet_band_surfaces_ = std::move(surfaces);
  }
  // Draws the chunks or patches whose bounds meet the view's frustum (the oblique near plane
  // of a reflection capture included, so what lies under the water is culled there too).
  void draw(const RenderView& view, const SceneLighting& lighting,
            const TerrainDetail& detail) const;
  // Triangles drawn since the last call, then starts counting again.
  size_t take_triangles() const { return std::exchange(triangles_, size_t{0}); }

 private:
  TerrainRenderer(gl::ShaderProgram program, gl::ShaderProgram lod_program, const Terrain& terrain)
      : program_(std::move(program)),
        lod_program_(std::move(lod_program)),
        height_range_m_(terrain.height_m),
        sample_spacing_m_(terrain.size_m /
                          glm::dvec2(terrain.heightmap.width - 1, terrain.heightmap.height - 1)),
        lod_tree_(terrain),
        terrain_(terrain) {}
  void set_material_uniforms(const gl::ShaderProgram& program) const;
  void upload_shore(const ShoreField& field);
  void draw_full_mesh(const RenderView& view) const;
  void draw_patches(const RenderView& view, const TerrainDetail& detail) const;

  gl::ShaderProgram program_;
  gl::ShaderProgram lod_program_;
  glm::vec2 height_range_m_;
  glm::vec2 sample_spacing_m_;
  // The full mesh, in culling chunks.
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  std::vector<TerrainChunk> chunks_;
  // The LOD: the quadtree, one patch grid, a per-patch instance buffer refilled per pass.
  TerrainLodTree lod_tree_;
  gl::VertexArray patch_vao_;
  gl::Buffer patch_vertices_;
  gl::Buffer patch_indices_;
  gl::Buffer patch_instances_;
  gl::Texture heights_;  // R32F, metres
  gl::Texture normals_;  // RG16_SNORM, the normal's x and z
  // The material's inputs: the terrain (for the shore field), the settings of the frame last
  // synced, and the shore field's texture (RG32F: metres to water, its level) with what it
  // was computed from.
  Terrain terrain_;
  RenderSettings render_;
  gl::Texture shore_;
  uint64_t shore_mask_version_ = 0;
  std::vector<std::pair<int, float>> shore_levels_;  // (surface id, level m)
  bool shore_synced_ = false;
  std::vector<WetBandSurface> wet_band_surfaces_;
  mutable size_t triangles_ = 0;
};

// Sets the uniforms of shaders/common/lighting.glsl on a program.
void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting);

}  // namespace tarn::render
