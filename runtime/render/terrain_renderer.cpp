#include "render/terrain_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace tarn::render {

namespace {

// Texture units of the LOD program.
constexpr GLuint kHeightsUnit = 0;
constexpr GLuint kNormalsUnit = 1;
constexpr GLuint kShoreUnit = 2;         // both programs
constexpr GLuint kFirstWetBandUnit = 3;  // kMaxWetBandSurfaces units from here

// Per patch: origin sample i, j, samples per grid quad, morph start and end (metres).
constexpr int kInstanceFloats = 5;

gl::Texture make_sample_texture(GLenum format, int width, int height) {
  gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.get(), 1, format, width, height);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(texture.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

// Float attribute `index` of `vao`: `components` floats at `offset` bytes into binding `binding`.
void float_attribute(GLuint vao, GLuint index, GLint components, GLuint offset, GLuint binding) {
  glEnableVertexArrayAttrib(vao, index);
  glVertexArrayAttribFormat(vao, index, components, GL_FLOAT, GL_FALSE, offset);
  glVertexArrayAttribBinding(vao, index, binding);
}

}  // namespace

void set_lighting_uniforms(const gl::ShaderProgram& program, glm::vec3 eye_m,
                           const SceneLighting& lighting) {
  program.set("u_sun_dir", lighting.sun_direction);
  program.set("u_camera_pos", eye_m);
  program.set("u_haze_per_m", lighting.haze_per_m);
}

Result<TerrainRenderer> TerrainRenderer::create(const Terrain& terrain) {
  auto program = gl::ShaderProgram::build("terrain.vert", "terrain.frag");
  if (!program) return program.error();
  auto lod_program = gl::ShaderProgram::build("terrain_lod.vert", "terrain_lod.frag");
  if (!lod_program) return lod_program.error();
  TerrainRenderer renderer(std::move(*program), std::move(*lod_program), terrain);
  const TerrainMesh mesh = build_terrain_mesh(terrain);
  renderer.vertices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.vertices_.get(),
                       static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)),
                       mesh.vertices.data(), 0);
  renderer.indices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.indices_.get(),
                       static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
                       mesh.indices.data(), 0);
  renderer.chunks_ = mesh.chunks;

  renderer.vao_ = gl::make_vertex_array();
  const GLuint vao = renderer.vao_.get();
  glVertexArrayVertexBuffer(vao, 0, renderer.vertices_.get(), 0, 6 * sizeof(float));
  glVertexArrayElementBuffer(vao, renderer.indices_.get());
  float_attribute(vao, 0, 3, 0, 0);                  // position, metres
  float_attribute(vao, 1, 3, 3 * sizeof(float), 0);  // normal

  // The LOD's textures: heights in metres and normals, one texel per sample.
  const int width = terrain.heightmap.width, height = terrain.heightmap.height;
  std::vector<float> heights_m(static_cast<size_t>(width) * height);
  std::vector<int16_t> normals(heights_m.size() * 2);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const size_t at = static_cast<size_t>(j) * width + i;
      heights_m[at] = static_cast<float>(terrain.sample_height_m(i, j));
      const glm::vec3 n = terrain_normal(terrain, i, j);
      normals[2 * at] = static_cast<int16_t>(std::lround(n.x * 32767.0f));
      normals[2 * at + 1] = static_cast<int16_t>(std::lround(n.z * 32767.0f));
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  renderer.heights_ = make_sample_texture(GL_R32F, width, height);
  glTextureParameteri(renderer.heights_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(renderer.heights_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureSubImage2D(renderer.heights_.get(), 0, 0, 0, width, height, GL_RED, GL_FLOAT,
                      heights_m.data());
  renderer.normals_ = make_sample_texture(GL_RG16_SNORM, width, height);
  glTextureParameteri(renderer.normals_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(renderer.normals_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureSubImage2D(renderer.normals_.get(), 0, 0, 0, width, height, GL_RG, GL_SHORT,
                      normals.data());

  // The shared patch grid, its quads split as the full mesh's are.
  constexpr int kSide = kTerrainLodPatchQuads + 1;
  std::vector<float> grid;
  for (int r = 0; r < kSide; ++r)
    for (int c = 0; c < kSide; ++c)
      grid.insert(grid.end(), {static_cast<float>(c), static_cast<float>(r)});
  std::vector<uint16_t> grid_indices;
  for (int r = 0; r < kTerrainLodPatchQuads; ++r) {
    for (int c = 0; c < kTerrainLodPatchQuads; ++c) {
      const auto v = static_cast<uint16_t>(r * kSide + c);
      const auto below = static_cast<uint16_t>(v + kSide);
      grid_indices.insert(grid_indices.end(),
                          {v, below, static_cast<uint16_t>(v + 1), static_cast<uint16_t>(v + 1),
                           below, static_cast<uint16_t>(below + 1)});
    }
  }
  renderer.patch_vertices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.patch_vertices_.get(),
                       static_cast<GLsizeiptr>(grid.size() * sizeof(float)), grid.data(), 0);
  renderer.patch_indices_ = gl::make_buffer();
  glNamedBufferStorage(renderer.patch_indices_.get(),
                       static_cast<GLsizeiptr>(grid_indices.size() * sizeof(uint16_t)),
                       grid_indices.data(), 0);
  renderer.patch_instances_ = gl::make_buffer();
  renderer.patch_vao_ = gl::make_vertex_array();
  const GLuint patch_vao = renderer.patch_vao_.get();
  glVertexArrayVertexBuffer(patch_vao, 0, renderer.patch_vertices_.get(), 0, 2 * sizeof(float));
  glVertexArrayElementBuffer(patch_vao, renderer.patch_indices_.get());
  float_attribute(patch_vao, 0, 2, 0, 0);  // grid vertex
  glVertexArrayBindingDivisor(patch_vao, 1, 1);
  float_attribute(patch_vao, 1, 3, 0, 1);                  // patch origin and step
  float_attribute(patch_vao, 2, 2, 3 * sizeof(float), 1);  // morph distances
  // No water until the first sync.
  ShoreField dry;
  dry.width = dry.height = 1;
  dry.distance_m = {kNoShoreM};
  dry.level_m = {-kNoShoreM};
  renderer.upload_shore(dry);
  return renderer;
}

void TerrainRenderer::upload_shore(const ShoreField& field) {
  std::vector<float> texels(field.distance_m.size() * 2);
  for (size_t k = 0; k < field.distance_m.size(); ++k) {
    texels[2 * k] = field.distance_m[k];
    texels[2 * k + 1] = field.level_m[k];
  }
  shore_ = make_sample_texture(GL_RG32F, field.width, field.height);
  glTextureParameteri(shore_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(shore_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureSubImage2D(shore_.get(), 0, 0, 0, field.width, field.height, GL_RG, GL_FLOAT,
                      texels.data());
}

void TerrainRenderer::sync(const world::FrameState& frame) {
  render_ = frame.render;
  if (!frame.mask || !frame.water) return;
  std::vector<std::pair<int, float>> levels;
  for (const world::WaterSimulation::Surface& s : frame.water->surfaces())
    levels.emplace_back(s.id, s.level_m);
  if (shore_synced_ && frame.mask_version == shore_mask_version_ && levels == shore_levels_) return;
  Water water;
  water.mask = *frame.mask;
  for (const auto& [id, level_m] : levels) {
    WaterSurface surface;
    surface.id = id;
    surface.level_m = level_m;
    water.surfaces.push_back(surface);
  }
  upload_shore(compute_shore_field(terrain_, water));
  shore_mask_version_ = frame.mask_version;
  shore_levels_ = std::move(levels);
  shore_synced_ = true;
}

void TerrainRenderer::set_material_uniforms(const gl::ShaderProgram& program) const {
  const TerrainMaterial& m = render_.terrain_material;
  program.set("u_terrain_materials", render_.effects.terrain_materials ? 1 : 0);
  program.set("u_shore", static_cast<int>(kShoreUnit));
  program.set("u_terrain_extent_m", glm::vec2(terrain_.size_m));
  program.set("u_grass_color", glm::vec3(m.grass_color));
  program.set("u_dry_color", glm::vec3(m.dry_color));
  program.set("u_rock_color", glm::vec3(m.rock_color));
  program.set("u_shore_color", glm::vec3(m.shore_color));
  program.set("u_rock_cos", static_cast<float>(std::cos(glm::radians(m.rock_slope_deg))));
  program.set("u_shore_band_m", static_cast<float>(m.shore_band_m));
  program.set("u_wet_band_m", static_cast<float>(m.wet_band_m));
  program.set("u_detail_scales_m", glm::vec2(m.detail_scales_m));
  glBindTextureUnit(kShoreUnit, shore_.get());
  const int count = static_cast<int>(wet_band_surfaces_.size());
  program.set("u_ripple_count", count);
  for (int k = 0; k < static_cast<int>(kMaxWetBandSurfaces); ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    program.set(("u_ripple_heights" + at).c_str(), static_cast<int>(kFirstWetBandUnit) + k);
    if (k >= count) continue;
    const WetBandSurface& s = wet_band_surfaces_[static_cast<size_t>(k)];
    program.set(("u_ripple_grid" + at).c_str(),
                glm::vec4(s.origin_m.x, s.origin_m.y, s.cell_m, s.level_m));
    program.set(("u_ripple_size" + at).c_str(), s.size);
    glBindTextureUnit(kFirstWetBandUnit + static_cast<GLuint>(k), s.heights);
  }
}

void TerrainRenderer::draw(const RenderView& view, const SceneLighting& lighting,
                           const TerrainDetail& detail) const {
  const gl::ShaderProgram& program = detail.error_px > 0.0 ? lod_program_ : program_;
  program.use();
  program.set("u_view_proj", view.view_projection);
  program.set("u_height_range_m", height_range_m_);
  set_lighting_uniforms(program, view.eye_m, lighting);
  set_material_uniforms(program);
  if (detail.error_px > 0.0) {
    draw_patches(view, detail);
  } else {
    draw_full_mesh(view);
  }
}

void TerrainRenderer::draw_full_mesh(const RenderView& view) const {
  glBindVertexArray(vao_.get());
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(view.view_projection);
  // Runs of visible chunks that follow each other in the index buffer go as one draw.
  std::vector<GLsizei> counts;
  std::vector<const void*> offsets;
  uint32_t run_end = UINT32_MAX;
  for (const TerrainChunk& chunk : chunks_) {
    if (!reflect::box_intersects_frustum(planes, {chunk.min_m, chunk.max_m})) continue;
    triangles_ += chunk.index_count / 3;
    if (chunk.first_index == run_end) {
      counts.back() += static_cast<GLsizei>(chunk.index_count);
    } else {
      counts.push_back(static_cast<GLsizei>(chunk.index_count));
      offsets.push_back(reinterpret_cast<const void*>(static_cast<uintptr_t>(chunk.first_index) *
                                                      sizeof(uint32_t)));
    }
    run_end = chunk.first_index + chunk.index_count;
  }
  if (counts.empty()) return;
  glMultiDrawElements(GL_TRIANGLES, counts.data(), GL_UNSIGNED_INT, offsets.data(),
                      static_cast<GLsizei>(counts.size()));
}

void TerrainRenderer::draw_patches(const RenderView& view, const TerrainDetail& detail) const {
  const std::array<glm::vec4, 6> planes = reflect::frustum_planes(view.view_projection);
  TerrainLodView lod_view;
  lod_view.eye_m = view.eye_m;
  lod_view.pixels_per_unit_slope = detail.pixels_per_unit_slope;
  lod_view.error_px = detail.error_px;
  const std::vector<TerrainLodPatch> patches =
      lod_tree_.select(lod_view, [&planes](const TerrainLodBox& box) {
        return reflect::box_intersects_frustum(planes, {box.min_m, box.max_m});
      });
  if (patches.empty()) return;
  triangles_ += terrain_lod_triangles(patches);
  std::vector<float> instances;
  instances.reserve(patches.size() * kInstanceFloats);
  for (const TerrainLodPatch& patch : patches) {
    // The top level never morphs: distances it cannot reach.
    const bool morphs = std::isfinite(patch.morph_end_m);
    instances.insert(instances.end(),
                     {static_cast<float>(patch.origin.x), static_cast<float>(patch.origin.y),
                      static_cast<float>(patch.step), morphs ? patch.morph_start_m : 1e30f,
                      morphs ? patch.morph_end_m : 2e30f});
  }
  // A new store each pass, so a capture's patches never overwrite ones still being drawn.
  glNamedBufferData(patch_instances_.get(),
                    static_cast<GLsizeiptr>(instances.size() * sizeof(float)), instances.data(),
                    GL_STREAM_DRAW);
  glVertexArrayVertexBuffer(patch_vao_.get(), 1, patch_instances_.get(), 0,
                            kInstanceFloats * sizeof(float));
  lod_program_.set("u_eye_m", view.eye_m);
  lod_program_.set("u_sample_spacing_m", sample_spacing_m_);
  lod_program_.set("u_heights_m", static_cast<int>(kHeightsUnit));
  lod_program_.set("u_normals", static_cast<int>(kNormalsUnit));
  glBindTextureUnit(kHeightsUnit, heights_.get());
  glBindTextureUnit(kNormalsUnit, normals_.get());
  glBindVertexArray(patch_vao_.get());
  glDrawElementsInstanced(GL_TRIANGLES, 6 * kTerrainLodPatchQuads * kTerrainLodPatchQuads,
                          GL_UNSIGNED_SHORT, nullptr, static_cast<GLsizei>(patches.size()));
}

}  // namespace tarn::render
