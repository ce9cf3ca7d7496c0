#include "render/water_heights.h"

#include <algorithm>

namespace tarn::render {

Status WaterHeights::sync(const world::FrameState& frame) {
  const world::WaterSimulation& water = *frame.water;
  std::map<int, Entry> kept;
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    const world::WaterSimulation::Surface& s = water.surfaces()[k];
    auto old = entries_.find(s.id);
    // The same layout (a benchmark's worlds of one level share it): keep the texture.
    if (old != entries_.end() && old->second.layout_version == s.layout_version &&
        old->second.width == s.width && old->second.height == s.height) {
      kept.emplace(s.id, std::move(old->second));
      continue;
    }
    Entry entry;
    entry.layout_version = s.layout_version;
    entry.width = s.width;
    entry.height = s.height;
    if (s.on_gpu) {
      auto gpu = GpuWaveSim::create(water.field(k));
      if (!gpu) return gpu.error();
      entry.gpu.emplace(std::move(*gpu));
    } else {
      entry.heights = gl::make_texture(GL_TEXTURE_2D);
      glTextureStorage2D(entry.heights.get(), 1, GL_R32F, s.width, s.height);
      glTextureParameteri(entry.heights.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(entry.heights.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    kept.emplace(s.id, std::move(entry));
  }
  entries_ = std::move(kept);

  // The GPU's steps, with each drop before the step it came before.
  const world::GpuWork& work = frame.gpu_work;
  auto drop_before = [&](size_t step) {
    for (const world::GpuWork::Drop& d : work.drops) {
      if (d.before_step != step) continue;
      auto it = entries_.find(d.surface_id);
      if (it != entries_.end() && it->second.gpu)
        it->second.gpu->add_drop(d.point_m, d.radius_m, d.amplitude_m);
    }
  };
  const auto asleep = [&](int id) {
    return std::find(work.asleep_surface_ids.begin(), work.asleep_surface_ids.end(), id) !=
           work.asleep_surface_ids.end();
  };
  for (size_t step = 0; step < work.steps_s.size(); ++step) {
    drop_before(step);
    // The props' interaction with this step, obstacles first (GpuWork's order), then the step.
    for (const world::GpuWork::Obstacle& o : work.obstacles) {
      auto it = entries_.find(o.surface_id);
      if (o.step == step && it != entries_.end() && it->second.gpu)
        it->second.gpu->draw_obstacle(o.box);
    }
    for (const world::GpuWork::Push& p : work.pushes) {
      auto it = entries_.find(p.surface_id);
      if (p.step == step && it != entries_.end() && it->second.gpu)
        it->second.gpu->draw_footprint(p.push);
    }
    for (auto& [id, entry] : entries_) {
      if (entry.gpu && !asleep(id)) entry.gpu->step(work.steps_s[step]);
    }
  }
  drop_before(work.steps_s.size());
  return Ok{};
}

GLuint WaterHeights::texture(const world::WaterSimulation& water, size_t index) {
  const world::WaterSimulation::Surface& s = water.surfaces()[index];
  Entry& entry = entries_.at(s.id);
  const uint64_t version = water.heights_version(index);
  if (entry.gpu) {
    // The wake ripples are added on the GPU when the heights or the ripples changed.
    if (entry.source != &water || entry.uploaded_version != version) {
      entry.display = entry.gpu->display_texture(water.ripples(index), water.time_s());
      entry.source = &water;
      entry.uploaded_version = version;
    }
    return entry.display;
  }
  if (entry.source != &water || entry.uploaded_version != version) {
    const std::span<const float> heights = water.display_heights(index);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(entry.heights.get(), 0, 0, 0, s.width, s.height, GL_RED, GL_FLOAT,
                        heights.data());
    entry.source = &water;
    entry.uploaded_version = version;
  }
  return entry.heights.get();
}

std::vector<float> WaterHeights::gpu_heights(int surface_id) const {
  const auto it = entries_.find(surface_id);
  if (it == entries_.end() || !it->second.gpu) return {};
  return it->second.gpu->download_heights();
}

size_t WaterHeights::gpu_bytes(int surface_id) const {
  const auto it = entries_.find(surface_id);
  if (it == entries_.end()) return 0;
  const size_t texture_bytes =
      static_cast<size_t>(it->second.width) * it->second.height * sizeof(float);
  return it->second.gpu ? it->second.gpu->memory_bytes() : texture_bytes;
}

}  // namespace tarn::render
