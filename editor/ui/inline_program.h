#pragma once
// GLSL programs whose source lives in the editor's own C++ files. The runtime's ShaderProgram
// builds only the shaders embedded from shaders/; the editor's overlay shaders are editor
// code and stay in editor/ui, so they are compiled here. Logs become one-line Errors.

#include <string_view>

#include "core/error.h"
#include "gl/gl_objects.h"

namespace tarn::editor {

// `name` labels errors ("mask overlay").
Result<gl::ProgramName> build_inline_program(std::string_view name, const char* vertex_source,
                                             const char* fragment_source);

}  // namespace tarn::editor
