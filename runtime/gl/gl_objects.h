#pragma once
// Move-only owners for OpenGL object names, so every buffer, texture and framebuffer is
// deleted exactly once, on the context that made it.

#include <epoxy/gl.h>

#include <utility>

namespace tarn::gl {

template <void (*Delete)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint name) : name_(name) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset() {
    if (name_ != 0) Delete(name_);
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

namespace detail {
inline void delete_buffer(GLuint n) {
  glDeleteBuffers(1, &n);
}
inline void delete_vertex_array(GLuint n) {
  glDeleteVertexArrays(1, &n);
}
inline void delete_texture(GLuint n) {
  glDeleteTextures(1, &n);
}
inline void delete_framebuffer(GLuint n) {
  glDeleteFramebuffers(1, &n);
}
inline void delete_renderbuffer(GLuint n) {
  glDeleteRenderbuffers(1, &n);
}
inline void delete_program(GLuint n) {
  glDeleteProgram(n);
}
inline void delete_shader(GLuint n) {
  glDeleteShader(n);
}
inline void delete_query(GLuint n) {
  glDeleteQueries(1, &n);
}
}  // namespace detail

using Buffer = Handle<detail::delete_buffer>;
using VertexArray = Handle<detail::delete_vertex_array>;
using Texture = Handle<detail::delete_texture>;
using Framebuffer = Handle<detail::delete_framebuffer>;
using Renderbuffer = Handle<detail::delete_renderbuffer>;
using ProgramName = Handle<detail::delete_program>;
using ShaderName = Handle<detail::delete_shader>;
using Query = Handle<detail::delete_query>;

// Named creation through direct state access (GL 4.5).
inline Buffer make_buffer() {
  GLuint n = 0;
  glCreateBuffers(1, &n);
  return Buffer(n);
}
inline VertexArray make_vertex_array() {
  GLuint n = 0;
  glCreateVertexArrays(1, &n);
  return VertexArray(n);
}
inline Texture make_texture(GLenum target) {
  GLuint n = 0;
  glCreateTextures(target, 1, &n);
  return Texture(n);
}
inline Framebuffer make_framebuffer() {
  GLuint n = 0;
  glCreateFramebuffers(1, &n);
  return Framebuffer(n);
}
inline Query make_query(GLenum target) {
  GLuint n = 0;
  glCreateQueries(target, 1, &n);
  return Query(n);
}

}  // namespace tarn::gl
