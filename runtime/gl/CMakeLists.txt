set(TARN_SHADER_FILES
  caustics.frag
  caustics.vert
  common/caustics.glsl
  common/foam.glsl
  common/lighting.glsl
  common/noise.glsl
  common/shoreline.glsl
  common/terrain_material.glsl
  common/terrain_shading.glsl
  common/flow.glsl
  common/tone_balance.glsl
  common/underwater.glsl
  common/water_mask.glsl
  foam_update.comp
  fullscreen.vert
  marker.frag
  marker.vert
  mask_positions.frag
  mask_positions.vert
  mask_tint.frag
  prop.frag
  prop.vert
  sky.frag
  sky.vert
  terrain.frag
  terrain.vert
  terrain_lod.frag
  terrain_lod.vert
  tone_map.frag
  underwater_fog.frag
  water.frag
  water.vert
  water_cutoff.frag
  wave_advect.comp
  wave_drop.comp
  wave_footprint.comp
  wave_obstacle.comp
  wave_ripples.comp
  wave_step.comp)
set(TARN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
list(TRANSFORM TARN_SHADER_FILES PREPEND ${TARN_SHADER_DIR}/ OUTPUT_VARIABLE TARN_SHADER_PATHS)
# A list cannot cross the command line as is: its ';' would split the argument.
string(REPLACE ";" "|" TARN_SHADER_LIST "${TARN_SHADER_FILES}")
set(EMBEDDED_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${TARN_SHADER_DIR} -DOUTPUT=${EMBEDDED_SHADERS_CPP}
          -DFILES=${TARN_SHADER_LIST} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${TARN_SHADER_PATHS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(tarn_gl STATIC
  gl_context.cpp
  gl_error_log.cpp
  render_target.cpp
  shader_program.cpp
  ${EMBEDDED_SHADERS_CPP})
target_include_directories(tarn_gl PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_compile_definitions(tarn_gl PUBLIC GLFW_INCLUDE_NONE)
target_link_libraries(tarn_gl PUBLIC tarn_core PkgConfig::EPOXY PkgConfig::GLFW PRIVATE tarn_warnings)
