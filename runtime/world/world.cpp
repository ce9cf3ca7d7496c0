#include "world/world.h"

#include <algorithm>
#include <set>

#include <glm/gtc/matrix_transform.hpp>

#include "reflect/level_surfaces.h"

namespace tarn::world {

glm::mat4 prop_placement(const Prop& prop) {
  return glm::translate(glm::mat4(1.0f), glm::vec3(prop.position_m)) *
         glm::rotate(glm::mat4(1.0f), glm::radians(static_cast<float>(prop.yaw_deg)),
                     glm::vec3(0, 1, 0)) *
         glm::scale(glm::mat4(1.0f), glm::vec3(static_cast<float>(prop.scale)));
}

Result<World> World::create(const Level& level, PropAssets& assets, const WorldOptions& options) {
  auto water = WaterSimulation::create(level, options.water);
  if (!water) return water.error();
  World world(level, std::move(*water), options);
  assets.load_for(level, options.level_folder);
  world.place_props(assets);
  world.schedule_ = reflect::options_from(level.schedule);
  world.render_ = level.render;
  world.refresh_reflective_surfaces();
  return world;
}

void World::place_props(const PropAssets& assets) {
  water_.set_props(sim::PropMotion(*level_, assets.shapes(*level_, options_.level_folder)));
  // Until the first step every prop stands where the level places it.
  prop_poses_.clear();
  for (const Prop& prop : level_->props)
    prop_poses_.push_back(prop_placement(prop));
}

void World::refresh_reflective_surfaces() {
  reflective_surfaces_ = reflect::reflective_surfaces(*level_);
  reflection_scale_.clear();
  for (const reflect::ReflectiveSurface& s : reflective_surfaces_) {
    const WaterSurface* surface = level_->water.find(s.id);
    reflection_scale_.push_back(surface ? surface->reflection.scale : 0.5);
  }
}

namespace {

// The ids of surfaces whose painted samples differ between two masks of one size (the id
// painted before and the one painted now, at every sample that changed).
std::set<int> surfaces_with_changed_samples(const WaterMask& before, const WaterMask& after) {
  std::set<int> ids;
  if (before.width != after.width || before.height != after.height) return ids;
  for (size_t k = 0; k < before.ids.size() && k < after.ids.size(); ++k) {
    if (before.ids[k] == after.ids[k]) continue;
    if (before.ids[k] != 0) ids.insert(before.ids[k]);
    if (after.ids[k] != 0) ids.insert(after.ids[k]);
  }
  return ids;
}

// The surfaces (by the mask's owner of each sample) whose flow differs between two flow maps
// of the mask's grid; an empty map is still water everywhere. Their fields carry the flow.
std::set<int> surfaces_with_changed_flow(const FlowMap& before, const FlowMap& after,
                                         const WaterMask& mask) {
  std::set<int> ids;
  const auto at = [&](const FlowMap& flow, size_t k) {
    return flow.velocity_m_s.size() == mask.ids.size() ? flow.velocity_m_s[k] : glm::vec2(0.0f);
  };
  for (size_t k = 0; k < mask.ids.size(); ++k) {
    if (mask.ids[k] != 0 && at(before, k) != at(after, k)) ids.insert(mask.ids[k]);
  }
  return ids;
}

std::vector<const Prop*> obstacles(const std::vector<Prop>& props) {
  std::vector<const Prop*> out;
  for (const Prop& p : props) {
    if (p.obstacle) out.push_back(&p);
  }
  return out;
}

}  // namespace

Status World::update_level(const Level& level, const std::filesystem::path& level_folder,
                           PropAssets& assets) {
  if (!(level.terrain == level_->terrain) || level.water.mask.width != level_->water.mask.width ||
      level.water.mask.height != level_->water.mask.height) {
    return Error{"", "", "the edited level has another terrain: make a new world for it"};
  }
  const bool mask_changed = level.water.mask != level_->water.mask;
  const bool flow_changed = level.water.flow != level_->water.flow;
  std::set<int> changed;
  if (mask_changed) changed = surfaces_with_changed_samples(level_->water.mask, level.water.mask);
  // The simulation carries ripples along the flow: a surface whose flow changed is rebuilt.
  if (flow_changed) {
    changed.merge(
        surfaces_with_changed_flow(level_->water.flow, level.water.flow, level.water.mask));
  }
  for (const WaterSurface& s : level.water.surfaces) {
    const WaterSurface* before = level_->water.find(s.id);
    if (!before || !(*before == s)) changed.insert(s.id);
  }
  const bool folder_changed = level_folder != options_.level_folder;
  const bool props_changed = level.props != level_->props || folder_changed;
  // A moved or removed obstacle leaves its cells pinned: only a rebuild frees them.
  bool obstacles_changed = false;
  if (props_changed) {
    const auto old_obstacles = obstacles(level_->props), new_obstacles = obstacles(level.props);
    obstacles_changed =
        old_obstacles.size() != new_obstacles.size() ||
        !std::equal(old_obstacles.begin(), old_obstacles.end(), new_obstacles.begin(),
                    [](const Prop* a, const Prop* b) { return *a == *b; });
  }
  if (obstacles_changed) {
    for (const WaterSurface& s : level.water.surfaces)
      changed.insert(s.id);
  }
  const bool surfaces_changed = !changed.empty() || level.water.surfaces != level_->water.surfaces;

  *level_ = level;
  options_.level_folder = level_folder;
  if (surfaces_changed) {
    const std::vector<int> ids(changed.begin(), changed.end());
    if (Status rebuilt = water_.rebuild_surfaces(*level_, ids); !rebuilt) return rebuilt;
  }
  if (props_changed) {
    assets.load_for(*level_, options_.level_folder);
    place_props(assets);
  }
  if (mask_changed) ++mask_version_;
  if (flow_changed) ++flow_version_;
  schedule_ = reflect::options_from(level_->schedule);
  render_ = level_->render;
  if (surfaces_changed) refresh_reflective_surfaces();
  // The captures show the scene as it was: each group's next one is shown at once.
  if (surfaces_changed || props_changed) {
    for (auto& [id, view] : views_)
      view.scheduler.scene_changed();
  }
  return Ok{};
}

void World::step(double dt_s) {
  water_.step(dt_s);
  if (const sim::PropMotion* props = water_.props()) {
    for (size_t i = 0; i < prop_poses_.size() && i < props->size(); ++i) {
      if (props->present(i)) prop_poses_[i] = props->model_matrix(i);
    }
  }
}

World::View& World::view_state(ViewId view) {
  auto found = views_.find(view);
  if (found != views_.end()) return found->second;
  reflect::SchedulerTuning tuning = options_.scheduler_tuning;
  tuning.occlusion_lag_frames = kMeasuredOcclusionLagFrames;
  View state;
  state.scheduler = reflect::ReflectionScheduler(tuning);
  return views_.emplace(view, std::move(state)).first->second;
}

FrameState World::frame(ViewId view_id, const CameraState& camera, double time_s,
                        glm::ivec2 view_px) {
  View& view = view_state(view_id);
  const uint64_t frame_index = view.next_frame_index++;
  // The count of the frame kMeasuredOcclusionLagFrames ago, or none: the scheduler's re-test
  // covers exactly that lag, so an older count would miss water that came into view since.
  const MeasuredVisiblePx* measured = measured_occlusion_ && view.visible_px &&
                                              frame_index - view.visible_px->frame_index <=
                                                  static_cast<uint64_t>(kMeasuredOcclusionLagFrames)
                                          ? &*view.visible_px
                                          : nullptr;
  reflect::mark_surface_holding_eye(reflective_surfaces_, *level_, camera.position_m);
  std::optional<int> eye_surface;
  for (size_t k = 0; k < reflective_surfaces_.size(); ++k) {
    reflect::ReflectiveSurface& surface = reflective_surfaces_[k];
    surface.capture_px = reflect::capture_px(view_px, reflection_scale_[k]);
    if (surface.holds_eye) eye_surface = surface.id;
    surface.visible_px.reset();
    if (measured) {
      const auto px = measured->px_by_surface.find(surface.id);
      surface.visible_px = px != measured->px_by_surface.end() ? px->second : 0.0;
    }
  }
  FrameState frame;
  frame.view = view_id;
  frame.frame_index = frame_index;
  frame.measure_visible_px = measured_occlusion_;
  frame.camera = camera;
  frame.time_s = time_s;
  frame.render = render_;
  frame.eye_surface = eye_surface;
  frame.plan = view.scheduler.plan(camera, reflective_surfaces_, schedule_, time_s, view_px);
  view.last_plan = frame.plan;
  if (render_.effects.reflection) {
    for (const int group : frame.plan.captured_groups) {
      const auto g = std::find_if(frame.plan.groups.begin(), frame.plan.groups.end(),
                                  [&](const reflect::GroupPlan& p) { return p.id == group; });
      if (g == frame.plan.groups.end()) continue;
      // The group captures at the finest scale any of its surfaces asks for.
      double scale = 0.0;
      for (size_t k = 0; k < reflective_surfaces_.size(); ++k) {
        if (std::find(g->surface_ids.begin(), g->surface_ids.end(), reflective_surfaces_[k].id) !=
            g->surface_ids.end()) {
          scale = std::max(scale, reflection_scale_[k]);
        }
      }
      frame.captures.push_back({group, g->blend.b->sequence, g->plane, scale});
    }
  }
  frame.water = &water_;
  frame.mask = &level_->water.mask;
  frame.mask_version = mask_version_;
  frame.flow = &level_->water.flow;
  frame.flow_version = flow_version_;
  frame.gpu_work = water_.take_gpu_work();
  // The steps taken so far were planned by the last frame; this camera plans the next ones.
  water_.plan_sleep(camera, time_s);
  frame.prop_poses = prop_poses_;
  return frame;
}

void World::report(ViewId view, const FrameReport& report) {
  View& v = view_state(view);
  for (const auto& [group, ms] : report.capture_gpu_ms)
    v.scheduler.report_capture_ms(group, ms);
  if (report.visible_px &&
      (!v.visible_px || report.visible_px->frame_index > v.visible_px->frame_index)) {
    v.visible_px = report.visible_px;
  }
}

const reflect::CapturePlan* World::last_plan(ViewId view) const {
  const auto it = views_.find(view);
  return it == views_.end() ? nullptr : &it->second.last_plan;
}

}  // namespace tarn::world
