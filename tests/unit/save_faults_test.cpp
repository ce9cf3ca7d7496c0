// A level save has one commit point (issue 14): a changed multi-file level is saved over an old
// one while the process is killed before each of the save's writes, fsyncs, renames, links
// and removals in turn, and while each of them fails with ENOSPC, EIO or EROFS. After every
// one the folder must load as exactly the old level or exactly the new one, byte for byte
// (level.json's canonical text and the bytes of both images it names); a failure is one
// error line and leaves the old level. The editor's document keeps its `*` and its work.

#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "document_fixture.h"
#include "level/atomic_file.h"
#include "level/level_io.h"
#include "level_fixture.h"
#include "model/document.h"

namespace tarn {
namespace {

namespace fs = std::filesystem;
using testing::make_small_level;
using testing::read_text;
using testing::ScratchDir;

// What a folder loads as, byte for byte.
struct LevelBytes {
  std::string json;       // level.json's text, which must be the canonical text of its level
  std::string heightmap;  // the bytes of the images it names
  std::string mask;
  bool operator==(const LevelBytes&) const = default;
};

// Fails the test (and gives an empty value) when the folder does not load.
LevelBytes level_bytes(const fs::path& folder) {
  auto loaded = load_level(folder);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message();
  if (!loaded) return {};
  LevelBytes bytes{read_text(folder / "level.json"),
                   read_text(folder / loaded->level.terrain.heightmap_file),
                   read_text(folder / loaded->level.water.mask_file)};
  EXPECT_EQ(bytes.json, level_to_json_text(loaded->level)) << "level.json is not canonical";
  return bytes;
}

// The folder's entries, leaving out the .bak files (a save may refresh those before it fails).
std::set<std::string> listing(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(entry.path(), folder).string();
    if (!name.ends_with(".bak")) names.insert(name);
  }
  return names;
}

struct Step {
  FileStep step;
  fs::path path;
};

// An old level on disk and a new one that changes level.json and both images.
struct SaveFaultsTest : ::testing::Test {
  ScratchDir dir;
  fs::path old_folder = dir / "old";
  Level new_level = make_small_level();
  LevelBytes old_bytes, new_bytes;
  std::vector<Step> steps;  // every step of the save, in order
  size_t commit_step = 0;   // the index of level.json's rename

  void SetUp() override {
    ASSERT_TRUE(save_level(make_small_level(), old_folder).ok());
    old_bytes = level_bytes(old_folder);
    new_level.name = "Changed";
    new_level.terrain.heightmap.values[5] = 0.75f;
    new_level.water.mask.ids[3] = 1;
    const fs::path probe = copy_of_old("probe");
    SaveOptions options;
    options.fault_hook = [this](FileStep step, const fs::path& path) {
      steps.push_back({step, path});
      return 0;
    };
    ASSERT_TRUE(save_level(new_level, probe, options).ok());
    new_bytes = level_bytes(probe);
    ASSERT_NE(new_bytes.heightmap, old_bytes.heightmap);
    ASSERT_NE(new_bytes.mask, old_bytes.mask);
    ASSERT_NE(new_bytes.json, old_bytes.json);
    bool found = false;
    for (size_t k = 0; k < steps.size(); ++k) {
      if (steps[k].step == FileStep::kRename && steps[k].path == probe / "level.json") {
        commit_step = k;
        found = true;
      }
    }
    ASSERT_TRUE(found) << "no rename of level.json among the save's steps";
  }

  fs::path copy_of_old(const std::string& name) {
    const fs::path copy = dir / name;
    fs::remove_all(copy);
    fs::copy(old_folder, copy, fs::copy_options::recursive);
    return copy;
  }

  // Options whose hook fails step `at` (counted from 0) with `err`.
  static SaveOptions failing_at(size_t at, int err) {
    SaveOptions options;
    auto count = std::make_shared<size_t>(0);
    options.fault_hook = [count, at, err](FileStep, const fs::path&) {
      return (*count)++ == at ? err : 0;
    };
    return options;
  }

  size_t first_link_step() const {
    for (size_t k = 0; k < steps.size(); ++k)
      if (steps[k].step == FileStep::kLink) return k;
    return steps.size();
  }
  static size_t count_backups(const fs::path& folder) {
    size_t count = 0;
    for (const auto& entry : fs::directory_iterator(folder))
      count += entry.path().extension() == ".bak" ? 1 : 0;
    return count;
  }

