cmake_minimum_required(VERSION 3.25)
# The one version number: the tools' --version (core/version.h, generated below), the installed
# CMake package and the Debian package all take it from here. CHANGELOG.md says what each has.
project(tarn VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TARN_WERROR "Treat compiler warnings as errors" OFF)
option(TARN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TARN_UNIT_TESTS_ONLY "Build only the pure libraries and their unit tests (no GL)" OFF)

# No implicit FMA contraction anywhere: GCC contracts by default even in ISO C++ mode, which
# would make simulation results, generated levels and golden images depend on the CPU.
add_compile_options(-ffp-contract=off)

include(cmake/TarnWarnings.cmake)
include(cmake/TarnDependencies.cmake)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)

enable_testing()

add_subdirectory(runtime)
add_subdirectory(editor)
include(cmake/TarnTools.cmake)
tarn_collect_tools(TARN_TOOL_TARGETS ${PROJECT_SOURCE_DIR}/runtime ${PROJECT_SOURCE_DIR}/editor)
include(cmake/TarnInstall.cmake)
include(cmake/TarnPackage.cmake)
add_subdirectory(tests)
