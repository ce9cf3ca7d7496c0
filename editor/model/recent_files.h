#pragma once
// The editor's recent files: level folders, newest first, persisted as a small JSON file
//   { "format": "tarn-recent-files", "version": 1, "levels": ["/abs/path/a", ...] }
// whose path is injected (tests pass a scratch path; the editor passes
// default_recent_files_path()).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace tarn::editor {

inline constexpr size_t kMaxRecentFiles = 10;

// $XDG_CONFIG_HOME/tarn/recent.json when XDG_CONFIG_HOME is set and absolute, else
// $HOME/.config/tarn/recent.json; empty when neither is usable. The environment values are
// passed in (nullptr = unset) so the caller decides where they come from.
std::filesystem::path default_recent_files_path(const char* xdg_config_home, const char* home);

class RecentFiles {
 public:
  explicit RecentFiles(std::filesystem::path file) : file_(std::move(file)) {}

  // Reads the file. A missing file is an empty list (Ok); an unreadable or malformed one
  // leaves the list empty and returns the Error (the editor shows it and goes on).
  Status load();
  // Writes the list atomically (temp file, fsync, rename), creating the folder.
  Status save() const;

  // Moves `level_folder` (made absolute and normal) to the front, dropping duplicates and
  // anything past kMaxRecentFiles. Does not save.
  void add(const std::filesystem::path& level_folder);
  void remove(const std::filesystem::path& level_folder);
  const std::vector<std::filesystem::path>& levels() const { return levels_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<std::filesystem::path> levels_;
};

}  // namespace tarn::editor
