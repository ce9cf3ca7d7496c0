#pragma once
// The editor's own layer over the rendered scene: the terrain view (contour lines and slope
// shading, as TerrainView says), the water mask tinted per surface (the selected one stronger,
// with its shore outlined) and the brush circle where the cursor meets the terrain. The mask is
// re-uploaded in parts while painting, so a stroke shows at once, before the water itself is
// rebuilt from the mask.
//
// Two passes, so painting stays cheap on a software rasteriser: when the camera moves, a copy
// of the terrain mesh is drawn once into a buffer of world positions per pixel (with its own
// depth test, so hills hide what lies behind them); every frame, one screen-filling pass reads
// that buffer and tints each pixel from the mask and the brush.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/error.h"
#include "gl/gl_objects.h"
#include "gl/render_target.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "model/brush.h"
#include "model/terrain_view.h"

namespace tarn::editor {

struct BrushOutline {
  bool visible = false;
  glm::vec2 center_m{0.0f};  // world x, z
  float radius_m = 1.0f;
  glm::vec3 color{1.0f};  // display RGB
};

struct OverlayStyle {
  bool show_mask = true;
  int selected_surface_id = 0;
  float mask_opacity = 0.45f;  // of the selected surface's tint; others get less
  // The Fill tool's ghost water (the samples given to show_preview) and its spill point, a ring.
  bool show_preview = false;
  glm::vec2 spill_point_m{0.0f};  // world x, z
  float spill_marker_radius_m = 1.0f;
  TerrainView terrain;  // contour lines and slope shading under the tint, when on
};

class MaskOverlay {
 public:
  // Builds the mesh from the terrain and uploads the whole mask. Needs a current GL context.
  static Result<MaskOverlay> create(const Level& level);

  // Re-uploads the samples in `rect` (clipped to the mask) after an edit.
  void upload_mask(const WaterMask& mask, const SampleRect& rect);
  void upload_whole_mask(const WaterMask& mask);
  // Each surface's level, so the tint can show painted-but-dry samples (ground at or above the
  // level: no water shows there) hatched and dimmer. Call when the surfaces change.
  void upload_levels(const std::vector<WaterSurface>& surfaces);
  // The ghost water of a fill not made yet: these row-major sample indices, inside `bounds`.
  // Only the rectangles of the old and the new preview are uploaded.
  void show_preview(const std::vector<uint32_t>& samples, const SampleRect& bounds);
  void clear_preview() { show_preview({}, SampleRect{}); }

  // Redraws the world-position buffer for this camera at this size (call when either changes).
  void render_positions(const CameraState& camera, int width, int height);
  // Blends over the bound framebuffer, which must have the size given to render_positions.
  void draw(const OverlayStyle& style, const BrushOutline& brush) const;

 private:
  MaskOverlay() = default;
  std::optional<gl::ShaderProgram> positions_program_;  // shaders/mask_positions.*
  std::optional<gl::ShaderProgram> tint_program_;       // fullscreen.vert, mask_tint.frag
  gl::VertexArray screen_vao_;                          // attribute-less screen triangle
  std::unique_ptr<gl::RenderTarget> positions_;
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  GLsizei index_count_ = 0;
  gl::Texture mask_;
  gl::Texture levels_;               // R32F 256 x 256: surface id's level at (id % 256, id / 256)
  std::vector<float> level_values_;  // its contents
  std::vector<std::pair<int, float>> uploaded_levels_;  // (id, level) as last uploaded
  gl::Texture preview_;                                 // R8: 1 where the ghost water is
  std::vector<uint8_t> preview_bytes_;                  // its contents, mask-sized
  SampleRect preview_bounds_;
  glm::ivec2 mask_size_{0};
  glm::vec2 terrain_size_m_{0.0f};
};

// The tint of surface `id` (display RGB), also used for the swatches in the surfaces panel.
glm::vec3 surface_tint(int id);

}  // namespace tarn::editor
