# Pure libraries: no OpenGL include path, so a stray GL include fails to compile.
add_library(tarn_core STATIC
  core/camera.cpp
  core/error.cpp)
target_include_directories(tarn_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tarn_core PUBLIC glm::glm PRIVATE tarn_warnings)

add_library(tarn_level STATIC
  level/atomic_file.cpp
  level/camera_path.cpp
  level/framing.cpp
  level/level.cpp
  level/level_images.cpp
  level/level_io.cpp)
target_link_libraries(tarn_level PUBLIC tarn_core PRIVATE tarn_warnings nlohmann_json::nlohmann_json
  PkgConfig::OIIO)

# tarn-viewer's command line, parsed without GL so the unit tests can cover it.
add_library(tarn_viewer_options STATIC apps/viewer/viewer_options.cpp)
target_include_directories(tarn_viewer_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(tarn_viewer_options PUBLIC tarn_core PRIVATE tarn_warnings)

if(TARN_UNIT_TESTS_ONLY)
  return()
endif()

add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(apps)
