#pragma once
// Play: tarn-viewer runs as a child process beside the editor, which never waits for it.
// Finished children are reaped each frame so none lingers as a zombie.

#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

#include "core/error.h"

namespace tarn::editor {

// The folder of the running executable (where tarn-viewer lies too: build/bin/).
std::filesystem::path executable_folder();

class ViewerLauncher {
 public:
  explicit ViewerLauncher(std::filesystem::path viewer) : viewer_(std::move(viewer)) {}

  // Starts the viewer on `level_folder`; returns its process id.
  Result<pid_t> launch(const std::filesystem::path& level_folder,
                       const std::vector<std::string>& extra_args = {});
  // Collects children that exited; returns how many are still running.
  size_t reap();
  const std::filesystem::path& viewer() const { return viewer_; }

 private:
  std::filesystem::path viewer_;
  std::vector<pid_t> running_;
};

}  // namespace tarn::editor
