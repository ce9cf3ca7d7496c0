#pragma once
// Draws one world::FrameState into a render target: the reflection captures it asks for, the
// opaque scene (sky, terrain, props, markers) into HDR, a copy of its colour and depth for
// refraction, the water cut-off mask, the water, and the tone map. It owns GPU resources only
// (shaders, meshes, textures, the captures of each view); what to draw, capture and simulate
// is the world's decision (world/world.h), and what it measures goes back in a FrameReport.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/camera.h"
#include "gl/render_target.h"
#include "level/level.h"
#include "render/marker_renderer.h"
#include "render/prop_renderer.h"
#include "render/reflection_captures.h"
#include "render/scene_lighting.h"
#include "render/sky_renderer.h"
#include "render/terrain_renderer.h"
#include "render/tone_mapper.h"
#include "render/underwater_pass.h"
#include "render/water_renderer.h"
#include "world/frame_state.h"
#include "world/prop_assets.h"
#include "world/world.h"

namespace tarn::render {

class SceneRenderer {
 public:
  // The level's terrain and props (their assets from `assets`, relative to level_folder).
  // Needs a current GL context.
  static Result<SceneRenderer> create(const Level& level, const world::PropAssets& assets,
                                      const std::filesystem::path& level_folder);

  // Takes an edited level's props (the terrain stays; a new terrain needs a new renderer).
  // The water follows the frame states by itself.
  void sync_props(const Level& level, const world::PropAssets& assets,
                  const std::filesystem::path& level_folder) {
    props_.sync(level, assets, level_folder);
  }

  // Carries out the frame's captures and GPU water work, renders into an RGBA16F target of
  // target's size, then tone-maps into target. Returns the capture timings that arrived and,
  // when the frame asks for occlusion, the visible water pixels of the view's previous frame
  // (read after this frame is drawn, without waiting unless set_occlusion_readback_waits).
  // With the eye in a surface's water (frame.eye_surface) and the underwater effect on, the
  // scene and its water are fogged with that surface's fog before the tone map.
  // Fails only when the GPU water cannot be set up.
  Result<world::FrameReport> render(const world::FrameState& frame, const gl::RenderTarget& target);
  // The last render()'s scene in linear light (RGBA, 4 floats per pixel, bottom row first),
  // before the tone map: what tests measure light in.
  std::vector<float> read_linear_rgba() const;
  // GPU milliseconds of the captures whose timings the last render() returned, summed; 0
  // until any arrive (a frame or two after the captures), so read it as a trailing figure.
  double last_capture_gpu_ms() const { return last_capture_gpu_ms_; }

  const SceneLighting& lighting() const { return lighting_; }
  // The terrain LOD's screen-space error bound, pixels at the output's size (0: the full
  // mesh, no LOD); reflection captures use kCaptureTerrainErrorBias times it.
  void set_terrain_error_px(double error_px) { terrain_error_px_ = error_px; }
  double terrain_error_px() const { return terrain_error_px_; }
  // The water grids' LOD bound (WaterRenderer::set_lod_px; 0: a vertex per cell).
  void set_water_lod_px(double max_cell_px) { water_.set_lod_px(max_cell_px); }
  double water_lod_px() const { return water_.lod_px(); }
  // Water triangles the last render() drew (the main view: captures draw no water).
  size_t last_water_triangles() const { return last_water_triangles_; }
  // Terrain triangles the last render() drew in the main view and in its captures.
  size_t last_main_terrain_triangles() const { return last_main_terrain_triangles_; }
  size_t last_capture_terrain_triangles() const { return last_capture_terrain_triangles_; }
  void set_exposure(float exposure) { lighting_.exposure = exposure; }
  // See WaterRenderer::set_heights_view (a debug view, not a level setting).
  void set_heights_view(float saturate_m) { water_.set_heights_view(saturate_m); }
  float heights_view() const { return water_.heights_view(); }
  // How the water looks reflections up in its captures (see WaterRenderer; a view setting,
  // not a level's), and the march's step counts.
  void set_reflection_lookup(ReflectionLookup lookup) { water_.set_reflection_lookup(lookup); }
  ReflectionLookup reflection_lookup() const { return water_.reflection_lookup(); }
  void set_reflection_march(ReflectionMarch march) { water_.set_reflection_march(march); }
  // The water pass's benchmark queries (off by default) and the last frame's results, read
  // waiting for the GPU.
  void set_water_probes(WaterPassProbes probes) { water_.set_probes(probes); }
  const WaterRenderer& water() const { return water_; }
  WaterPassMeasurement read_water_probes() const { return water_.read_probes(); }
  // Whether the previous frame's visible-pixel counts are waited for when they have not
  // arrived yet. Off (windows, the editor), a late count is skipped and the world plans that
  // frame by the bounds: nothing stalls, but the plans depend on the GPU's timing. On (headless
  // renders, tests), the same command gives the same plans; the wait is for a frame the GPU has
  // had a whole frame's time to finish.
  void set_occlusion_readback_waits(bool wait) { occlusion_readback_waits_ = wait; }
  void set_markers(std::vector<Marker> markers) { markers_ = std::move(markers); }
  const reflect::ReflectionViewOptions& reflection_view_options() const { return mirror_; }
  // The last render()'s water mask, one byte per pixel (non-zero where water is the nearest
  // thing), top row first like RenderTarget::read_rgb8. Benchmarks score water pixels with it.
  std::vector<uint8_t> read_water_mask() const;
  // A GPU-simulated surface's heights, read back (empty for CPU surfaces).
  std::vector<float> gpu_heights(int surface_id) const { return water_.gpu_heights(surface_id); }

