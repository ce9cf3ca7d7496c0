#include "reflect/trace.h"

#include <nlohmann/json.hpp>

namespace tarn::reflect {

std::string trace_line(int frame, double t_s, const CapturePlan& plan) {
  nlohmann::ordered_json line;
  line["frame"] = frame;
  line["t"] = t_s;
  line["captured"] = plan.captured_groups;
  nlohmann::ordered_json surfaces = nlohmann::ordered_json::array();
  for (const SurfacePlan& s : plan.surfaces) {
    surfaces.push_back({{"id", s.id},
                        {"group", s.group},
                        {"visible", s.visible},
                        {"grade", s.grade},
                        {"priority", s.priority},
                        {"w", s.blend.w}});
  }
  line["surfaces"] = surfaces;
  return line.dump();
}

}  // namespace tarn::reflect
