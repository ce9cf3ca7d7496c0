#include "gl/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <malloc.h>

#include <cstdlib>
#include <vector>

namespace tarn::gl {

namespace {

// Mesa's software rasteriser allocates and frees its per-frame scene and tile memory every
// frame; with glibc's defaults the large blocks go back to the kernel (munmap, heap trim) and
// come back as fresh zeroed pages, and the page faults cost more than the drawing: 97 ms
// against 30 ms per 640x360 frame of terraces measured. Keeping freed memory for reuse
// fixes that; it only changes when glibc returns memory, never what the program computes.
void keep_freed_memory_for_reuse() {
  static const bool once = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum: blocks below it come from the heap
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    return true;
  }();
  (void)once;
}

std::string glfw_error_text() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

Status check_version() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < kGlMajor * 10 + kGlMinor) {
    return Error{"", "OpenGL",
                 "4.5 core is needed, the driver gives " + std::to_string(major) + "." +
                     std::to_string(minor)};
  }
  return Ok{};
}

EGLContext create_context_on(EGLDisplay display) {
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return EGL_NO_CONTEXT;
  if (!eglBindAPI(EGL_OPENGL_API)) return EGL_NO_CONTEXT;
  // The default surface type is a window, which a surfaceless display has none of.
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) {
    return EGL_NO_CONTEXT;
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    kGlMajor,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    kGlMinor,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return EGL_NO_CONTEXT;
  // Surfaceless: everything renders into framebuffer objects.
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    return EGL_NO_CONTEXT;
  }
  return context;
}

}  // namespace

Result<std::unique_ptr<Window>> Window::create(int width, int height, const std::string& title) {
  keep_freed_memory_for_reuse();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    return Error{"", "display", "no display (DISPLAY is not set); use --headless"};
  }
  if (!glfwInit()) return Error{"", "display", "cannot open a window: " + glfw_error_text()};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGlMajor);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGlMinor);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    std::string reason = "cannot create an OpenGL 4.5 core window: " + glfw_error_text();
    glfwTerminate();
    return Error{"", "OpenGL", reason};
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  auto result = std::unique_ptr<Window>(new Window(window));
  if (Status version = check_version(); !version) return version.error();
  result->errors_ = GlErrorLog::install();
  return result;
}

Window::~Window() {
  errors_.reset();  // while the context is still current
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const {
  return glfwWindowShouldClose(window_);
}
void Window::swap_buffers() {
  glfwSwapBuffers(window_);
}
void Window::set_title(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}
void Window::framebuffer_size(int& width, int& height) const {
  glfwGetFramebufferSize(window_, &width, &height);
}

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create() {
  keep_freed_memory_for_reuse();
  // epoxy's own eglGetPlatformDisplay needs a display to exist first; the EXT entry point
  // fetched by name works from nothing.
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) {
    return Error{"", "EGL", "eglGetPlatformDisplayEXT is missing (install libegl-mesa0)"};
  }
  EGLDisplay display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLContext context = display != EGL_NO_DISPLAY ? create_context_on(display) : EGL_NO_CONTEXT;

  if (context == EGL_NO_CONTEXT) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint count = 0;
    if (query_devices && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLDeviceEXT device : devices) {
        display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (display == EGL_NO_DISPLAY) continue;
        context = create_context_on(display);
        if (context != EGL_NO_CONTEXT) break;
      }
    }
  }
  if (context == EGL_NO_CONTEXT) {
    return Error{"", "EGL", "no headless OpenGL 4.5 core context (Mesa surfaceless or device)"};
  }
  auto result = std::unique_ptr<HeadlessContext>(new HeadlessContext(display, context));
  if (Status version = check_version(); !version) return version.error();
  result->errors_ = GlErrorLog::install();
  return result;
}

HeadlessContext::~HeadlessContext() {
  errors_.reset();  // while the context is still current
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

std::string describe_current_context() {
  auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return "OpenGL " + text(GL_VERSION) + " / " + text(GL_RENDERER);
}

std::string describe_gl_errors(const GlErrorLog& errors) {
  return std::to_string(errors.count()) + (errors.count() == 1 ? " GL error" : " GL errors");
}

Status check_no_gl_errors(const GlErrorLog& errors) {
  if (errors.count() == 0) return Ok{};
  return Error{"", "OpenGL", describe_gl_errors(errors) + " (the first: " + errors.first() + ")"};
}

}  // namespace tarn::gl
