#pragma once
// The heights each water surface's grid is displaced by, as R32F textures (texel (i, j) = cell
// (i, j)): a CPU surface's heights are uploaded when the world says they changed; a wave
// surface the world leaves to the GPU is stepped here (GpuWaveSim), carrying out the steps and
// drops the frame state lists. Textures follow the world's surfaces by id and layout version.

#include <map>
#include <optional>
#include <vector>

#include "core/error.h"
#include "gl/gl_objects.h"
#include "render/gpu_wave_sim.h"
#include "world/frame_state.h"

namespace tarn::render {

class WaterHeights {
 public:
  // Brings the textures in line with the frame's surfaces (new or rebuilt ones get theirs,
  // gone ones lose them) and carries out its GPU work. Fails when a GPU simulation cannot be
  // made.
  Status sync(const world::FrameState& frame);
  // The texture of surface `index` of `water` (synced before); uploads CPU heights first if
  // they changed since.
  GLuint texture(const world::WaterSimulation& water, size_t index);
  // The GPU-simulated heights of a surface, read back (empty when it is not on the GPU).
  std::vector<float> gpu_heights(int surface_id) const;
  // Bytes of GPU textures surface `surface_id` holds: one R32F heights texture on the CPU
  // path; on the GPU path heights and velocities, each a ping-pong pair, the free mask, the
  // interaction texture and, once it has ripples, the heights with them (and their buffer).
  size_t gpu_bytes(int surface_id) const;

 private:
  struct Entry {
    uint64_t layout_version = 0;
    int width = 0, height = 0;                       // cells
    const world::WaterSimulation* source = nullptr;  // the world whose heights are uploaded
    uint64_t uploaded_version = 0;
    gl::Texture heights;  // CPU surfaces
    std::optional<GpuWaveSim> gpu;
    GLuint display = 0;  // a GPU surface's heights with its ripples (owned by gpu)
  };
  std::map<int, Entry> entries_;  // by surface id
};

}  // namespace tarn::render
