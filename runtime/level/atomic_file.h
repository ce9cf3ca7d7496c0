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

// The file-system steps a save takes. A fault hook (tests only) sees each one before it runs.
enum class FileStep { kWrite, kFsync, kRename, kLink, kRemove };
const char* to_string(FileStep step);

// Called before each step with the path it acts on (a rename's destination); returns 0 to let
// the step run, or an errno value the step then fails with, as if the system call had
// returned it. A failed write leaves half of the file behind, as a full disk does. Tests inject
// ENOSPC, EIO or EROFS this way, or kill the process at a chosen step.
using FileFaultHook = std::function<int(FileStep step, const std::filesystem::path& path)>;

// Runs the file-system steps of a save, each asked of the hook first; errors name the path.
class FileSteps {
 public:
  explicit FileSteps(FileFaultHook hook = {}) : hook_(std::move(hook)) {}
  // Creates `path` (truncating it) with `bytes`, then fsyncs it: a kWrite and a kFsync step.
  Status write_bytes(const std::filesystem::path& path, const std::string& bytes) const;
  // `write` creates `path` (an image writer): a kWrite step; then a kFsync step.
  Status write_with(const std::filesystem::path& path,
                    const std::function<Status(const std::filesystem::path&)>& write) const;
  Status fsync_folder(const std::filesystem::path& folder) const;
  Status rename(const std::filesystem::path& from, const std::filesystem::path& to) const;
  // A hard link `to` for `from` (replacing `to`), or a copy where links are not supported.
  Status link_or_copy(const std::filesystem::path& from, const std::filesystem::path& to) const;
  // Removes a file; one that is already gone is fine.
  Status remove(const std::filesystem::path& path) const;

 private:
  int fault(FileStep step, const std::filesystem::path& path) const {
    return hook_ ? hook_(step, path) : 0;
  }
  Status fsync_file(const std::filesystem::path& path) const;
  FileFaultHook hook_;
};

// A temporary name beside `name` in `folder` that keeps its extension, so image writers that
// pick the format from the extension still work: "water.png" -> ".water.tmp-<pid>-<n>.png".
std::filesystem::path temp_path_for(const std::filesystem::path& folder, const std::string& name);
// Whether `file_name` is such a temporary name (of any process).
bool is_temp_name(const std::string& file_name);

// An output is a regular file or nothing yet: a device (/dev/null, /dev/full), a FIFO, a
// socket, a folder or a symbolic link in its place is refused, never replaced by a rename (as
// root a rename over /dev/null would replace the device node itself).
Status check_replaceable(const std::filesystem::path& target);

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
  FileSteps steps_;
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
