# `cpack -G DEB` (in the build folder, after a build): two Debian packages from the install
# components of cmake/TarnInstall.cmake, at the project's version:
#   tarn      the tools, the sample levels, the shader sources, README and CHANGELOG
#             (component runtime); its shared-library dependencies by dpkg-shlibdeps
#   tarn-dev  the pure libraries, their headers and the CMake package (component development);
#             depends on the -dev packages of what those libraries use
# The binaries are stripped. tarn_sim is compiled for the build machine's CPU (-march=native,
# runtime/CMakeLists.txt), so a package runs on CPUs with at least the build machine's vector
# units: build it on the oldest CPU it must run on.
set(CPACK_PACKAGE_NAME tarn)
set(CPACK_PACKAGE_VENDOR "tarn")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: each package's synopsis is its description's first line.
set(CPACK_PACKAGE_CONTACT "tarn maintainers <maintainers@users.noreply.tarn.example>")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # NAME_VERSION_ARCH.deb

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME tarn)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION games)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
  "level editor and runtime for games with many small bodies of water
tarn-editor paints lakes, ponds and streams over a terrain, each at its own height;
tarn-viewer renders a level with simulated water and planar reflections chosen each
frame by a reflection scheduler (OpenGL 4.5, also headless through EGL); tarn-schedule,
tarn-sim and tarn-levelgen run the scheduler, the water simulation and the sample level
generator on their own. The sample levels are in /usr/share/tarn/levels.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME tarn-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What tarnConfig.cmake finds again (the static libraries' own dependencies).
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "libglm-dev, nlohmann-json3-dev (>= 3.10), libopenimageio-dev, libtinygltf-dev, libstb-dev, pkg-config")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
  "tarn's pure libraries, headers and CMake package
The GL-free libraries of tarn as static libraries with find_package(tarn) targets:
tarn::reflect (the reflection scheduler: which planar reflections a renderer should
re-capture each frame, within a budget, and how to blend them), tarn::level (the level
format), tarn::sim (height-field water), tarn::assets (glTF loading), tarn::world (a
level's live state) and tarn::core.")

include(CPack)
