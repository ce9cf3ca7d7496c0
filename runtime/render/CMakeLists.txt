add_library(tarn_render STATIC
  detail_normal_map.cpp
  gpu_wave_sim.cpp
  marker_renderer.cpp
  png_writer.cpp
  prop_renderer.cpp
  reflection_captures.cpp
  scene_renderer.cpp
  sky_renderer.cpp
  terrain_renderer.cpp
  tone_mapper.cpp
  underwater_pass.cpp
  water_heights.cpp
  water_renderer.cpp
  water_surface_effects.cpp)
target_link_libraries(tarn_render PUBLIC tarn_gl tarn_level tarn_reflect tarn_sim tarn_world PRIVATE tarn_assets tarn_warnings PkgConfig::OIIO)
