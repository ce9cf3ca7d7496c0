#include "render/prop_renderer.h"

#include <cstdio>
#include <map>

#include "assets/gltf_asset.h"
#include "render/terrain_renderer.h"  // set_lighting_uniforms

namespace tarn::render {

namespace {

gl::Texture upload_rgba8(int width, int height, const uint8_t* rgba, bool srgb) {
  gl::Texture texture = gl::make_texture(GL_TEXTURE_2D);
  const GLuint t = texture.get();
  int levels = 1;
  for (int side = std::max(width, height); side > 1; side /= 2)
    ++levels;
  glTextureStorage2D(t, levels, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, width, height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(t, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glGenerateTextureMipmap(t);
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

}  // namespace

Result<PropRenderer> PropRenderer::create() {
  auto program = gl::ShaderProgram::build("prop.vert", "prop.frag");
  if (!program) return program.error();
  PropRenderer renderer(std::move(*program));
  const uint8_t white[4] = {255, 255, 255, 255};
  renderer.white_ = upload_rgba8(1, 1, white, false);
  return renderer;
}

size_t PropRenderer::upload(const assets::Asset& asset) {
  GpuAsset gpu;
  for (const assets::TextureImage& image : asset.textures) {
    gpu.textures.push_back(upload_rgba8(image.width, image.height, image.rgba8.data(), true));
  }
  for (const assets::MeshPart& part : asset.parts) {
    if (part.indices.empty()) continue;
    GpuPart p;
    std::vector<float> interleaved;
    interleaved.reserve(part.positions_m.size() * 8);
    for (size_t v = 0; v < part.positions_m.size(); ++v) {
      const glm::vec2 uv = part.uv0.empty() ? glm::vec2(0.0f) : part.uv0[v];
      interleaved.insert(interleaved.end(),
                         {part.positions_m[v].x, part.positions_m[v].y, part.positions_m[v].z,
                          part.normals[v].x, part.normals[v].y, part.normals[v].z, uv.x, uv.y});
    }
    p.vertices = gl::make_buffer();
    glNamedBufferStorage(p.vertices.get(),
                         static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                         interleaved.data(), 0);
    p.indices = gl::make_buffer();
    glNamedBufferStorage(p.indices.get(),
                         static_cast<GLsizeiptr>(part.indices.size() * sizeof(uint32_t)),
                         part.indices.data(), 0);
    p.index_count = static_cast<GLsizei>(part.indices.size());
    p.vao = gl::make_vertex_array();
    const GLuint vao = p.vao.get();
    glVertexArrayVertexBuffer(vao, 0, p.vertices.get(), 0, 8 * sizeof(float));
    glVertexArrayElementBuffer(vao, p.indices.get());
    for (GLuint a = 0; a < 3; ++a) {
      glEnableVertexArrayAttrib(vao, a);
      glVertexArrayAttribFormat(vao, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, a * 3 * sizeof(float));
      glVertexArrayAttribBinding(vao, a, 0);
    }
    if (part.material >= 0) {
      const assets::Material& m = asset.materials[static_cast<size_t>(part.material)];
      p.base_color_factor = m.base_color_factor;
      p.double_sided = m.double_sided;
      if (m.base_color_texture >= 0) {
        p.texture = gpu.textures[static_cast<size_t>(m.base_color_texture)].get();
      }
    }
    gpu.parts.push_back(std::move(p));
  }
  assets_.push_back(std::move(gpu));
  return assets_.size() - 1;
}

void PropRenderer::sync(const Level& level, const world::PropAssets& assets,
                        const std::filesystem::path& level_folder) {
  instances_.clear();
  for (const Prop& prop : level.props) {
    auto [it, first] = uploaded_.try_emplace(level_folder / prop.asset);
    if (first) {
      if (const assets::Asset* asset = assets.find(level_folder, prop.asset))
        it->second = upload(*asset);
    }
    if (it->second) {
      instances_.push_back(Instance{*it->second, glm::mat4(1.0f)});
    } else {
      instances_.push_back(std::nullopt);
    }
  }
}

void PropRenderer::set_poses(std::span<const glm::mat4> poses) {
  for (size_t i = 0; i < instances_.size() && i < poses.size(); ++i) {
    if (instances_[i]) instances_[i]->model = poses[i];
  }
}

size_t PropRenderer::drawn_prop_count() const {
  size_t n = 0;
  for (const auto& instance : instances_)
    n += instance ? 1 : 0;
  return n;
}

void PropRenderer::draw(const glm::mat4& view_projection, glm::vec3 eye_m,
                        const SceneLighting& lighting) const {
  if (drawn_prop_count() == 0) return;
  program_.use();
  program_.set("u_view_proj", view_projection);
  program_.set("u_base_color_texture", 0);
  set_lighting_uniforms(program_, eye_m, lighting);
  const GLboolean culling = glIsEnabled(GL_CULL_FACE);
  for (const auto& instance : instances_) {
    if (!instance) continue;
    program_.set("u_model", instance->model);
    program_.set("u_normal_matrix", glm::transpose(glm::inverse(instance->model)));
    for (const GpuPart& part : assets_[instance->asset].parts) {
      program_.set("u_base_color_factor", part.base_color_factor);
      glBindTextureUnit(0, part.texture != 0 ? part.texture : white_.get());
      if (culling && part.double_sided) glDisable(GL_CULL_FACE);
      glBindVertexArray(part.vao.get());
      glDrawElements(GL_TRIANGLES, part.index_count, GL_UNSIGNED_INT, nullptr);
      if (culling && part.double_sided) glEnable(GL_CULL_FACE);
    }
  }
}

}  // namespace tarn::render
