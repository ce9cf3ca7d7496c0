#pragma once
// Painted water as a grid mesh per surface over its simulation cells, displaced by the
// simulated heights (vertex texture fetch), cut to the painted mask, and shaded with
// reflection, refraction, Fresnel, depth fog and the sun's highlight (shaders/water.frag).
// It draws what it is handed: the scene copy, the cut-off mask and each surface's captures.

#include <deque>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "gl/gl_objects.h"
#include "gl/shader_program.h"
#include "level/level.h"
#include "render/render_view.h"
#include "render/scene_lighting.h"
#include "render/water_heights.h"
#include "render/water_surface_effects.h"
#include "world/frame_state.h"

namespace tarn::render {

// The reflection one surface shows: its group's two latest captures and the blend weight.
struct SurfaceReflection {
  GLuint texture_a = 0, texture_b = 0;  // 0 = none (the sky stands in)
  GLuint depth_a = 0, depth_b = 0;      // their depth, for the march
  glm::mat4 view_projection_a{1.0f}, view_projection_b{1.0f};
  float w = 0.0f;  // weight of b
};

// How the water finds the reflected point in a capture.
enum class ReflectionLookup {
  // Project the water point through the capture's view-projection (bent by the normal's
  // tilt): right only for the eye the capture was taken from.
  kPlain,
  // Follow the reflected ray through the capture's depth (a bounded march in its clip space,
  // then binary refinement), so a capture taken from another eye shows the right parallax;
  // the plain lookup where the ray leaves the capture.
  kMarch,
};

// The march's bounds: steps along the ray's image in the capture, from the water point to
// where the ray leaves the capture's frustum (spaced quadratically, short near the water),
// then binary steps between the last two; and how far behind a surface the capture holds a
// ray may be and still meet it (further, it passes behind: the capture cannot see there).
struct ReflectionMarch {
  int steps = 16;
  int refine_steps = 4;
  float thickness_m = 2.0f;
};

// Queries the water pass can make for benchmarks; off, none are made for them. Their results
// are read with WaterRenderer::read_probes, which waits for the GPU. The visible-pixel queries
// are the same ones a frame's occlusion measurement makes (FrameState::measure_visible_px,
// WaterRenderer::take_visible_px): one GL_SAMPLES_PASSED query per surface drawn.
struct WaterPassProbes {
  bool gpu_time = false;        // one GL_TIME_ELAPSED query around the whole water pass
  bool visible_pixels = false;  // the per-surface visible-pixel counts, whatever the frame asks
  bool operator==(const WaterPassProbes&) const = default;
};

struct WaterPassMeasurement {
  double gpu_ms = 0.0;  // 0 without the gpu_time probe
  // Per surface id: its fragments that passed the depth test and the painted-mask cut in the
  // last pass (absent for a surface culled from the view: none); empty without visible_pixels.
  std::map<int, uint64_t> visible_px;
};

// Everything the water pass reads besides the surfaces themselves.
struct WaterPassInputs {
  GLuint scene_color = 0;  // the opaque pass (HDR), copied before water is drawn
  GLuint scene_depth = 0;
  GLuint cutoff = 0;  // R8, 1 where water is nearest
  glm::mat4 view{1.0f};
  glm::mat4 inverse_projection{1.0f};
  glm::vec2 viewport_size{1.0f};
  double time_s = 0.0;
};

class WaterRenderer {
 public:
  // The shaders and textures for a level's terrain size.
  static Result<WaterRenderer> create(const Level& level);