  std::string describe(size_t k) const {
    return "step " + std::to_string(k) + " (" + to_string(steps[k].step) + " " +
           steps[k].path.filename().string() + ")";
  }
};

TEST_F(SaveFaultsTest, TheSaveWritesFsyncsAndRenamesInTheOrderOfOneCommitPoint) {
  // The images' renames come before level.json's, which is followed by the folder's fsync;
  // only after that is anything removed.
  size_t last_image_rename = 0, first_remove = steps.size();
  for (size_t k = 0; k < steps.size(); ++k) {
    if (steps[k].step == FileStep::kRename && k != commit_step) last_image_rename = k;
    if (steps[k].step == FileStep::kRemove && k > commit_step)
      first_remove = std::min(first_remove, k);
  }
  EXPECT_LT(last_image_rename, commit_step);
  ASSERT_LT(commit_step + 1, steps.size());
  EXPECT_EQ(steps[commit_step + 1].step, FileStep::kFsync);
  EXPECT_GT(first_remove, commit_step + 1) << "the old images go only after the commit is durable";
  EXPECT_LT(first_remove, steps.size()) << "the old images are removed";
}

TEST_F(SaveFaultsTest, AKillBeforeAnyStepLeavesExactlyTheOldOrTheNewLevel) {
  ::testing::FLAGS_gtest_death_test_style = "fast";
  size_t old_count = 0, new_count = 0;
  for (size_t k = 0; k < steps.size(); ++k) {
    SCOPED_TRACE(describe(k));
    const fs::path trial = copy_of_old("trial");
    SaveOptions options;
    auto count = std::make_shared<size_t>(0);
    options.fault_hook = [count, k](FileStep, const fs::path&) {
      if ((*count)++ == k) ::raise(SIGKILL);
      return 0;
    };
    EXPECT_EXIT(
        {
          (void)save_level(new_level, trial, options);
          std::_Exit(0);
        },
        ::testing::KilledBySignal(SIGKILL), "");
    const LevelBytes after = level_bytes(trial);
    if (k <= commit_step) {
      EXPECT_EQ(after, old_bytes) << "killed before the commit: the old level";
      old_count += after == old_bytes;
    } else {
      EXPECT_EQ(after, new_bytes) << "killed after the commit: the new level";
      new_count += after == new_bytes;
    }
    // A later save over what the kill left gives the new level and sweeps the leftovers.
    ASSERT_TRUE(save_level(new_level, trial).ok());
    EXPECT_EQ(level_bytes(trial), new_bytes);
    std::set<std::string> names = listing(trial);
    EXPECT_EQ(names.size(), 3u) << "leftovers beside level.json and its two images";
  }
  EXPECT_EQ(old_count + new_count, steps.size());
  EXPECT_GT(old_count, 5u);
  EXPECT_GT(new_count, 1u);
}

TEST_F(SaveFaultsTest, AFailingStepGivesOneErrorLineAndLeavesTheOldLevelWithNothingBeside) {
  for (const int err : {ENOSPC, EIO, EROFS}) {
    for (size_t k = 0; k < steps.size(); ++k) {
      if (err == ENOSPC && steps[k].step != FileStep::kWrite) continue;  // only writes fill up
      SCOPED_TRACE(std::string(std::strerror(err)) + " at " + describe(k));
      const fs::path trial = copy_of_old("trial");
      const std::set<std::string> before = listing(trial);
      const Status saved = save_level(new_level, trial, failing_at(k, err));
      if (k <= commit_step) {
        ASSERT_FALSE(saved.ok());
        const std::string message = saved.error().message();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        if (err == EROFS) {
          EXPECT_EQ(message, trial.string() + ": folder is not writable");
        } else {
          EXPECT_NE(message.find(std::strerror(err)), std::string::npos) << message;
        }
        EXPECT_EQ(level_bytes(trial), old_bytes);
        EXPECT_EQ(listing(trial), before) << "nothing the failed save wrote is left";
        if (k < first_link_step()) {
          EXPECT_EQ(count_backups(trial), 0u) << "a failure before the backups touches none";
        }
      } else if (steps[k].step == FileStep::kFsync) {
        // The folder's fsync after the commit: reported, and the new level is in place.
        EXPECT_FALSE(saved.ok());
        EXPECT_EQ(level_bytes(trial), new_bytes);
      } else {
        // Removing what no level names any more is cleaning up: the save has succeeded.
        EXPECT_TRUE(saved.ok()) << saved.error().message();
        EXPECT_EQ(level_bytes(trial), new_bytes);
      }
    }
  }
}

TEST_F(SaveFaultsTest, AnUnchangedImageKeepsItsFileAndAChangedOneGetsAContentName) {
  Level renamed = make_small_level();
  renamed.name = "Renamed";
  const fs::path trial = copy_of_old("trial");
  ASSERT_TRUE(save_level(renamed, trial).ok());
  const std::set<std::string> names = listing(trial);
  EXPECT_EQ(names, (std::set<std::string>{"level.json", "terrain.png", "water.png"}));

  renamed.water.mask.ids[3] = 1;
  ASSERT_TRUE(save_level(renamed, trial).ok());
  auto loaded = load_level(trial);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  EXPECT_EQ(loaded->level.terrain.heightmap_file, "terrain.png");
  const std::string mask_name = loaded->level.water.mask_file;
  EXPECT_EQ(mask_name, content_file_name("water.png", read_text(trial / mask_name)));
  EXPECT_EQ(listing(trial), (std::set<std::string>{"level.json", "terrain.png", mask_name}));
  // The old mask went; its bytes stay as the backup.
  EXPECT_EQ(read_text(trial / "water.png.bak"), read_text(old_folder / "water.png"));
}

TEST(ContentFileName, IsTheStemTheXxh64OfTheBytesAndTheExtension) {
  // XXH64 of no bytes with seed 0 is ef46db3751d8e999 (the xxHash reference value).
  EXPECT_EQ(content_file_name("water.png", ""), "water-ef46db3751d8e999.png");
  EXPECT_EQ(content_file_name("water-0123456789abcdef.png", ""), "water-ef46db3751d8e999.png");
  EXPECT_EQ(content_file_name("images/terrain.exr", ""), "images/terrain-ef46db3751d8e999.exr");
  EXPECT_NE(content_file_name("water.png", "a"), content_file_name("water.png", "b"));
}

}  // namespace
}  // namespace tarn

