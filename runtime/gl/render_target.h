#pragma once
// An offscreen framebuffer: a colour texture and a depth texture of one size. The scene
// always renders into one of these; the window blits it to the screen and headless runs
// read it back.

#include <cstdint>
#include <vector>

#include "gl/gl_objects.h"

namespace tarn::gl {

class RenderTarget {
 public:
  RenderTarget(int width, int height, GLenum color_format = GL_RGBA8);

  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return framebuffer_.get(); }
  GLuint color_texture() const { return color_.get(); }
  GLuint depth_texture() const { return depth_.get(); }

  void bind() const;  // binds for drawing and sets the viewport
  // RGB8 pixels, top row first (image order, not GL's bottom-up order).
  std::vector<uint8_t> read_rgb8() const;
  // Copies the colour into the currently bound draw framebuffer at (0, 0, w, h).
  void blit_to(GLuint draw_framebuffer, int width, int height) const;

 private:
  int width_;
  int height_;
  Texture color_;
  Texture depth_;
  Framebuffer framebuffer_;
};

// RGB8 pixels of a framebuffer's colour buffer (GL_BACK of framebuffer 0 reads the window as
// drawn so far), top row first.
std::vector<uint8_t> read_framebuffer_rgb8(GLuint framebuffer, GLenum read_buffer, int width,
                                           int height);

}  // namespace tarn::gl
