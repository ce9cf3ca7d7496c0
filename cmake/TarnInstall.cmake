# `cmake --install`: the tools, the sample levels, the shader sources and the pure libraries
# with their headers and a CMake package (find_package(tarn) gives tarn::core, tarn::level,
# tarn::sim, tarn::reflect, tarn::assets and tarn::world). The layout under the prefix:
#   bin/                     every tool (TARN_TOOL_TARGETS, cmake/TarnTools.cmake)
#   share/tarn/levels/       the sample levels (twin-lakes, terraces)
#   share/tarn/shaders/      the GLSL sources; the binaries embed their own copy and never
#                            read these (they are for a renderer that embeds the scheduler)
#   share/doc/tarn/          README.md, CHANGELOG.md
#   include/tarn/            core/, level/, sim/, reflect/, assets/, world/ headers
#   lib/                     libtarn_*.a
#   lib/cmake/tarn/          tarnConfig.cmake, tarnConfigVersion.cmake, tarnTargets*.cmake
# Two components, which are also the two Debian packages (cmake/TarnPackage.cmake): runtime
# (bin, share) and development (include, lib).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ${TARN_TOOL_TARGETS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/levels/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tarn/levels
  COMPONENT runtime PATTERN "*.bak" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tarn/shaders
  COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# The pure libraries, static. Their private dependencies still reach a program that links
# them (nlohmann-json and OpenImageIO through level, tinygltf and stb through assets):
# tarnConfig.cmake finds each of them again.
set(TARN_EXPORTED_LIBRARIES core level sim reflect assets world)
foreach(name IN LISTS TARN_EXPORTED_LIBRARIES)
  set_target_properties(tarn_${name} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS tarn_${name} EXPORT tarnTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tarn)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/${name}/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tarn/${name} COMPONENT development
    FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tarn/core COMPONENT development)

set(TARN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tarn)
install(EXPORT tarnTargets NAMESPACE tarn:: DESTINATION ${TARN_CMAKE_DIR} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tarnConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tarnConfig.cmake INSTALL_DESTINATION ${TARN_CMAKE_DIR})
# Before 1.0 a minor version may break the API (CHANGELOG.md), so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tarnConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tarnConfig.cmake ${PROJECT_BINARY_DIR}/tarnConfigVersion.cmake
  DESTINATION ${TARN_CMAKE_DIR} COMPONENT development)
