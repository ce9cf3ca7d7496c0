#include "reflect/trace.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "level/atomic_file.h"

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
                        {"w", s.blend.w},
                        {"visible_px", s.visible_px ? nlohmann::ordered_json(*s.visible_px)
                                                    : nlohmann::ordered_json(nullptr)},
                        {"source", s.source}});
    // Only while the eye is in this surface's water, so traces of levels where the eye never
    // dives keep their bytes.
    if (s.holds_eye) surfaces.back()["underwater"] = true;
  }
  line["surfaces"] = surfaces;
  return line.dump();
}

Status write_trace_file(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    return Error{path, "--trace", "the folder does not exist"};
  }
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  if (Status s = transaction.stage_bytes(target.filename().string(), text); !s) return s;
  return transaction.commit();
}

}  // namespace tarn::reflect
