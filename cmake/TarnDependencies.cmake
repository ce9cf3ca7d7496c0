# Every dependency comes from a Debian package (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# OpenImageIO's CMake config lists /usr/include/opencv4, which Debian does not ship unless
# OpenCV is installed; pkg-config gives the same library without that stray directory.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(GTest REQUIRED)
# glTF assets are loaded by a pure library (tarn_assets), so the unit-test-only build needs it too.
find_package(TinyGLTF REQUIRED)
# The tools' command lines (runtime/apps/common); header-only, and the option parsers are linked
# into the unit tests, so the unit-test-only build needs it too.
find_package(CLI11 2.1 REQUIRED CONFIG)
# stb_image, the decoder tinygltf uses: the loader reads an image's header with it first.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

if(NOT TARN_UNIT_TESTS_ONLY)
  find_package(benchmark REQUIRED)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

  # Debian's libimgui-dev ships libimgui.a and the headers; the GLFW and OpenGL3 backends
  # are only sources, so they are compiled here, with epoxy as the GL loader.
  set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # brings libstb, which it needs
  find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
  add_library(imgui_backends STATIC
    ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
    ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
  target_include_directories(imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
  target_compile_definitions(imgui_backends PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
  target_compile_options(imgui_backends PRIVATE -include epoxy/gl.h)
  target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY PkgConfig::GLFW)
endif()
