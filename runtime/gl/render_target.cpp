#include "gl/render_target.h"

#include <cstring>

namespace tarn::gl {

RenderTarget::RenderTarget(int width, int height, GLenum color_format)
    : width_(width),
      height_(height),
      color_(make_texture(GL_TEXTURE_2D)),
      depth_(make_texture(GL_TEXTURE_2D)),
      framebuffer_(make_framebuffer()) {
  glTextureStorage2D(color_.get(), 1, color_format, width, height);
  glTextureParameteri(color_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(color_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(color_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(color_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureStorage2D(depth_.get(), 1, GL_DEPTH_COMPONENT32F, width, height);
  glTextureParameteri(depth_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(depth_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glNamedFramebufferTexture(framebuffer_.get(), GL_COLOR_ATTACHMENT0, color_.get(), 0);
  glNamedFramebufferTexture(framebuffer_.get(), GL_DEPTH_ATTACHMENT, depth_.get(), 0);
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glViewport(0, 0, width_, height_);
}

std::vector<uint8_t> RenderTarget::read_rgb8() const {
  return read_framebuffer_rgb8(framebuffer_.get(), GL_COLOR_ATTACHMENT0, width_, height_);
}

std::vector<uint8_t> read_framebuffer_rgb8(GLuint framebuffer, GLenum read_buffer, int width,
                                           int height) {
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> pixels(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadBuffer(read_buffer);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
  // GL's first row is the bottom one.
  std::vector<uint8_t> flipped(pixels.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(&flipped[static_cast<size_t>(y) * row],
                &pixels[static_cast<size_t>(height - 1 - y) * row], row);
  }
  return flipped;
}

void RenderTarget::blit_to(GLuint draw_framebuffer, int width, int height) const {
  glBlitNamedFramebuffer(framebuffer_.get(), draw_framebuffer, 0, 0, width_, height_, 0, 0, width,
                         height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

}  // namespace tarn::gl
