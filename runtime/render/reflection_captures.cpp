#include "render/reflection_captures.h"

#include <algorithm>

namespace tarn::render {

ReflectionCaptures::~ReflectionCaptures() {
  for (const PendingTiming& p : pending_)
    glDeleteQueries(1, &p.query);
  if (!spare_queries_.empty()) {
    glDeleteQueries(static_cast<GLsizei>(spare_queries_.size()), spare_queries_.data());
  }
}

ReflectionCaptures::Capture ReflectionCaptures::capture(
    int group, const glm::vec4& plane, const CameraState& camera, glm::ivec2 size_px,
    uint64_t sequence, const DrawScene& draw_scene, const reflect::ReflectionViewOptions& options) {
  std::array<Slot, 2>& slots = groups_[group];
  // The older slot (or an empty one) takes the new capture; the other stays as "a".
  Slot& slot = !slots[0].sequence                           ? slots[0]
               : !slots[1].sequence                         ? slots[1]
               : (*slots[0].sequence <= *slots[1].sequence) ? slots[0]
                                                            : slots[1];
  size_px = glm::max(size_px, glm::ivec2(1));
  if (!slot.target || slot.target->width() != size_px.x || slot.target->height() != size_px.y) {
    slot.target = std::make_unique<gl::RenderTarget>(size_px.x, size_px.y, GL_RGBA16F);
  }
  const reflect::ReflectionView mirrored = reflect::reflection_view(camera, plane, options);
  RenderView view;
  view.view_projection = mirrored.view_projection;
  view.sky_inverse_view_projection = mirrored.sky_inverse_view_projection;
  view.eye_m = mirrored.eye_m;
  view.mirrored = true;

  GLuint query = 0;
  if (spare_queries_.empty()) {
    glCreateQueries(GL_TIME_ELAPSED, 1, &query);
  } else {
    query = spare_queries_.back();
    spare_queries_.pop_back();
  }
  glBeginQuery(GL_TIME_ELAPSED, query);
  slot.target->bind();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_scene(view);
  glEndQuery(GL_TIME_ELAPSED);
  pending_.push_back({query, group});

  slot.view_projection = mirrored.view_projection;
  slot.sequence = sequence;
  return {slot.target->color_texture(), slot.target->depth_texture(), slot.view_projection,
          sequence};
}

std::optional<ReflectionCaptures::Capture> ReflectionCaptures::find(int group,
                                                                    uint64_t sequence) const {
  const auto it = groups_.find(group);
  if (it == groups_.end()) return std::nullopt;
  for (const Slot& slot : it->second) {
    if (slot.sequence && *slot.sequence == sequence) {
      return Capture{slot.target->color_texture(), slot.target->depth_texture(),
                     slot.view_projection, sequence};
    }
  }
  return std::nullopt;
}

void ReflectionCaptures::retain(std::span<const int> groups) {
  std::erase_if(groups_, [&](const auto& entry) {
    return std::find(groups.begin(), groups.end(), entry.first) == groups.end();
  });
}

std::vector<std::pair<int, double>> ReflectionCaptures::take_finished_timings() {
  std::vector<std::pair<int, double>> finished;
  // Results arrive in submission order, so the first one not ready ends the scan.
  while (!pending_.empty()) {
    GLint ready = 0;
    glGetQueryObjectiv(pending_.front().query, GL_QUERY_RESULT_AVAILABLE, &ready);
    if (!ready) break;
    GLuint64 elapsed_ns = 0;
    glGetQueryObjectui64v(pending_.front().query, GL_QUERY_RESULT, &elapsed_ns);
    finished.emplace_back(pending_.front().group, static_cast<double>(elapsed_ns) * 1e-6);
    spare_queries_.push_back(pending_.front().query);
    pending_.pop_front();
  }
  return finished;
}

}  // namespace tarn::render
