#pragma once
// The simulated water of a level: one height field per painted surface, stepped with a fixed
// dt on the CPU (a shared thread pool) or, for wave-model surfaces, on the GPU
// (GpuWaveSim). It keeps each surface's current heights in a texture the water renderer
// displaces its grid by. Time comes in as step sizes; nothing here reads a clock.

#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/error.h"
#include "gl/gl_objects.h"
#include "level/level.h"
#include "render/gpu_wave_sim.h"
#include "sim/height_field.h"
#include "sim/prop_motion.h"
#include "sim/thread_pool.h"

namespace tarn::render {

enum class WaterBackend {
  kCpu,  // sim::HeightField on a thread pool: bit-for-bit repeatable on any machine
  kGpu,  // GpuWaveSim for wave-model surfaces (columns-model surfaces stay on the CPU)
};

struct WaterSimOptions {
  WaterBackend backend = WaterBackend::kCpu;
  int threads = 0;  // CPU threads, the calling one included; 0 = one per core, at most 8
};

// A ray in world space, metres; direction need not be unit length.
struct Ray {
  glm::vec3 origin_m{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
};

// The ray from the camera through a point of the image given in normalised device
// coordinates (x, y in [-1, 1], +y up), from the camera's inverse view-projection.
Ray camera_ray(const CameraState& camera, glm::vec2 ndc);

struct WaterHit {
  int surface_index = -1;  // into WaterSimulation's surfaces
  glm::vec3 point_m{0.0f};
  float distance = 0.0f;  // along the ray, in units of its direction's length
};

class WaterSimulation {
 public:
  // One simulated surface, as the renderer sees it.
  struct Surface {
    int id = 0;
    float level_m = 0.0f;
    glm::vec3 fog_color{0.0f};
    int width = 0, height = 0;  // cells
    glm::vec2 origin_m{0.0f};   // world x, z of cell (0, 0)'s centre
    float cell_m = 1.0f;
    bool on_gpu = false;
  };

  // Surfaces with nothing painted are left out. Needs a current GL context (textures).
  static Result<WaterSimulation> create(const Level& level, const WaterSimOptions& options = {});

  WaterSimulation(WaterSimulation&&) noexcept;
  WaterSimulation& operator=(WaterSimulation&&) noexcept;
  ~WaterSimulation();

  const std::vector<Surface>& surfaces() const { return surfaces_; }

  // Advances every surface by dt_s (sub-stepped as each one's stability needs), the props
  // first, so their footprints and wakes move this step's water.
  void step(double dt_s);
  // Props that float, follow paths, push water and pin it (obstacles are pinned here, once).
  // They disturb CPU surfaces only (a GPU surface's heights live on the GPU); on a GPU
  // surface they float on still water.
  void set_props(sim::PropMotion props);
  const sim::PropMotion* props() const;
  // Simulated seconds: the sum of the steps so far (wake ripples are timed by it).
  double time_s() const;
  // Drops a ripple on the surface that has a free cell at point_m (world x, z); false when
  // none does.
  bool drop(glm::vec2 point_m, float radius_m, float amplitude_m);
  // The nearest point where the ray meets a surface's still plane y = level_m on one of its
  // free cells.
  std::optional<WaterHit> pick(const Ray& ray) const;
  // Whether cell (x, z) nearest to point_m is free water on surface `index`.
  bool is_free_at(size_t index, glm::vec2 point_m) const;

  // The current heights of surface `index` as an R32F texture (texel (i, j) = cell (i, j)).
  // CPU surfaces upload their heights here when they changed since the last call.
  GLuint height_texture(size_t index);
  // Current heights read back (from the GPU for GPU surfaces), row-major.
  std::vector<float> heights(size_t index) const;

 private:
  struct State;
  WaterSimulation(std::vector<Surface> surfaces, std::unique_ptr<State> state);
  std::vector<Surface> surfaces_;
  std::unique_ptr<State> state_;
};

}  // namespace tarn::render
