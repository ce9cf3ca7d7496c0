#include "gl/shader_program.h"

#include <initializer_list>
#include <map>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

namespace tarn::gl {

// Generated at build time from shaders/ (cmake/EmbedShaders.cmake).
const std::map<std::string_view, std::string_view>& embedded_shaders();

namespace {

constexpr int kMaxIncludeDepth = 8;

Result<std::string> expand(std::string_view name, int depth) {
  const auto& files = embedded_shaders();
  auto it = files.find(name);
  if (it == files.end()) return Error{std::string(name), "shader", "not embedded in this build"};
  if (depth > kMaxIncludeDepth)
    return Error{std::string(name), "shader", "#include nests too deep"};
  std::string out;
  std::string_view text = it->second;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (line.starts_with("#include \"")) {
      const size_t close = line.find('"', 10);
      if (close == std::string_view::npos) {
        return Error{std::string(name), "shader", "malformed #include line"};
      }
      auto included = expand(line.substr(10, close - 10), depth + 1);
      if (!included) return included.error();
      out += *included;
    } else {
      out += line;
      out += '\n';
    }
  }
  return out;
}

// A shader's or program's info log on one line (the Error contract is one line).
template <typename GetIv, typename GetLog>
std::string info_log(GLuint name, GetIv get_iv, GetLog get_log) {
  GLint length = 0;
  get_iv(name, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(std::max(length, 1)), '\0');
  get_log(name, length, nullptr, log.data());
  std::string reason(log.data());
  for (char& c : reason)
    c = c == '\n' ? ' ' : c;
  return reason;
}

Result<ShaderName> compile(GLenum stage, std::string_view file) {
  auto source = shader_source(file);
  if (!source) return source.error();
  ShaderName shader(glCreateShader(stage));
  const char* text = source->c_str();
  glShaderSource(shader.get(), 1, &text, nullptr);
  glCompileShader(shader.get());
  GLint ok = 0;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok)
    return Error{std::string(file), "compile",
                 info_log(shader.get(), glGetShaderiv, glGetShaderInfoLog)};
  return shader;
}

Result<ProgramName> link(std::initializer_list<GLuint> shaders, const std::string& files) {
  ProgramName program(glCreateProgram());
  for (GLuint shader : shaders)
    glAttachShader(program.get(), shader);
  glLinkProgram(program.get());
  GLint ok = 0;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok)
    return Error{files, "link", info_log(program.get(), glGetProgramiv, glGetProgramInfoLog)};
  return program;
}

}  // namespace

Result<std::string> shader_source(std::string_view name) {
  return expand(name, 0);
}

Result<ShaderProgram> ShaderProgram::build(std::string_view vertex_file,
                                           std::string_view fragment_file) {
  auto vertex = compile(GL_VERTEX_SHADER, vertex_file);
  if (!vertex) return vertex.error();
  auto fragment = compile(GL_FRAGMENT_SHADER, fragment_file);
  if (!fragment) return fragment.error();
  auto program = link({vertex->get(), fragment->get()},
                      std::string(vertex_file) + " + " + std::string(fragment_file));
  if (!program) return program.error();
  return ShaderProgram(std::move(*program));
}

Result<ShaderProgram> ShaderProgram::build_compute(std::string_view compute_file) {
  auto compute = compile(GL_COMPUTE_SHADER, compute_file);
  if (!compute) return compute.error();
  auto program = link({compute->get()}, std::string(compute_file));
  if (!program) return program.error();
  return ShaderProgram(std::move(*program));
}

void ShaderProgram::set(const char* uniform, float v) const {
  glProgramUniform1f(program_.get(), location(uniform), v);
}
void ShaderProgram::set(const char* uniform, int v) const {
  glProgramUniform1i(program_.get(), location(uniform), v);
}
void ShaderProgram::set(const char* uniform, glm::vec2 v) const {
  glProgramUniform2fv(program_.get(), location(uniform), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* uniform, glm::ivec2 v) const {
  glProgramUniform2i(program_.get(), location(uniform), v.x, v.y);
}
void ShaderProgram::set(const char* uniform, glm::vec3 v) const {
  glProgramUniform3fv(program_.get(), location(uniform), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* uniform, glm::vec4 v) const {
  glProgramUniform4fv(program_.get(), location(uniform), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* uniform, const glm::mat4& m) const {
  glProgramUniformMatrix4fv(program_.get(), location(uniform), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace tarn::gl
