#pragma once
// GLSL programs built from the shader sources embedded in the binary (shaders/, with
// `#include "common/..."` expanded), with compile and link logs turned into Errors.

#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "core/error.h"
#include "gl/gl_objects.h"

namespace tarn::gl {

// The text of an embedded shader file, with #include lines expanded; an Error names the
// file when it or an include is missing.
Result<std::string> shader_source(std::string_view name);

class ShaderProgram {
 public:
  // e.g. build("terrain.vert", "terrain.frag")
  static Result<ShaderProgram> build(std::string_view vertex_file, std::string_view fragment_file);
  // A compute program, e.g. build_compute("wave_step.comp").
  static Result<ShaderProgram> build_compute(std::string_view compute_file);

  void use() const { glUseProgram(program_.get()); }
  GLuint name() const { return program_.get(); }

  void set(const char* uniform, float v) const;
  void set(const char* uniform, int v) const;
  void set(const char* uniform, glm::vec2 v) const;
  void set(const char* uniform, glm::ivec2 v) const;
  void set(const char* uniform, glm::vec3 v) const;
  void set(const char* uniform, glm::vec4 v) const;
  void set(const char* uniform, const glm::mat4& m) const;

 private:
  explicit ShaderProgram(ProgramName program) : program_(std::move(program)) {}
  GLint location(const char* uniform) const {
    return glGetUniformLocation(program_.get(), uniform);
  }
  ProgramName program_;
};

}  // namespace tarn::gl
