#include "ui/mask_overlay.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "render/terrain_renderer.h"
#include "gl/shader_program.h"

namespace tarn::editor {

namespace {

GLint uniform(GLuint program, const char* name) {
  return glGetUniformLocation(program, name);
}

}  // namespace

glm::vec3 surface_tint(int id) {
  // Same as the shader's tint().
  const float hue = std::fmod(static_cast<float>(id) * 0.618034f + 0.55f, 1.0f);
  glm::vec3 rgb;
  for (int k = 0; k < 3; ++k) {
    const float offset = k == 0 ? 0.0f : k == 1 ? 4.0f : 2.0f;
    rgb[k] = std::clamp(std::abs(std::fmod(hue * 6.0f + offset, 6.0f) - 3.0f) - 1.0f, 0.0f, 1.0f);
  }
  return glm::mix(glm::vec3(1.0f), rgb, 0.75f);
}

// The levels texture's side: 256 x 256 ids, every 16-bit surface id.
constexpr int kLevelsSide = 256;

Result<MaskOverlay> MaskOverlay::create(const Level& level) {
  auto positions = gl::ShaderProgram::build("mask_positions.vert", "mask_positions.frag");
  if (!positions) return positions.error();
  auto tint = gl::ShaderProgram::build("fullscreen.vert", "mask_tint.frag");
  if (!tint) return tint.error();
  MaskOverlay overlay;
  overlay.positions_program_.emplace(std::move(*positions));
  overlay.tint_program_.emplace(std::move(*tint));
  overlay.screen_vao_ = gl::make_vertex_array();

  // The same mesh the terrain renderer draws, so the tint lies exactly on the visible ground.
  const TerrainMesh mesh = build_terrain_mesh(level.terrain);
  overlay.vertices_ = gl::make_buffer();
  glNamedBufferStorage(overlay.vertices_.get(),
                       static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                       mesh.vertices.data(), 0);
  overlay.indices_ = gl::make_buffer();
  glNamedBufferStorage(overlay.indices_.get(),
                       static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
                       mesh.indices.data(), 0);
  overlay.index_count_ = static_cast<GLsizei>(mesh.indices.size());
  overlay.vao_ = gl::make_vertex_array();
  const GLuint vao = overlay.vao_.get();
  glVertexArrayVertexBuffer(vao, 0, overlay.vertices_.get(), 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(vao, overlay.indices_.get());
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao, 0, 0);
  glEnableVertexArrayAttrib(vao, 1);  // the normal, for the terrain view's slope shading
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float));
  glVertexArrayAttribBinding(vao, 1, 0);

  const WaterMask& mask = level.water.mask;
  overlay.mask_size_ = {mask.width, mask.height};
  overlay.terrain_size_m_ = glm::vec2(level.terrain.size_m);
  overlay.mask_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(overlay.mask_.get(), 1, GL_R16UI, mask.width, mask.height);
  glTextureParameteri(overlay.mask_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(overlay.mask_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  overlay.upload_whole_mask(mask);
  overlay.levels_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(overlay.levels_.get(), 1, GL_R32F, kLevelsSide, kLevelsSide);
  glTextureParameteri(overlay.levels_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(overlay.levels_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  overlay.upload_levels(level.water.surfaces);
  overlay.preview_ = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(overlay.preview_.get(), 1, GL_R8, mask.width, mask.height);
  glTextureParameteri(overlay.preview_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(overlay.preview_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  overlay.preview_bytes_.assign(static_cast<size_t>(mask.width) * mask.height, 0);
  overlay.preview_bounds_ = SampleRect{0, 0, mask.width - 1, mask.height - 1};
  overlay.clear_preview();
  return overlay;
}

void MaskOverlay::upload_levels(const std::vector<WaterSurface>& surfaces) {
  std::vector<std::pair<int, float>> levels;
  for (const WaterSurface& surface : surfaces)
    levels.emplace_back(surface.id, static_cast<float>(surface.level_m));
  if (!level_values_.empty() && levels == uploaded_levels_) return;  // most edits are mask-only
  uploaded_levels_ = std::move(levels);
  // Ids without a surface never show as dry: their level is above any ground.
  level_values_.assign(static_cast<size_t>(kLevelsSide) * kLevelsSide, 1e30f);
  for (const WaterSurface& surface : surfaces)
    if (surface.id > 0 && surface.id < kLevelsSide * kLevelsSide)
      level_values_[static_cast<size_t>(surface.id)] = static_cast<float>(surface.level_m);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(levels_.get(), 0, 0, 0, kLevelsSide, kLevelsSide, GL_RED, GL_FLOAT,
                      level_values_.data());
}

void MaskOverlay::upload_whole_mask(const WaterMask& mask) {
  upload_mask(mask, SampleRect{0, 0, mask.width - 1, mask.height - 1});
}

void MaskOverlay::upload_mask(const WaterMask& mask, const SampleRect& rect) {
  if (mask.width != mask_size_.x || mask.height != mask_size_.y) return;  // a contract slip
  const int min_i = std::max(rect.min_i, 0), min_j = std::max(rect.min_j, 0);
  const int max_i = std::min(rect.max_i, mask.width - 1);
  const int max_j = std::min(rect.max_j, mask.height - 1);
  if (max_i < min_i || max_j < min_j) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, mask.width);
  glTextureSubImage2D(mask_.get(), 0, min_i, min_j, max_i - min_i + 1, max_j - min_j + 1,
                      GL_RED_INTEGER, GL_UNSIGNED_SHORT,
                      mask.ids.data() + static_cast<size_t>(min_j) * mask.width + min_i);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void MaskOverlay::show_preview(const std::vector<uint32_t>& samples, const SampleRect& bounds) {
  const int width = mask_size_.x;
  SampleRect upload = preview_bounds_;
  for (int j = preview_bounds_.min_j; j <= preview_bounds_.max_j; ++j)
    for (int i = preview_bounds_.min_i; i <= preview_bounds_.max_i; ++i)
      preview_bytes_[static_cast<size_t>(j) * width + i] = 0;
  for (const uint32_t index : samples)
    if (index < preview_bytes_.size()) preview_bytes_[index] = 255;
  preview_bounds_ = samples.empty() ? SampleRect{} : bounds;
  upload.add(preview_bounds_);
  if (upload.empty()) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, width);
  glTextureSubImage2D(
      preview_.get(), 0, upload.min_i, upload.min_j, upload.max_i - upload.min_i + 1,
      upload.max_j - upload.min_j + 1, GL_RED, GL_UNSIGNED_BYTE,
      preview_bytes_.data() + static_cast<size_t>(upload.min_j) * width + upload.min_i);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void MaskOverlay::render_positions(const CameraState& camera, int width, int height) {
  if (!positions_ || positions_->width() != width || positions_->height() != height) {
    positions_ = std::make_unique<gl::RenderTarget>(width, height, GL_RGBA32F);
  }
  positions_->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLuint program = positions_program_->name();
  glUseProgram(program);
  glUniformMatrix4fv(uniform(program, "view_projection"), 1, GL_FALSE,
                     glm::value_ptr(camera.view_projection()));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glBindVertexArray(vao_.get());
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glUseProgram(0);
}

void MaskOverlay::draw(const OverlayStyle& style, const BrushOutline& brush) const {
  if (!positions_ ||
      (!style.show_mask && !brush.visible && !style.show_preview && !style.terrain.on))
    return;
  const GLuint program = tint_program_->name();
  glUseProgram(program);
  glUniform1i(uniform(program, "positions"), 0);
  glUniform1i(uniform(program, "mask"), 1);
  glUniform2i(uniform(program, "mask_size"), mask_size_.x, mask_size_.y);
  glUniform2f(uniform(program, "terrain_size_m"), terrain_size_m_.x, terrain_size_m_.y);
  glUniform1i(uniform(program, "show_mask"), style.show_mask ? 1 : 0);
  glUniform1i(uniform(program, "selected_id"), style.selected_surface_id);
  glUniform1f(uniform(program, "mask_opacity"), style.mask_opacity);
  glUniform1i(uniform(program, "brush_visible"), brush.visible ? 1 : 0);
  glUniform2f(uniform(program, "brush_center_m"), brush.center_m.x, brush.center_m.y);
  glUniform1f(uniform(program, "brush_radius_m"), brush.radius_m);
  glUniform3f(uniform(program, "brush_color"), brush.color.r, brush.color.g, brush.color.b);
  glUniform1i(uniform(program, "preview"), 2);
  glUniform1i(uniform(program, "show_preview"), style.show_preview ? 1 : 0);
  glUniform2f(uniform(program, "spill_point_m"), style.spill_point_m.x, style.spill_point_m.y);
  glUniform1f(uniform(program, "spill_marker_radius_m"), style.spill_marker_radius_m);
  // The terrain view as the model set it (terrain_view.h): the shader only draws it.
  const TerrainView& terrain = style.terrain;
  glUniform1i(uniform(program, "show_contours"), terrain.on && terrain.contours ? 1 : 0);
  glUniform1i(uniform(program, "show_slope"), terrain.on && terrain.slope_shading ? 1 : 0);
  glUniform1f(uniform(program, "contour_interval_m"),
              static_cast<float>(terrain.contour_interval_m));
  glUniform1i(uniform(program, "major_contour_every"), TerrainView::kMajorContourEvery);
  glUniform1f(uniform(program, "full_slope_rad"),
              static_cast<float>(glm::radians(TerrainView::kFullSlopeDeg)));
  glBindTextureUnit(0, positions_->color_texture());
  glBindTextureUnit(1, mask_.get());
  glBindTextureUnit(2, preview_.get());
  glUniform1i(uniform(program, "levels"), 3);
  glBindTextureUnit(3, levels_.get());
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(screen_vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glUseProgram(0);
}

}  // namespace tarn::editor
