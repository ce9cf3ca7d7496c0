#include "model/recent_files.h"

#include <algorithm>
#include <system_error>

#include <nlohmann/json.hpp>

#include "level/atomic_file.h"

namespace fs = std::filesystem;

namespace tarn::editor {

namespace {

constexpr const char* kFormatName = "tarn-recent-files";
constexpr int kFormatVersion = 1;

fs::path normal_absolute(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  absolute = absolute.lexically_normal();
  if (absolute.filename() == "level.json") absolute = absolute.parent_path();
  // "levels/a/" and "levels/a" are the same folder.
  if (!absolute.has_filename() && absolute.has_parent_path() && absolute != absolute.root_path())
    absolute = absolute.parent_path();
  return absolute;
}

}  // namespace

fs::path default_recent_files_path(const char* xdg_config_home, const char* home) {
  if (xdg_config_home && *xdg_config_home && fs::path(xdg_config_home).is_absolute())
    return fs::path(xdg_config_home) / "tarn" / "recent.json";
  if (home && *home && fs::path(home).is_absolute())
    return fs::path(home) / ".config" / "tarn" / "recent.json";
  return {};
}

Status RecentFiles::load() {
  levels_.clear();
  std::error_code ec;
  if (!fs::exists(file_, ec)) return Ok{};
  auto text = read_file(file_);
  if (!text) return text.error();
  const std::string shown = file_.string();
  nlohmann::json root = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) return Error{shown, "JSON", "invalid JSON"};
  if (!root.is_object() || !root.contains("format") || root["format"] != kFormatName)
    return Error{shown, "format", "is not \"" + std::string(kFormatName) + "\""};
  if (!root.contains("version") || !root["version"].is_number_integer() ||
      root["version"].get<int>() != kFormatVersion) {
    return Error{shown, "version", "must be " + std::to_string(kFormatVersion)};
  }
  if (!root.contains("levels") || !root["levels"].is_array())
    return Error{shown, "levels", "must be an array of paths"};
  std::vector<fs::path> levels;
  for (size_t i = 0; i < root["levels"].size(); ++i) {
    const nlohmann::json& entry = root["levels"][i];
    if (!entry.is_string() || entry.get<std::string>().empty())
      return Error{shown, "levels[" + std::to_string(i) + "]", "must be a non-empty path"};
    levels.emplace_back(entry.get<std::string>());
  }
  // Oldest first, so add() leaves the newest at the front and drops duplicates and overflow.
  for (auto it = levels.rbegin(); it != levels.rend(); ++it)
    add(*it);
  return Ok{};
}

Status RecentFiles::save() const {
  if (file_.empty()) return Error{"", "recent files", "no file to save them in (HOME is unset)"};
  nlohmann::ordered_json root;
  root["format"] = kFormatName;
  root["version"] = kFormatVersion;
  root["levels"] = nlohmann::ordered_json::array();
  for (const fs::path& level : levels_)
    root["levels"].push_back(level.string());
  const fs::path folder = file_.has_parent_path() ? file_.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{folder.string(), "create folder", ec.message()};
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  if (Status s = transaction.stage_bytes(file_.filename().string(), root.dump(2) + "\n"); !s)
    return s;
  return transaction.commit();
}

void RecentFiles::add(const fs::path& level_folder) {
  const fs::path entry = normal_absolute(level_folder);
  remove(entry);
  levels_.insert(levels_.begin(), entry);
  if (levels_.size() > kMaxRecentFiles) levels_.resize(kMaxRecentFiles);
}

void RecentFiles::remove(const fs::path& level_folder) {
  const fs::path entry = normal_absolute(level_folder);
  std::erase(levels_, entry);
}

}  // namespace tarn::editor
