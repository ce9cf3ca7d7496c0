#pragma once
// Crash-safe file replacement: content goes to a temporary file in the same folder, is
// fsynced, and only then renamed over the destination, so a reader sees the old file or
// the new one, never a mix.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace tarn {

// A set of files written together and committed in order (the last one is the commit
// point). Nothing visible changes until commit(); a destroyed, uncommitted transaction
// removes its temporary files.
class FileTransaction {
 public:
  enum class Backups { kKeep, kNone };
  explicit FileTransaction(std::filesystem::path folder, Backups backups = Backups::kKeep);
  ~FileTransaction();
  FileTransaction(const FileTransaction&) = delete;
  FileTransaction& operator=(const FileTransaction&) = delete;

  // Stages `name` (a file name in the folder) by calling `write` with a temporary path that
  // keeps the same extension; `write` must create that file. The file is fsynced.
  Status stage(const std::string& name,
               const std::function<Status(const std::filesystem::path& temp)>& write);
  Status stage_bytes(const std::string& name, const std::string& bytes);

  // For each staged file in order: keep the current one as `<name>.bak` (hard link, or a
  // copy where links are not supported) unless backups are off, then rename the staged file over
  // it; then fsync the folder.
  Status commit();

 private:
  struct Staged {
    std::string name;
    std::filesystem::path temp;
  };
  std::filesystem::path folder_;
  Backups backups_;
  std::vector<Staged> staged_;
  bool committed_ = false;
};

// Whether this process is denied creating files in `folder`: the folder itself when it exists,
// else its nearest existing ancestor (where a save would create it) — a folder without write
// permission or on a read-only file system. Asked with access(2), so root is denied only by
// the latter. False when something else is in the way (a file where the folder should be):
// that is not a permission problem and gets its own error.
bool write_permission_denied(const std::filesystem::path& folder);

// Writes bytes to `path` and fsyncs it.
Status write_file_synced(const std::filesystem::path& path, const std::string& bytes);
Status fsync_path(const std::filesystem::path& path, bool directory);
Result<std::string> read_file(const std::filesystem::path& path);

}  // namespace tarn
