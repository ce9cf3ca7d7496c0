# tarn-level: the level from the command line (info, validate, set, fill, export). GL-free: the
# subcommands and the glTF exporter are libraries the editor (File > Export) and the unit tests
# link, and the tool builds with the pure libraries, also under the sanitizers.

# The glTF exporter: a level as one .glb/.gltf, through tinygltf's writer.
add_library(tarn_level_export STATIC gltf_export.cpp)
target_include_directories(tarn_level_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tarn_level_export PUBLIC tarn_level PRIVATE tarn_assets tarn_warnings
  TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

add_library(tarn_level_tool STATIC level_commands.cpp)
target_link_libraries(tarn_level_tool PUBLIC tarn_tool_cli tarn_level_export PRIVATE tarn_editor_model
  tarn_warnings nlohmann_json::nlohmann_json)

add_executable(tarn-level tarn_level_main.cpp)
target_link_libraries(tarn-level PRIVATE tarn_level_tool tarn_warnings)
