#include "level/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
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

// Writes bytes to an open descriptor, retrying interrupted writes; 0 or the errno.
int write_all(int fd, const char* data, size_t size) {
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    written += static_cast<size_t>(n);
  }
  return 0;
}

}  // namespace

const char* to_string(FileStep step) {
  switch (step) {
    case FileStep::kWrite:
      return "write";
    case FileStep::kFsync:
      return "fsync";
    case FileStep::kRename:
      return "rename";
    case FileStep::kLink:
      return "link";
    case FileStep::kRemove:
      return "remove";
  }
  return "step";
}

fs::path temp_path_for(const fs::path& folder, const std::string& name) {
  // pid and a per-process counter: two saves in one process never share a temporary name.
  static std::atomic<unsigned> counter{0};
  const fs::path target = folder / name;
  return target.parent_path() /
         ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
          std::to_string(counter++) + target.extension().string());
}

bool is_temp_name(const std::string& file_name) {
  // "." stem ".tmp-" pid "-" n extension
  const size_t tmp = file_name.find(".tmp-", 1);
  if (file_name.empty() || file_name[0] != '.' || tmp == std::string::npos) return false;
  size_t k = tmp + 5;
  const size_t pid_start = k;
  while (k < file_name.size() && std::isdigit(static_cast<unsigned char>(file_name[k])))
    ++k;
  if (k == pid_start || k >= file_name.size() || file_name[k] != '-') return false;
  const size_t count_start = ++k;
  while (k < file_name.size() && std::isdigit(static_cast<unsigned char>(file_name[k])))
    ++k;
  return k > count_start && (k == file_name.size() || file_name[k] == '.');
}

Status FileSteps::write_bytes(const fs::path& path, const std::string& bytes) const {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return io_error(path, "create", errno);
  // An injected failure writes half, as a disk that fills up mid-file does.
  const int injected = fault(FileStep::kWrite, path);
  const int err = write_all(fd, bytes.data(), injected ? bytes.size() / 2 : bytes.size());
  if (injected || err) {
    ::close(fd);
    return io_error(path, "write", injected ? injected : err);
  }
  if (const int fsync_fault = fault(FileStep::kFsync, path); fsync_fault) {
    ::close(fd);
    return io_error(path, "fsync", fsync_fault);
  }
  if (::fsync(fd) != 0) {
    const int fsync_err = errno;
    ::close(fd);
    return io_error(path, "fsync", fsync_err);
  }
  if (::close(fd) != 0) return io_error(path, "close", errno);
  return Ok{};
}

Status FileSteps::write_with(const fs::path& path,
                             const std::function<Status(const fs::path&)>& write) const {
  const int injected = fault(FileStep::kWrite, path);
  if (Status written = write(path); !written) return written;
  if (injected) {
    std::error_code ec;
    fs::resize_file(path, fs::file_size(path, ec) / 2, ec);
    return io_error(path, "write", injected);
  }
  return fsync_file(path);
}

Status FileSteps::fsync_file(const fs::path& path) const {
  if (const int injected = fault(FileStep::kFsync, path); injected)
    return io_error(path, "fsync", injected);
  return fsync_path(path, false);
}

Status FileSteps::fsync_folder(const fs::path& folder) const {
  if (const int injected = fault(FileStep::kFsync, folder); injected)
    return io_error(folder, "fsync", injected);
  return fsync_path(folder.empty() ? fs::path(".") : folder, true);
}

Status FileSteps::rename(const fs::path& from, const fs::path& to) const {
  const int injected = fault(FileStep::kRename, to);
  if (injected || ::rename(from.c_str(), to.c_str()) != 0)
    return io_error(to, "rename", injected ? injected : errno);
  return Ok{};
}

Status FileSteps::link_or_copy(const fs::path& from, const fs::path& to) const {
  if (const int injected = fault(FileStep::kLink, to); injected)
    return io_error(to, "backup", injected);
  std::error_code ec;
  fs::remove(to, ec);
  // A hard link keeps the old bytes under the new name without copying them; folders on
  // file systems without links get a copy instead.
  if (::link(from.c_str(), to.c_str()) != 0) {
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) return Error{to.string(), "backup", ec.message()};
  }
  return Ok{};
}

Status FileSteps::remove(const fs::path& path) const {
  if (const int injected = fault(FileStep::kRemove, path); injected)
    return io_error(path, "remove", injected);
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) return io_error(path, "remove", errno);
  return Ok{};
}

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
  return FileSteps().write_bytes(path, bytes);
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

Status FileTransaction::stage(const std::string& name,
                              const std::function<Status(const fs::path& temp)>& write) {
  // Before any temporary file is made beside it.
  if (Status replaceable = check_replaceable(folder_ / name); !replaceable) return replaceable;
  const fs::path temp = temp_path_for(folder_, name);
  std::error_code ec;
  fs::create_directories(temp.parent_path(), ec);
  if (ec) return Error{temp.parent_path().string(), "create folder", ec.message()};
  Status written = steps_.write_with(temp, write);
  if (!written) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return written;
  }
  staged_.push_back({name, temp});
  return Ok{};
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
    // A hard link keeps the old bytes under the backup name without a moment where the
    // target is missing.
    if (backups_ == Backups::kKeep && fs::exists(target, ec)) {
      if (Status kept = steps_.link_or_copy(target, folder_ / (s.name + ".bak")); !kept)
        return kept;
    }
    if (Status renamed = steps_.rename(s.temp, target); !renamed) return renamed;
  }
  committed_ = true;
  return steps_.fsync_folder(folder_);
}

}  // namespace tarn
