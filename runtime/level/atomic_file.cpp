#include "level/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace tarn {

namespace fs = std::filesystem;

namespace {

Error io_error(const fs::path& path, const std::string& what, int err) {
  return Error{path.string(), what, std::strerror(err)};
}

// A temporary name beside `name` that keeps its extension, so image writers that pick the
// format from the extension still work: "water.png" -> ".water.tmp-1234.png".
fs::path temp_path_for(const fs::path& folder, const std::string& name) {
  // pid and a per-process counter: two saves in one process never share a temporary name.
  static std::atomic<unsigned> counter{0};
  const fs::path target = folder / name;
  return target.parent_path() /
         ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
          std::to_string(counter++) + target.extension().string());
}

}  // namespace

Status fsync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return io_error(path, "open for fsync", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) return io_error(path, "fsync", err);
  return Ok{};
}

bool write_permission_denied(const fs::path& folder) {
  std::error_code ec;
  fs::path existing = folder.empty() ? fs::path(".") : folder;
  while (!fs::exists(existing, ec)) {
    const bool has_parent = existing.has_parent_path() && existing.parent_path() != existing;
    existing = has_parent ? existing.parent_path() : fs::path(".");
    if (!has_parent) break;
  }
  if (!fs::is_directory(existing, ec)) return false;
  return ::access(existing.c_str(), W_OK | X_OK) != 0 && (errno == EACCES || errno == EROFS);
}

Status write_file_synced(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return io_error(path, "create", errno);
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return io_error(path, "write", err);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return io_error(path, "fsync", err);
  }
  if (::close(fd) != 0) return io_error(path, "close", errno);
  return Ok{};
}

Result<std::string> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return Error{path.string(), "file", std::string("cannot be read: ") + std::strerror(errno)};
  std::ostringstream out;
  out << in.rdbuf();
  if (in.bad()) return Error{path.string(), "read", "read failed"};
  return out.str();
}

FileTransaction::FileTransaction(fs::path folder, Backups backups)
    : folder_(std::move(folder)), backups_(backups) {}

FileTransaction::~FileTransaction() {
  if (committed_) return;
  std::error_code ignored;
  for (const Staged& s : staged_)
    fs::remove(s.temp, ignored);
}

namespace {

// An output is a regular file or nothing yet: a device (/dev/null, /dev/full), a FIFO, a socket,
// a folder or a symbolic link in its place is refused, never replaced by a rename (as root a
// rename over /dev/null would replace the device node itself).
Status check_replaceable(const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (ec || status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular) {
    return Ok{};
  }
  const char* what = status.type() == fs::file_type::directory   ? "a folder"
                     : status.type() == fs::file_type::symlink   ? "a symbolic link"
                     : status.type() == fs::file_type::fifo      ? "a FIFO"
                     : status.type() == fs::file_type::socket    ? "a socket"
                     : status.type() == fs::file_type::character ? "a character device"
                     : status.type() == fs::file_type::block     ? "a block device"
                                                                 : "not a regular file";
  return Error{target.string(), "", std::string("is ") + what + ", not a file: it is not replaced"};
}

}  // namespace

Status FileTransaction::stage(const std::string& name,
                              const std::function<Status(const fs::path& temp)>& write) {
  // Before any temporary file is made beside it.
  if (Status replaceable = check_replaceable(folder_ / name); !replaceable) return replaceable;
  const fs::path temp = temp_path_for(folder_, name);
  std::error_code ec;
  fs::create_directories(temp.parent_path(), ec);
  if (ec) return Error{temp.parent_path().string(), "create folder", ec.message()};
  Status written = write(temp);
  if (!written) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return written;
  }
  staged_.push_back({name, temp});
  return fsync_path(temp, false);
}

Status FileTransaction::stage_bytes(const std::string& name, const std::string& bytes) {
  return stage(name, [&](const fs::path& temp) { return write_file_synced(temp, bytes); });
}

Status FileTransaction::commit() {
  // Refuse before anything is renamed, so a blocked target leaves the old set intact.
  for (const Staged& s : staged_) {
    std::error_code ec;
    if (fs::is_directory(folder_ / s.name, ec)) {
      return Error{(folder_ / s.name).string(), "save", "a folder is in the way of the file"};
    }
    if (Status replaceable = check_replaceable(folder_ / s.name); !replaceable) return replaceable;
  }
  for (const Staged& s : staged_) {
    const fs::path target = folder_ / s.name;
    std::error_code ec;
    if (backups_ == Backups::kKeep && fs::exists(target, ec)) {
      const fs::path backup = folder_ / (s.name + ".bak");
      fs::remove(backup, ec);
      // A hard link keeps the old bytes under the backup name without a moment where the
      // target is missing; folders on filesystems without links get a copy instead.
      if (::link(target.c_str(), backup.c_str()) != 0) {
        fs::copy_file(target, backup, fs::copy_options::overwrite_existing, ec);
        if (ec) return Error{backup.string(), "backup", ec.message()};
      }
    }
    if (::rename(s.temp.c_str(), target.c_str()) != 0) {
      return io_error(target, "rename", errno);
    }
  }
  committed_ = true;
  return fsync_path(folder_, true);
}

}  // namespace tarn
