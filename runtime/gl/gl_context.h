#pragma once
// Where OpenGL comes from: a GLFW window (interactive) or an EGL context with no surface at
// all (headless: tests, benchmarks, machines without a display). Both give OpenGL 4.5 core
// through libepoxy; rendering itself always goes into framebuffer objects.

#include <memory>
#include <string>

#include "core/error.h"
#include "gl/gl_error_log.h"

struct GLFWwindow;

namespace tarn::gl {

inline constexpr int kGlMajor = 4;
inline constexpr int kGlMinor = 5;

class Window {
 public:
  // Fails with a readable reason when there is no display or no GL 4.5 context.
  static Result<std::unique_ptr<Window>> create(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void swap_buffers();
  void set_title(const std::string& title);
  // Framebuffer size in pixels (may differ from the window size on high-DPI screens).
  void framebuffer_size(int& width, int& height) const;
  // The GL errors of this window's context so far.
  const GlErrorLog& gl_errors() const { return *errors_; }

 private:
  explicit Window(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_;
  std::unique_ptr<GlErrorLog> errors_;
};

class HeadlessContext {
 public:
  // Mesa's surfaceless platform first (llvmpipe with no X server or GPU), then any EGL
  // device (vendor drivers).
  static Result<std::unique_ptr<HeadlessContext>> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;
  // The GL errors of this context so far.
  const GlErrorLog& gl_errors() const { return *errors_; }

 private:
  HeadlessContext(void* display, void* context) : display_(display), context_(context) {}
  void* display_;
  void* context_;
  std::unique_ptr<GlErrorLog> errors_;
};

// "OpenGL 4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)"
std::string describe_current_context();

// For a tool's summary line: "0 GL errors", "1 GL error".
std::string describe_gl_errors(const GlErrorLog& errors);
// The tool's exit status after its run: an Error naming the count and the first error when
// the context had any (a run with GL errors fails even if its output looks right).
Status check_no_gl_errors(const GlErrorLog& errors);

}  // namespace tarn::gl
