// Play's scratch folders (editor/ui/viewer_launcher.h): the editor's own goes when it exits,
// and a crashed editor's is removed at the next start, while nothing this tool did not make
// (no marker, a live pid, another name, a link) is touched.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "ui/viewer_launcher.h"

namespace fs = std::filesystem;
using tarn::editor::PlayScratch;
using tarn::editor::remove_stale_play_folders;

namespace {

struct TempRoot {
  fs::path path;
  TempRoot() {
    std::string pattern = (fs::temp_directory_path() / "tarn-play-test-XXXXXX").string();
    path = ::mkdtemp(pattern.data());
  }
  ~TempRoot() { fs::remove_all(path); }
};

void touch(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "x";
}

// A pid no process can have: past the kernel's largest.
pid_t pid_of_no_process() {
  long pid_max = 4194304;
  std::ifstream("/proc/sys/kernel/pid_max") >> pid_max;
  return static_cast<pid_t>(pid_max + 1);
}

}  // namespace

TEST(PlayScratch, TheEditorsOwnFolderIsMarkedAndRemovedWhenItGoes) {
  TempRoot root;
  fs::path folder;
  {
    PlayScratch scratch(root.path);
    EXPECT_FALSE(fs::exists(scratch.folder()));  // nothing until Play needs it
    auto level = scratch.folder_for("twin-lakes");
    ASSERT_TRUE(level.ok()) << level.error().message();
    folder = scratch.folder();
    EXPECT_EQ(folder, root.path / ("tarn-play-" + std::to_string(::getpid())));
    EXPECT_EQ(*level, folder / "twin-lakes");
    EXPECT_TRUE(fs::is_regular_file(folder / ".tarn-play"));
    touch(*level / "level.json");
  }
  EXPECT_FALSE(fs::exists(folder));
}

TEST(PlayScratch, OnlyStaleFoldersThisToolMadeAreRemovedAtStart) {
  TempRoot root;
  const std::string dead = std::to_string(pid_of_no_process());
  const fs::path stale = root.path / ("tarn-play-" + dead);
  touch(stale / ".tarn-play");
  touch(stale / "level" / "level.json");
  // Not made by this tool: no marker.
  const fs::path unmarked = root.path / ("tarn-play-" + std::to_string(pid_of_no_process() + 1));
  touch(unmarked / "level.json");
  // A running editor's (this process stands in for it).
  const fs::path live = root.path / ("tarn-play-" + std::to_string(::getppid()));
  touch(live / ".tarn-play");
  // Other names.
  const fs::path other = root.path / ("tarn-play-" + dead + "x");
  touch(other / ".tarn-play");
  touch(root.path / "tarn-play-");
  // A link named like a stale folder, pointing at a marked folder elsewhere.
  const fs::path target = root.path / "elsewhere";
  touch(target / ".tarn-play");
  const fs::path link = root.path / ("tarn-play-" + std::to_string(pid_of_no_process() + 2));
  fs::create_directory_symlink(target, link);

  EXPECT_EQ(remove_stale_play_folders(root.path), 1u);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(unmarked / "level.json"));
  EXPECT_TRUE(fs::exists(live / ".tarn-play"));
  EXPECT_TRUE(fs::exists(other / ".tarn-play"));
  EXPECT_TRUE(fs::exists(root.path / "tarn-play-"));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::exists(target / ".tarn-play"));
  // A missing root is no error.
  EXPECT_EQ(remove_stale_play_folders(root.path / "missing"), 0u);
}