namespace tarn::editor {
namespace {

using tarn::testing::read_text;

struct DocumentSaveFaultTest : DocumentFixture {};

TEST_F(DocumentSaveFaultTest, AFailedSaveKeepsTheStarAndTheWorkAndALaterSaveWritesIt) {
  for (const int err : {ENOSPC, EIO, EROFS}) {
    SCOPED_TRACE(std::strerror(err));
    // Fails the first write of every save while `failing` is set.
    auto failing = std::make_shared<bool>(true);
    config.save_fault_hook = [failing, err](FileStep step, const std::filesystem::path&) {
      return *failing && step == FileStep::kWrite ? err : 0;
    };
    Document document = open_document();
    paint(document, {20.0, 16.0});
    const Level painted = document.level();
    const std::string json_before = read_text(level_folder / "level.json");
    const Status saved = document.save();
    ASSERT_FALSE(saved.ok());
    EXPECT_EQ(saved.error().message().find('\n'), std::string::npos);
    EXPECT_TRUE(document.dirty());
    EXPECT_EQ(document.title(), "pond *");
    EXPECT_EQ(document.level(), painted) << "the work is kept";
    EXPECT_EQ(read_text(level_folder / "level.json"), json_before);
    auto on_disk = load_level(level_folder);
    ASSERT_TRUE(on_disk.ok());
    EXPECT_NE(on_disk->level.water.mask, painted.water.mask);

    *failing = false;
    ASSERT_TRUE(document.save().ok());
    EXPECT_FALSE(document.dirty());
    auto saved_level = load_level(level_folder);
    ASSERT_TRUE(saved_level.ok()) << saved_level.error().message();
    EXPECT_EQ(saved_level->level.water.mask, painted.water.mask);
    // Back to the original for the next round.
    ASSERT_TRUE(save_level(tarn::testing::make_small_level(), level_folder).ok());
  }
}

}  // namespace
}  // namespace tarn::editor
