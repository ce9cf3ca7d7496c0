#include "schedule/schedule_run.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "common/shared_options.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "reflect/level_surfaces.h"
#include "reflect/occlusion.h"
#include "reflect/trace.h"

namespace tarn::schedule {

using apps::report;

int run_schedule(const ScheduleToolOptions& o) {
  auto loaded = load_level(o.level_path);
  if (!loaded) return report(loaded.error());
  const Level& level = loaded->level;
  auto path = apps::find_camera_path(level, o.level_path, *o.camera);
  if (!path) return report(path.error());

  const reflect::ScheduleOptions options =
      o.schedule.applied_to(reflect::options_from(level.schedule));

  // Each surface's capture is priced by its pixels: the view (--size) at its reflection.scale;
  // a group's capture is as large as the largest of its surfaces' asks for.
  std::vector<reflect::ReflectiveSurface> surfaces =
      reflect::reflective_surfaces(level, {o.width, o.height});
  // Occlusion from the heightmap, as the viewer's world estimates it.
  const reflect::OcclusionEstimate occlusion(level, surfaces);
  std::map<int, double> capture_px_of_surface;
  for (const reflect::ReflectiveSurface& s : surfaces)
    capture_px_of_surface[s.id] = s.capture_px;
  const float aspect = static_cast<float>(o.width) / static_cast<float>(o.height);
  const float far_m = far_plane_for(level.terrain);

  reflect::ReflectionScheduler scheduler;
  std::ostringstream trace;
  for (int frame = 0; frame < o.frames; ++frame) {
    const double t_s = frame * o.dt_s;
    const CameraState camera = camera_on_path(**path, t_s, aspect, far_m);
    reflect::mark_surface_holding_eye(surfaces, level, camera.position_m);
    if (!o.no_occlusion) {
      const std::vector<double> visible_px = occlusion.visible_px(camera, {o.width, o.height});
      for (size_t k = 0; k < surfaces.size(); ++k)
        surfaces[k].visible_px = visible_px[k];
    }
    const reflect::CapturePlan plan =
        scheduler.plan(camera, surfaces, options, t_s, glm::ivec2(o.width, o.height));
    trace << reflect::trace_line(frame, t_s, plan) << "\n";
    for (const reflect::GroupPlan& group : plan.groups) {
      if (!group.captured) continue;
      double capture_px = 0.0;
      for (int id : group.surface_ids)
        capture_px = std::max(capture_px, capture_px_of_surface[id]);
      const double megapixels = capture_px / 1e6;
      scheduler.report_capture_ms(group.id, kCaptureFixedMs + kCaptureMsPerMegapixel * megapixels);
    }
  }

  if (Status written = reflect::write_trace_file(o.trace_file, trace.str()); !written) {
    return report(written.error());
  }
  return 0;
}

}  // namespace tarn::schedule
