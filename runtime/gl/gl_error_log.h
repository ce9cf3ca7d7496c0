#pragma once
// Counts the GL errors of the current context through KHR_debug (core in OpenGL 4.3): every
// message of type GL_DEBUG_TYPE_ERROR is counted and the first few printed to stderr, so no
// failed call goes unnoticed. Each context (gl::Window, gl::HeadlessContext) owns one; the
// tools print the count in their summary lines and fail when it is not zero, the GL tests
// assert it is zero.

#include <cstddef>
#include <memory>
#include <string>

namespace tarn::gl {

class GlErrorLog {
 public:
  // Starts counting on the context current now.
  static std::unique_ptr<GlErrorLog> install();
  ~GlErrorLog();
  GlErrorLog(const GlErrorLog&) = delete;
  GlErrorLog& operator=(const GlErrorLog&) = delete;

  size_t count() const { return count_; }
  // The first error's message, empty when there was none.
  const std::string& first() const { return first_; }
  // Called by the driver (through the debug callback).
  void record(const char* message);

 private:
  GlErrorLog() = default;
  size_t count_ = 0;
  std::string first_;
};

}  // namespace tarn::gl
