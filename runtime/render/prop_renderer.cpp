#include "render/prop_renderer.h"

#include <cstdio>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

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

// The level's placement of a prop: origin at its position, turned by yaw about +Y, scaled.
glm::mat4 placement(const Prop& prop) {
  return glm::translate(glm::mat4(1.0f), glm::vec3(prop.position_m)) *
         glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(prop.yaw_deg)),
                     glm::vec3(0, 1, 0)) *
         glm::scale(glm::mat4(1.0f), glm::vec3(static_cast<float>(prop.scale)));
}

}  // namespace

Result<PropRenderer> PropRenderer::create(const Level& level,
                                          const std::filesystem::path& level_folder) {
  auto program = gl::ShaderProgram::build("prop.vert", "prop.frag");
  if (!program) return program.error();
  PropRenderer renderer(std::move(*program));
  const uint8_t white[4] = {255, 255, 255, 255};
  renderer.white_ = upload_rgba8(1, 1, white, false);

  std::map<std::string, std::optional<size_t>> loaded;  // asset path -> index, nullopt: broken
  for (size_t i = 0; i < level.props.size(); ++i) {
    const Prop& prop = level.props[i];
    auto [it, first] = loaded.try_emplace(prop.asset);
    if (first) {
      const std::filesystem::path path = level_folder / prop.asset;
      std::error_code ec;
      if (std::filesystem::is_regular_file(path, ec)) {
        auto asset = assets::load_gltf_asset(path);
        if (!asset) {
          std::fprintf(stderr, "warning: %s; props[%zu] is left out\n",
                       asset.error().message().c_str(), i);
        } else {
          GpuAsset gpu;
          for (const assets::TextureImage& image : asset->textures) {
            gpu.textures.push_back(
                upload_rgba8(image.width, image.height, image.rgba8.data(), true));
          }
          for (const assets::MeshPart& part : asset->parts) {
            if (part.indices.empty()) continue;
            GpuPart p;
            std::vector<float> interleaved;
            interleaved.reserve(part.positions_m.size() * 8);
            for (size_t v = 0; v < part.positions_m.size(); ++v) {
              const glm::vec2 uv = part.uv0.empty() ? glm::vec2(0.0f) : part.uv0[v];
              interleaved.insert(
                  interleaved.end(),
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
              glVertexArrayAttribFormat(vao, a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE,
                                        a * 3 * sizeof(float));
              glVertexArrayAttribBinding(vao, a, 0);
            }
            if (part.material >= 0) {
              const assets::Material& m = asset->materials[static_cast<size_t>(part.material)];
              p.base_color_factor = m.base_color_factor;
              p.double_sided = m.double_sided;
              if (m.base_color_texture >= 0) {
                p.texture = gpu.textures[static_cast<size_t>(m.base_color_texture)].get();
              }
            }
            gpu.parts.push_back(std::move(p));
          }
          it->second = renderer.assets_.size();
          renderer.assets_.push_back(std::move(gpu));
          renderer.asset_bounds_.push_back({asset->bounds_min_m, asset->bounds_max_m});
        }
      }
    }
    if (it->second) {
      renderer.instances_.push_back(Instance{*it->second, placement(prop)});
      renderer.shapes_.push_back(renderer.asset_bounds_[*it->second]);
    } else {
      renderer.instances_.push_back(std::nullopt);
      renderer.shapes_.push_back(std::nullopt);
    }
  }
  return renderer;
}

void PropRenderer::update(const sim::PropMotion& motion) {
  for (size_t i = 0; i < instances_.size() && i < motion.size(); ++i) {
    if (instances_[i] && motion.present(i)) instances_[i]->model = motion.model_matrix(i);
  }
}

size_t PropRenderer::drawn_prop_count() const {
  size_t n = 0;
  for (const auto& instance : instances_)
    n += instance ? 1 : 0;
  return n;
}

void PropRenderer::draw(const glm::mat4& view_projection, glm::vec3 eye_m,
                        const SceneLighting& lighting, glm::vec4 clip_plane_world) const {
  if (drawn_prop_count() == 0) return;
  program_.use();
  program_.set("u_view_proj", view_projection);
  program_.set("u_clip_plane_world", clip_plane_world);
  program_.set("u_base_color_texture", 0);
  set_lighting_uniforms(program_, eye_m, lighting);
  glEnable(GL_CLIP_DISTANCE0);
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
  glDisable(GL_CLIP_DISTANCE0);
}

}  // namespace tarn::render
