#include "gl/gl_error_log.h"

#include <epoxy/gl.h>

#include <cstdio>

namespace tarn::gl {

namespace {

// Enough to see what went wrong without flooding the log when an error repeats every frame.
constexpr size_t kPrintedErrors = 10;

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum /*severity*/,
                                 GLsizei /*length*/, const GLchar* message, const void* log) {
  if (type != GL_DEBUG_TYPE_ERROR) return;
  static_cast<GlErrorLog*>(const_cast<void*>(log))->record(message);
}

}  // namespace

std::unique_ptr<GlErrorLog> GlErrorLog::install() {
  auto log = std::unique_ptr<GlErrorLog>(new GlErrorLog());
  glEnable(GL_DEBUG_OUTPUT);
  // Errors only: the driver's performance and other notes are not failures.
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  glDebugMessageCallback(on_debug_message, log.get());
  return log;
}

GlErrorLog::~GlErrorLog() {
  glDebugMessageCallback(nullptr, nullptr);
}

void GlErrorLog::record(const char* message) {
  ++count_;
  if (first_.empty()) first_ = message ? message : "?";
  if (count_ <= kPrintedErrors) std::fprintf(stderr, "gl error: %s\n", message ? message : "?");
}

}  // namespace tarn::gl
