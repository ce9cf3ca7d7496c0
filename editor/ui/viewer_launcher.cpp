#include "ui/viewer_launcher.h"

#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <optional>

extern char** environ;

namespace tarn::editor {

namespace {

constexpr const char* kPlayFolderPrefix = "tarn-play-";
constexpr const char* kPlayMarker = ".tarn-play";

// The pid in "tarn-play-<pid>"; none for any other name.
std::optional<pid_t> play_folder_pid(const std::string& name) {
  const std::string prefix = kPlayFolderPrefix;
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
    return std::nullopt;
  long long pid = 0;
  const char* first = name.data() + prefix.size();
  const char* last = name.data() + name.size();
  const auto [end, ec] = std::from_chars(first, last, pid);
  if (ec != std::errc() || end != last || pid <= 0) return std::nullopt;
  return static_cast<pid_t>(pid);
}

bool process_running(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

}  // namespace

PlayScratch::PlayScratch(std::filesystem::path temp_root)
    : folder_(std::move(temp_root) / (kPlayFolderPrefix + std::to_string(::getpid()))) {}

PlayScratch::~PlayScratch() {
  if (!created_) return;
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

Result<std::filesystem::path> PlayScratch::folder_for(const std::string& name) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) return Error{folder_.string(), "create folder", ec.message()};
  created_ = true;
  const std::filesystem::path marker = folder_ / kPlayMarker;
  if (!std::filesystem::exists(marker, ec)) {
    std::ofstream out(marker);
    out << "tarn-editor play scratch of pid " << ::getpid() << "\n";
    if (!out) return Error{marker.string(), "write", "could not write the marker file"};
  }
  return folder_ / name;
}

size_t remove_stale_play_folders(const std::filesystem::path& temp_root) {
  size_t removed = 0;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(temp_root, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::optional<pid_t> pid = play_folder_pid(it->path().filename().string());
    if (!pid || *pid == ::getpid() || process_running(*pid)) continue;
    struct stat info {};
    // lstat: a link named like a play folder is not one.
    if (::lstat(it->path().c_str(), &info) != 0 || !S_ISDIR(info.st_mode) ||
        info.st_uid != ::getuid()) {
      continue;
    }
    std::error_code marker_ec;
    if (std::filesystem::symlink_status(it->path() / kPlayMarker, marker_ec).type() !=
        std::filesystem::file_type::regular) {
      continue;
    }
    std::error_code remove_ec;
    std::filesystem::remove_all(it->path(), remove_ec);
    if (!remove_ec) ++removed;
  }
  return removed;
}

std::filesystem::path executable_folder() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() : self.parent_path();
}

Result<pid_t> ViewerLauncher::launch(const std::filesystem::path& level_folder,
                                     const std::vector<std::string>& extra_args) {
  std::vector<std::string> args = {viewer_.string(), level_folder.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<char*> argv;
  for (std::string& arg : args)
    argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, viewer_.c_str(), nullptr, nullptr, argv.data(), environ);
  if (failed != 0) return Error{viewer_.string(), "start", std::strerror(failed)};
  running_.push_back(pid);
  return pid;
}

size_t ViewerLauncher::reap() {
  std::erase_if(running_, [](pid_t pid) {
    int status = 0;
    const pid_t done = waitpid(pid, &status, WNOHANG);
    return done == pid || (done < 0 && errno == ECHILD);
  });
  return running_.size();
}

}  // namespace tarn::editor