 private:
  SceneRenderer(SkyRenderer sky, TerrainRenderer terrain, PropRenderer props,
                MarkerRenderer markers, WaterRenderer water, ToneMapper tone_mapper,
                UnderwaterPass underwater)
      : sky_(std::move(sky)),
        terrain_(std::move(terrain)),
        props_(std::move(props)),
        marker_renderer_(std::move(markers)),
        water_(std::move(water)),
        tone_mapper_(std::move(tone_mapper)),
        underwater_(std::move(underwater)) {}
  // Sky, terrain, props and markers for one view into the bound target (cleared by the caller).
  void draw_opaque(const RenderView& view, const TerrainDetail& terrain_detail) const;
  void resize(int width, int height);
  void capture_reflections(const world::FrameState& frame, ReflectionCaptures& captures,
                           glm::ivec2 size_px);
  std::vector<SurfaceReflection> surface_reflections(const world::FrameState& frame,
                                                     const ReflectionCaptures& captures) const;
  // The surfaces whose heights the terrain's wet band follows this frame.
  std::vector<WetBandSurface> wet_band_surfaces(const world::FrameState& frame);

  SceneLighting lighting_;
  SkyRenderer sky_;
  TerrainRenderer terrain_;
  PropRenderer props_;
  MarkerRenderer marker_renderer_;
  WaterRenderer water_;
  ToneMapper tone_mapper_;
  UnderwaterPass underwater_;
  std::vector<Marker> markers_;

  reflect::ReflectionViewOptions mirror_;
  std::map<world::ViewId, ReflectionCaptures> captures_;  // each view's own
  double last_capture_gpu_ms_ = 0.0;
  double terrain_error_px_ = kDefaultTerrainErrorPx;
  bool occlusion_readback_waits_ = false;
  size_t last_main_terrain_triangles_ = 0;
  size_t last_water_triangles_ = 0;
  size_t last_capture_terrain_triangles_ = 0;

  std::unique_ptr<gl::RenderTarget> hdr_;          // the scene in linear light, sized to the output
  std::unique_ptr<gl::RenderTarget> opaque_copy_;  // its colour and depth before water (and
                                                   // with it, for the underwater pass)
  gl::Texture cutoff_;                             // R8: 1 where water is nearest
  gl::Framebuffer cutoff_framebuffer_;             // cutoff_ + hdr_'s depth, for testing
};

// One frame of `view`: the world's frame state for the camera at time_s, drawn into target,
// and the renderer's measurements handed back to the world. What every app does per frame.
Status render_view(world::World& world, world::ViewId view, const CameraState& camera,
                   double time_s, SceneRenderer& renderer, const gl::RenderTarget& target);

}  // namespace tarn::render