  // Takes the frame's mask, surfaces (a grid per surface over its simulation cells) and
  // effect settings; carries out its GPU water work. Call once per frame before drawing it.
  Status sync(const world::FrameState& frame);
  // The water LOD (world/water_lod.h): each drawn cell may cover up to max_cell_px pixels of
  // the view's height, every stride-th cell a vertex; 0 draws a vertex per cell.
  void set_lod_px(double max_cell_px) { lod_px_ = max_cell_px; }
  double lod_px() const { return lod_px_; }
  // Chooses each surface's stride for the view draw_cutoff and draw are called for next
  // (after sync). Without it every grid is drawn at full detail.
  void plan_lod(const CameraState& camera, int view_height_px);
  // The stride surface `index` of the frame's water is drawn at (1 = full detail).
  int lod_stride(size_t index) const { return index < strides_.size() ? strides_[index] : 1; }
  // Triangles the shaded water pass drew since the last call, then starts counting again.
  size_t take_triangles() { return std::exchange(triangles_, size_t{0}); }
  // The frame's per-surface effect textures (excitement foam, the caustics light maps),
  // from the heights sync() brought up; call after it, before the water is drawn. Leaves no
  // framebuffer bound.
  void update_surface_effects(const SceneLighting& lighting, const world::FrameState& frame);
  const WaterSurfaceEffects& surface_effects() const { return surface_effects_; }
  // The cut-off mask: call with the scene's depth bound for testing (not writing) and an R8
  // target cleared to 0.
  void draw_cutoff(const RenderView& view, const world::FrameState& frame);
  // Draws every surface, opaque (refraction is composited in the shader), depth tested.
  // `reflections` holds one entry per surface of the frame's water, in its order. CPU
  // surfaces upload changed heights as they are drawn.
  void draw(const RenderView& view, const SceneLighting& lighting, const world::FrameState& frame,
            const WaterPassInputs& inputs, std::span<const SurfaceReflection> reflections);
  // The heights texture of surface `index` of `water` (after sync; see WaterHeights::texture).
  GLuint heights_texture(const world::WaterSimulation& water, size_t index) {
    return heights_.texture(water, index);
  }
  // The GPU-simulated heights of a surface (see WaterHeights::gpu_heights).
  std::vector<float> gpu_heights(int surface_id) const { return heights_.gpu_heights(surface_id); }
  // Bytes of GPU memory surface `surface_id`'s water holds: its height textures and its share
  // of the grid index buffers.
  size_t gpu_bytes(int surface_id) const;
  // A debug view: each surface coloured by its simulated height instead of shaded, grey at
  // the still level, full red (above) or blue (below) at saturate_m; 0 turns it off.
  void set_heights_view(float saturate_m) { heights_view_m_ = saturate_m; }
  // The saturation the viewer's and the editor's H key use unless told otherwise.
  static constexpr float kDefaultHeightsViewM = 0.05f;
  float heights_view() const { return heights_view_m_; }
  void set_reflection_lookup(ReflectionLookup lookup) { lookup_ = lookup; }
  ReflectionLookup reflection_lookup() const { return lookup_; }
  void set_reflection_march(ReflectionMarch march) { march_ = march; }
  void set_probes(WaterPassProbes probes) { probes_ = probes; }
  // The last draw()'s probe results; waits for the GPU to finish that pass.
  WaterPassMeasurement read_probes() const;
  // The visible-pixel counts `view`'s frame `frame_index` made (FrameState::measure_visible_px
  // or the visible_pixels probe), once they have arrived: without waiting for the GPU unless
  // `wait`. Counts of earlier frames of that view are dropped unread; none (and nothing
  // dropped) while that frame's counts are still on their way.
  std::optional<world::MeasuredVisiblePx> take_visible_px(world::ViewId view, uint64_t frame_index,
                                                          bool wait);

 private:
  // Triangles over a grid's cells at a stride: they depend only on its size in cells and the
  // stride, so surfaces of one size share them (world::water_grid_indices).
  struct Grid {
    gl::Buffer indices;
    GLsizei index_count = 0;
  };
  using GridKey = std::tuple<int, int, int>;  // width, height, stride
  const Grid& grid(int width, int height, int stride);
  WaterRenderer(gl::ShaderProgram shade, gl::ShaderProgram cutoff,
                WaterSurfaceEffects surface_effects)
      : shade_(std::move(shade)),
        cutoff_(std::move(cutoff)),
        surface_effects_(std::move(surface_effects)) {}
  void set_grid_uniforms(const gl::ShaderProgram& program,
                         const world::WaterSimulation::Surface& s) const;
  // count_visible_px: the pass whose fragments the visible_pixels probe counts;
  // count_triangles: the pass take_triangles() counts.
  void draw_grids(const gl::ShaderProgram& program, const RenderView& view,
                  const world::FrameState& frame, std::span<const SurfaceReflection> reflections,
                  bool count_visible_px, bool count_triangles);

  gl::ShaderProgram shade_;
  gl::ShaderProgram cutoff_;
  gl::Texture mask_;
  glm::ivec2 mask_size_{0};
  uint64_t mask_version_ = 0;  // the frame mask version mask_ holds
  gl::Texture detail_slopes_;
  // The level's flow map (RG32F m/s), none without one; flow_version_ is the frame's it holds.
  void sync_flow(const world::FrameState& frame);
  void bind_flow(const gl::ShaderProgram& program) const;
  gl::Texture flow_;
  glm::ivec2 flow_size_{0};
  uint64_t flow_version_ = 0;
  gl::VertexArray vao_;  // attribute-less: vertices come from gl_VertexID and the heights
  std::map<GridKey, Grid> grids_;
  std::vector<world::WaterSimulation::Surface> last_surfaces_;  // the last sync()'s
  std::vector<int> strides_;  // per surface of the frame's water, from plan_lod
  double lod_px_ = 0.0;
  size_t triangles_ = 0;
  WaterHeights heights_;
  WaterSurfaceEffects surface_effects_;
  glm::vec2 terrain_size_m_{0.0f};
  glm::vec3 scene_min_m_{0.0f}, scene_max_m_{0.0f};  // the terrain's box, props' headroom above
  RenderSettings settings_;
  float heights_view_m_ = 0.0f;
  ReflectionLookup lookup_ = ReflectionLookup::kPlain;
  ReflectionMarch march_;
  WaterPassProbes probes_;
  gl::Query time_query_;  // made when the probe is first on
  bool timed_ = false;    // the last draw was timed
  // A frame's visible-pixel queries, (surface id, query) in drawing order.
  struct VisiblePxQueries {
    uint64_t frame_index = 0;
    std::vector<std::pair<int, gl::Query>> queries;
  };
  // Per view, the frames whose counts are not read yet, oldest first (a few at most: the
  // oldest are dropped beyond kMaxPendingFrames).
  std::map<world::ViewId, std::deque<VisiblePxQueries>> pending_visible_px_;
  static constexpr size_t kMaxPendingFrames = 4;
  std::vector<gl::Query> spare_queries_;            // read or dropped, for reuse
  const VisiblePxQueries* last_counted_ = nullptr;  // the last draw()'s, if it counted
  void recycle(VisiblePxQueries& frame);
};

}  // namespace tarn::render
