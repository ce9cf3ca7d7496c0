#pragma once
// Reading and writing a level folder: level.json plus the images beside it (format in
// docs/level-format.md). Loading validates everything before it returns a Level, so a caller
// never sees a half-loaded level; saving is atomic and keeps the previous version as backup.

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "level/atomic_file.h"
#include "level/level.h"
#include "level/level_schema.h"

namespace tarn {

inline constexpr int kLevelFormatVersion = 1;
// Largest and smallest heightmap/mask side accepted (the schema's limits).
using schema::kMaxImageSide;
using schema::kMinImageSide;

struct LoadedLevel {
  Level level;
  std::filesystem::path folder;       // the level folder
  std::vector<std::string> warnings;  // problems that do not stop the level from loading
};

// `path` is a level folder or its level.json.
Result<LoadedLevel> load_level(const std::filesystem::path& path);

// The level.json path for a folder or level.json path.
std::filesystem::path level_json_path(const std::filesystem::path& path);

// Checks a level in memory (what load_level checks after parsing). `file` names the
// level.json in messages.
Status validate_level(const Level& level, const std::string& file);

// Writes `level` into `folder` (created if missing): every image to a temporary name first,
// then level.json last as the commit point; each file fsynced and renamed over the old one,
// whose previous contents stay beside it as `<name>.bak` (with Backups::kNone the `.bak`
// files are neither written nor touched). A folder this process cannot write into is refused
// first with "<folder>: folder is not writable". On failure the old files are untouched and
// no temporary file is left behind.
Status save_level(const Level& level, const std::filesystem::path& folder,
                  FileTransaction::Backups backups = FileTransaction::Backups::kKeep);

// The canonical level.json text for `level` (what save_level writes).
std::string level_to_json_text(const Level& level);

}  // namespace tarn
