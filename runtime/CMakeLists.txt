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

if(TARN_UNIT_TESTS_ONLY)
  return()
endif()

add_subdirectory(gl)
add_subdirectory(render)
add_subdirectory(apps)
