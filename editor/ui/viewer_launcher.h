#pragma once
// Play: tarn-viewer runs as a child process beside the editor, which never waits for it.
// Finished children are reaped each frame so none lingers as a zombie. Unsaved work is played
// from a scratch copy (PlayScratch) that goes when the editor exits.

#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

#include "core/error.h"

namespace tarn::editor {

// The folder of the running executable (where tarn-viewer lies too: build/bin/).
std::filesystem::path executable_folder();

// The scratch folder Play writes unsaved levels into: <temp root>/tarn-play-<pid>/, marked as
// this tool's by a file `.tarn-play` naming the pid. The destructor removes it (the viewer has
// read the level by then; a viewer still running keeps what it loaded). Folders that crashed
// editors left behind are removed by remove_stale_play_folders(), and only those: named
// tarn-play-<pid>, holding the marker, owned by this user, and whose pid is not running.
class PlayScratch {
 public:
  explicit PlayScratch(std::filesystem::path temp_root);
  ~PlayScratch();
  PlayScratch(const PlayScratch&) = delete;
  PlayScratch& operator=(const PlayScratch&) = delete;

  // <root>/tarn-play-<pid>/<name>/, creating the marked parent folder.
  Result<std::filesystem::path> folder_for(const std::string& name);
  // <root>/tarn-play-<pid>; it exists once folder_for() succeeded.
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  bool created_ = false;
};

// Removes the play folders of editors that are gone (see PlayScratch); returns how many.
size_t remove_stale_play_folders(const std::filesystem::path& temp_root);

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
