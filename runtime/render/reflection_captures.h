#pragma once
// The reflection capture pass and the textures it fills: for each reflection group, its two
// latest captures, each its colour and depth with the view-projection it was rendered with and
// its time, so the water shader can reproject into both (or march the reflected ray through
// each one's depth) and blend them. Which groups to capture, and when, is the
// scheduler's decision (reflect/reflection_scheduler.h); this class only carries it out and
// measures what each capture cost on the GPU.

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "gl/render_target.h"
#include "reflect/mirror.h"
#include "render/render_view.h"

namespace tarn::render {

class ReflectionCaptures {
 public:
  struct Capture {
    GLuint texture = 0;        // RGBA16F, linear HDR
    GLuint depth_texture = 0;  // DEPTH_COMPONENT32F, window depth [0, 1] of view_projection
    glm::mat4 view_projection{1.0f};
    uint64_t sequence = 0;  // the scheduler's number for it (reflect::Capture::sequence)
  };
  // Draws the opaque scene (sky included) for a view into the bound target.
  using DrawScene = std::function<void(const RenderView&)>;

  ReflectionCaptures() = default;
  ReflectionCaptures(ReflectionCaptures&&) noexcept = default;
  ReflectionCaptures& operator=(ReflectionCaptures&&) noexcept = default;
  ReflectionCaptures(const ReflectionCaptures&) = delete;
  ReflectionCaptures& operator=(const ReflectionCaptures&) = delete;
  ~ReflectionCaptures();

  // Renders `camera` mirrored in `plane` into the older (smaller sequence) of `group`'s two
  // slots, at size_px, numbered `sequence`. Leaves that slot's framebuffer bound.
  Capture capture(int group, const glm::vec4& plane, const CameraState& camera, glm::ivec2 size_px,
                  uint64_t sequence, const DrawScene& draw_scene,
                  const reflect::ReflectionViewOptions& options = {});
  // The capture of `group` numbered `sequence`, if it is still held.
  std::optional<Capture> find(int group, uint64_t sequence) const;
  // Drops the captures of every group not listed (groups that left the level or the plan).
  void retain(std::span<const int> groups);
  // GPU milliseconds of earlier captures whose timer results have arrived, as (group, ms);
  // never waits for the GPU.
  std::vector<std::pair<int, double>> take_finished_timings();

 private:
  struct Slot {
    std::unique_ptr<gl::RenderTarget> target;
    glm::mat4 view_projection{1.0f};
    std::optional<uint64_t> sequence;
  };
  struct PendingTiming {
    GLuint query = 0;
    int group = 0;
  };
  std::map<int, std::array<Slot, 2>> groups_;
  std::deque<PendingTiming> pending_;
  std::vector<GLuint> spare_queries_;
};

}  // namespace tarn::render
