# Pure libraries: no OpenGL include path, so a stray GL include fails to compile. The ones
# cmake/TarnInstall.cmake installs (core, level, sim, reflect, assets, world) take
# tarn_warnings as $<BUILD_INTERFACE:...>, so the exported targets do not name it.
add_library(tarn_core STATIC
  core/camera.cpp
  core/error.cpp)
# Installed under include/tarn (cmake/TarnInstall.cmake), with the generated core/version.h.
target_include_directories(tarn_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(tarn_core PUBLIC glm::glm PRIVATE $<BUILD_INTERFACE:tarn_warnings>)

add_library(tarn_level STATIC
  level/atomic_file.cpp
  level/camera_path.cpp
  level/framing.cpp
  level/level.cpp
  level/level_images.cpp
  level/level_io.cpp
  level/level_schema.cpp
  level/shore_field.cpp
  level/spill_basin.cpp
  level/surface_settings.cpp
  level/terrain_grid.cpp
  level/terrain_lod.cpp
  level/terrain_mesh.cpp
  level/terrain_simplify.cpp
  level/underwater.cpp
  level/water_bounds.cpp
  level/water_outline.cpp)
target_link_libraries(tarn_level PUBLIC tarn_core PRIVATE $<BUILD_INTERFACE:tarn_warnings> nlohmann_json::nlohmann_json
  PkgConfig::OIIO)

# The height-field simulation. -O3 and the host's vector units: the inner loops are written to
# vectorise, and GCC 12 at -O2 does not. (Floating-point contraction is off project-wide, see
# the top-level CMakeLists.txt, so -march=native does not change results through FMA.)
add_library(tarn_sim STATIC
  sim/buoyancy.cpp
  sim/caustics.cpp
  sim/disturbances.cpp
  sim/excitement_foam.cpp
  sim/height_field.cpp
  sim/prop_motion.cpp
  sim/reference_step.cpp
  sim/sim_params.cpp
  sim/surface_domain.cpp
  sim/thread_pool.cpp)
target_link_libraries(tarn_sim PUBLIC tarn_level PRIVATE $<BUILD_INTERFACE:tarn_warnings>)
find_package(Threads REQUIRED)
target_link_libraries(tarn_sim PUBLIC Threads::Threads)
if(NOT TARN_SANITIZE)
  target_compile_options(tarn_sim PRIVATE -O3 -march=native)
  # The benchmark's yardstick stays a plain -O2 loop for generic x86-64.
  set_source_files_properties(sim/reference_step.cpp PROPERTIES COMPILE_OPTIONS "-O2;-march=x86-64;-mtune=generic")
endif()

# glTF 2.0 assets flattened into triangle lists, validated so malformed files fail cleanly.
add_library(tarn_assets STATIC assets/gltf_asset.cpp)
target_link_libraries(tarn_assets PUBLIC tarn_core PRIVATE $<BUILD_INTERFACE:tarn_warnings> TinyGLTF::TinyGLTF
  nlohmann_json::nlohmann_json PkgConfig::STB)

# The reflection scheduler: grading, priorities, budgets, coplanar groups and blend states.
add_library(tarn_reflect STATIC
  reflect/capture_sharing.cpp
  reflect/level_surfaces.cpp
  reflect/mirror.cpp
  reflect/occlusion.cpp
  reflect/reflection_scheduler.cpp
  reflect/trace.cpp
  reflect/view_geometry.cpp)
target_link_libraries(tarn_reflect PUBLIC tarn_level PRIVATE $<BUILD_INTERFACE:tarn_warnings> nlohmann_json::nlohmann_json)

# The world: a level's live state (water simulation, props in motion, the reflection scheduler
# per view, picking) and the plain FrameState the renderer draws. Pure, like the libraries above.
add_library(tarn_world STATIC
  world/picking.cpp
  world/prop_assets.cpp
  world/water_lod.cpp
  world/water_simulation.cpp
  world/water_sleep.cpp
  world/world.cpp)
target_link_libraries(tarn_world PUBLIC tarn_level tarn_sim tarn_reflect tarn_assets
  PRIVATE $<BUILD_INTERFACE:tarn_warnings>)

# The tools' shared command-line front-end over CLI11 (run_tool, the option declarations, the
# schedule and camera options). GL-free: the option parsers built on it are unit-tested.
add_library(tarn_tool_cli STATIC
  apps/common/command_line.cpp
  apps/common/shared_options.cpp
  apps/common/subcommands.cpp)
target_include_directories(tarn_tool_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps
  PRIVATE ${PROJECT_BINARY_DIR}/generated)  # core/version.h, for --version
target_link_libraries(tarn_tool_cli PUBLIC tarn_reflect CLI11::CLI11 PRIVATE tarn_warnings)

# tarn-viewer's command line, parsed without GL so the unit tests can cover it.
add_library(tarn_viewer_options STATIC apps/viewer/viewer_options.cpp)
target_link_libraries(tarn_viewer_options PUBLIC tarn_tool_cli PRIVATE tarn_warnings)

# tarn-sim's command line, likewise.
add_library(tarn_simtool_options STATIC apps/simtool/sim_options.cpp)
target_link_libraries(tarn_simtool_options PUBLIC tarn_tool_cli tarn_sim PRIVATE tarn_warnings)

# tarn-schedule: the scheduler alone along a camera path, no GPU, so it builds with the pure
# libraries (and under the sanitizers).
add_library(tarn_schedule_tool STATIC
  apps/schedule/schedule_options.cpp
  apps/schedule/schedule_run.cpp)
target_include_directories(tarn_schedule_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps)
target_link_libraries(tarn_schedule_tool PUBLIC tarn_tool_cli PRIVATE tarn_warnings)
add_executable(tarn-schedule apps/schedule/tarn_schedule_main.cpp)
target_link_libraries(tarn-schedule PRIVATE tarn_schedule_tool tarn_warnings)

# tarn-level and the glTF exporter, likewise GL-free.
add_subdirectory(apps/level_tool)

if(TARN_UNIT_TESTS_ONLY)
  return()
endif()

add_subdirectory(gl)
add_subdirectory(imgui_layer)
add_subdirectory(render)
add_subdirectory(apps)
