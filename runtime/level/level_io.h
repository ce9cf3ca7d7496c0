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

struct SaveOptions {
  // kNone: the `.bak` files are neither written nor touched.
  FileTransaction::Backups backups = FileTransaction::Backups::kKeep;
  // Tests only: sees every write, fsync, rename, link and remove of the save before it runs.
  FileFaultHook fault_hook;
};

// Writes `level` into `folder` (created if missing) with one commit point, level.json's
// rename: after a crash at any moment the folder loads as exactly the old level or exactly the
// new one (docs/level-format.md, "Saving"). Into a folder that holds a level, each image whose
// bytes differ from the file the old level.json names is written under a new name derived from
// its content (`water-<16 hex digits of XXH64>.png`); an unchanged one keeps its file and name.
// Into a folder without a level.json the images get the names the level gives. So the names in
// the saved level.json may differ from `level`'s. With backups the old level's files stay
// beside the new ones as `<name>.bak`. A folder this process cannot write into is refused with
// "<folder>: folder is not writable". A failure before the commit point leaves the old level
// as it was and removes what the save wrote; one after it (the folder's fsync) is reported
// with the new level in place.
Status save_level(const Level& level, const std::filesystem::path& folder,
                  const SaveOptions& options);
Status save_level(const Level& level, const std::filesystem::path& folder,
                  FileTransaction::Backups backups = FileTransaction::Backups::kKeep);

// "water-0123456789abcdef.png" for `name` "water.png" (or "water-<other hash>.png") and
// `bytes`: the stem without an earlier hash, "-", XXH64 (seed 0) of the bytes in hex, the
// extension; a folder part of `name` is kept.
std::string content_file_name(const std::string& name, const std::string& bytes);

// The canonical level.json text for `level` (what save_level writes, with the image names it
// chose).
std::string level_to_json_text(const Level& level);

}  // namespace tarn
