#pragma once
// The level's props: each glTF/GLB asset loaded once (tarn_assets) and uploaded, drawn lit
// with its base colour factor and texture wherever its prop stands, floats or sails.

#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/scene_lighting.h"
#include "sim/prop_motion.h"

namespace tarn::render {

// A clip plane that keeps everything (gl_ClipDistance = 0 everywhere).
inline constexpr glm::vec4 kNoClipPlane{0.0f};

class PropRenderer {
 public:
  // Loads every prop's asset relative to `level_folder`. A missing or malformed asset is not
  // an error: that prop is left out, with a warning on stderr (the level loader warns about
  // missing files already). Needs a current GL context.
  static Result<PropRenderer> create(const Level& level, const std::filesystem::path& level_folder);

  // Per level prop, its asset's bounds, or nullopt where it was left out: what
  // sim::PropMotion needs.
  const std::vector<std::optional<sim::PropShape>>& shapes() const { return shapes_; }

  // Takes the poses of the props that move.
  void update(const sim::PropMotion& motion);

  // Draws every prop into the bound target with depth testing (the caller sets face culling
  // and winding; double-sided materials turn culling off for themselves). clip_plane_world
  // (n, d) keeps points with dot(n, p) + d >= 0.
  void draw(const glm::mat4& view_projection, glm::vec3 eye_m, const SceneLighting& lighting,
            glm::vec4 clip_plane_world = kNoClipPlane) const;

  size_t drawn_prop_count() const;

 private:
  struct GpuPart {
    gl::VertexArray vao;
    gl::Buffer vertices;
    gl::Buffer indices;
    GLsizei index_count = 0;
    glm::vec4 base_color_factor{1.0f};
    GLuint texture = 0;  // into the asset's textures, or the white one
    bool double_sided = false;
  };
  struct GpuAsset {
    std::vector<GpuPart> parts;
    std::vector<gl::Texture> textures;
  };
  struct Instance {
    size_t asset = 0;
    glm::mat4 model{1.0f};
  };

  explicit PropRenderer(gl::ShaderProgram program) : program_(std::move(program)) {}

  gl::ShaderProgram program_;
  gl::Texture white_;
  std::vector<GpuAsset> assets_;
  std::vector<std::optional<Instance>> instances_;  // per level prop
  std::vector<std::optional<sim::PropShape>> shapes_;
  std::vector<sim::PropShape> asset_bounds_;  // per entry of assets_
};

}  // namespace tarn::render
