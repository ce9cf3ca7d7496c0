#pragma once
// The level's props: each glTF/GLB asset (loaded once into world::PropAssets) uploaded once,
// drawn lit with its base colour factor and texture at the pose the world gives it.

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/scene_lighting.h"
#include "world/prop_assets.h"

namespace tarn::render {

class PropRenderer {
 public:
  // Needs a current GL context.
  static Result<PropRenderer> create();

  // Takes the level's props: uploads the assets not uploaded yet (from `assets`, relative to
  // `level_folder`); a prop whose asset is missing or broken is left out.
  void sync(const Level& level, const world::PropAssets& assets,
            const std::filesystem::path& level_folder);
  // Where each level prop stands this frame (world::FrameState::prop_poses).
  void set_poses(std::span<const glm::mat4> poses);

  // Draws every prop into the bound target with depth testing (the caller sets face culling
  // and winding; double-sided materials turn culling off for themselves).
  void draw(const glm::mat4& view_projection, glm::vec3 eye_m, const SceneLighting& lighting) const;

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
  // Uploads one asset's parts and textures; returns its index in assets_.
  size_t upload(const assets::Asset& asset);

  gl::ShaderProgram program_;
  gl::Texture white_;
  std::vector<GpuAsset> assets_;
  std::vector<std::optional<Instance>> instances_;                   // per level prop
  std::map<std::filesystem::path, std::optional<size_t>> uploaded_;  // path -> assets_ index
};

}  // namespace tarn::render
