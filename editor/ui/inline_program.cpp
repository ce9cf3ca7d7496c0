#include "ui/inline_program.h"

#include <string>
#include <vector>

namespace tarn::editor {

namespace {

std::string one_line(std::vector<char> log) {
  log.push_back('\0');
  std::string text(log.data());
  for (char& c : text)
    c = c == '\n' ? ' ' : c;
  return text;
}

Result<gl::ShaderName> compile(std::string_view name, GLenum stage, const char* source) {
  gl::ShaderName shader(glCreateShader(stage));
  glShaderSource(shader.get(), 1, &source, nullptr);
  glCompileShader(shader.get());
  GLint ok = 0;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  GLint length = 0;
  glGetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader.get(), length, nullptr, log.data());
  return Error{std::string(name), stage == GL_VERTEX_SHADER ? "vertex shader" : "fragment shader",
               one_line(std::move(log))};
}

}  // namespace

Result<gl::ProgramName> build_inline_program(std::string_view name, const char* vertex_source,
                                             const char* fragment_source) {
  auto vertex = compile(name, GL_VERTEX_SHADER, vertex_source);
  if (!vertex) return vertex.error();
  auto fragment = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  if (!fragment) return fragment.error();
  gl::ProgramName program(glCreateProgram());
  glAttachShader(program.get(), vertex->get());
  glAttachShader(program.get(), fragment->get());
  glLinkProgram(program.get());
  GLint ok = 0;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (ok) return program;
  GLint length = 0;
  glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program.get(), length, nullptr, log.data());
  return Error{std::string(name), "link", one_line(std::move(log))};
}

}  // namespace tarn::editor
