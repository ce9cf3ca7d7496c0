#include "ui/viewer_launcher.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

extern char** environ;

namespace tarn::editor {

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
