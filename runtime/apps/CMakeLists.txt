# Thin mains. Every binary lands in build/bin/.

# Generates the sample levels under levels/ (their committed images are its output).
# The big level (generated at build time, `make big-level`; tarn-bench scale resamples it).
add_library(tarn_big_level STATIC levelgen/big_level.cpp)
target_link_libraries(tarn_big_level PUBLIC tarn_level PRIVATE tarn_warnings)

add_executable(tarn-levelgen
  levelgen/sample_levels.cpp
  levelgen/sample_props.cpp
  levelgen/tarn_levelgen_main.cpp)
target_link_libraries(tarn-levelgen PRIVATE tarn_big_level tarn_level tarn_tool_cli tarn_warnings
  TinyGLTF::TinyGLTF)

add_executable(tarn-viewer
  viewer/tarn_viewer_main.cpp
  viewer/viewer_app.cpp)
target_link_libraries(tarn-viewer PRIVATE tarn_assets tarn_viewer_options tarn_render tarn_imgui_layer tarn_warnings)

add_executable(tarn-sim
  simtool/sim_runs.cpp
  simtool/tarn_sim_main.cpp)
target_link_libraries(tarn-sim PRIVATE tarn_simtool_options tarn_render tarn_warnings
  nlohmann_json::nlohmann_json PkgConfig::OIIO)
