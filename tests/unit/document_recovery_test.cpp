// The editor document's ways of losing work (issue 14): Save As onto another level and the
// `.bak` rule, recovery copies that outlive the work they held, how an offered copy differs
// from the level on disk, and saves into a folder that is not writable.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "level/atomic_file.h"
#include "level/level_io.h"
#include "document_fixture.h"
#include "level_fixture.h"
#include "model/document.h"

namespace tarn::editor {
namespace {

namespace fs = std::filesystem;
using tarn::testing::make_small_level;
using tarn::testing::read_text;
using tarn::testing::write_text;

struct DocumentRecoveryTest : DocumentFixture {
  fs::path other_folder = dir / "other";

  void SetUp() override {
    DocumentFixture::SetUp();
    Level other = make_small_level();
    other.name = "Other level";
    other.water.surfaces.pop_back();  // surface 7 goes, and its one sample
    std::replace(other.water.mask.ids.begin(), other.water.mask.ids.end(), uint16_t{7},
                 uint16_t{0});
    ASSERT_TRUE(save_level(other, other_folder).ok());
  }
  // Makes the recovery look written `seconds` after (or before) the level's level.json.
  void age_recovery(const Document& document, int seconds) {
    const auto level_time = fs::last_write_time(level_folder / "level.json");
    fs::last_write_time(document.recovery_folder() / "level.json",
                        level_time + std::chrono::seconds(seconds));
  }
};

// --- Save As onto a folder that holds a level, and the .bak rule ---

TEST_F(DocumentRecoveryTest, SaveAsAsksOnlyForAFolderHoldingAnotherLevel) {
  Document document = open_document();
  EXPECT_TRUE(document.save_as_replaces_level(other_folder));
  EXPECT_FALSE(document.save_as_replaces_level(level_folder));  // its own: that is a save
  EXPECT_FALSE(document.save_as_replaces_level(dir / "pond/"));
  fs::create_directory_symlink(level_folder, dir / "link-to-pond");
  EXPECT_FALSE(document.save_as_replaces_level(dir / "link-to-pond"));
  EXPECT_FALSE(document.save_as_replaces_level(dir / "new-folder"));
  write_text(dir / "notes" / "readme.txt", "not a level");
  EXPECT_FALSE(document.save_as_replaces_level(dir / "notes"));
  // An untitled level replaces whatever level is there.
  Document untitled = Document::create_untitled(make_small_level(), config, 0.0);
  EXPECT_TRUE(untitled.save_as_replaces_level(level_folder));
}

TEST_F(DocumentRecoveryTest, SaveAsOntoAnotherLevelKeepsThatLevelAsTheBackupThroughLaterSaves) {
  const std::string other_json = read_text(other_folder / "level.json");
  const std::string other_mask = read_text(other_folder / "water.png");
  Document document = open_document();
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.save_as(other_folder).ok());
  EXPECT_EQ(read_text(other_folder / "level.json.bak"), other_json);
  EXPECT_EQ(read_text(other_folder / "water.png.bak"), other_mask);
  const std::string first_save = read_text(other_folder / "level.json");
  ASSERT_NE(first_save, other_json);

  // Ctrl+S twice more: the .bak files still hold the level the Save As replaced.
  paint(document, {6.0, 6.0});
  ASSERT_TRUE(document.save().ok());
  document.editor().set_level_name("Renamed");
  ASSERT_TRUE(document.save().ok());
  EXPECT_EQ(read_text(other_folder / "level.json.bak"), other_json);
  EXPECT_EQ(read_text(other_folder / "water.png.bak"), other_mask);
  EXPECT_NE(read_text(other_folder / "level.json"), first_save);
}

TEST_F(DocumentRecoveryTest, BackupIsTheLevelAsOpenedNotAnEarlierSaveOfThisDocument) {
  const std::string opened_json = read_text(level_folder / "level.json");
  Document document = open_document();
  document.editor().set_level_name("First");
  ASSERT_TRUE(document.save().ok());
  document.editor().set_level_name("Second");
  ASSERT_TRUE(document.save().ok());
  EXPECT_EQ(read_text(level_folder / "level.json.bak"), opened_json);
  // A second document on the folder starts again: its first save backs up what it opened.
  const std::string second_json = read_text(level_folder / "level.json");
  Document again = open_document();
  again.editor().set_level_name("Third");
  ASSERT_TRUE(again.save().ok());
  EXPECT_EQ(read_text(level_folder / "level.json.bak"), second_json);
}

// --- Recovery copies exist only while they hold work the disk lacks ---

TEST_F(DocumentRecoveryTest, UndoingBackToTheSavedStateRemovesTheRecoveryCopy) {
  config.autosave_interval_s = 1.0;
  Document document = open_document();
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.autosave(2.0).value());
  ASSERT_TRUE(fs::exists(document.recovery_folder() / "level.json"));
  // Still dirty: the copy stays.
  EXPECT_FALSE(document.autosave(2.5).value());
  EXPECT_TRUE(fs::exists(document.recovery_folder()));
  ASSERT_TRUE(document.editor().undo());
  ASSERT_FALSE(document.dirty());
  // autosave() runs every frame: a clean document's copy goes at once, without a write.
  EXPECT_FALSE(document.autosave(2.6).value());
  EXPECT_FALSE(fs::exists(document.recovery_folder()));
  EXPECT_TRUE(list_recoveries(config).empty());
  // Dirty again: the next autosave writes a fresh copy.
  ASSERT_TRUE(document.editor().redo());
  EXPECT_TRUE(document.autosave(4.0).value());
  EXPECT_TRUE(fs::exists(document.recovery_folder() / "level.json"));
  ASSERT_TRUE(document.editor().undo());
  EXPECT_TRUE(document.drop_recovery_if_clean().value());
  EXPECT_FALSE(fs::exists(document.recovery_folder()));
  EXPECT_FALSE(document.drop_recovery_if_clean().value());
}

TEST_F(DocumentRecoveryTest, ACleanDocumentLeavesACrashedEditorsCopyAlone) {
  {
    // An editor that autosaved and then died: its copy stays behind.
    Document crashed = open_document();
    paint(crashed, {20.0, 16.0});
    ASSERT_TRUE(crashed.write_recovery(0.0).ok());
  }
  Document document = open_document();
  EXPECT_FALSE(document.drop_recovery_if_clean().value());
  EXPECT_FALSE(document.autosave(1000.0).value());
  EXPECT_TRUE(fs::exists(document.recovery_folder() / "level.json"));
}

TEST_F(DocumentRecoveryTest, SavingARecoveredUntitledLevelRemovesTheCopyItCameFrom) {
  config.untitled_recovery_name = "untitled-41";
  Document crashed = Document::create_untitled(make_small_level(), config, 0.0);
  ASSERT_TRUE(crashed.write_recovery(0.0).ok());
  const std::vector<RecoveryInfo> found = list_recoveries(config);
  ASSERT_EQ(found.size(), 1u);
  config.untitled_recovery_name = "untitled-42";  // the next editor has another pid
  auto recovered = Document::recover(found[0], config, 0.0);
  ASSERT_TRUE(recovered.ok()) << recovered.error().message();
  ASSERT_TRUE(recovered->save_as(dir / "saved").ok());
  EXPECT_FALSE(fs::exists(found[0].recovery_folder));
  EXPECT_TRUE(list_recoveries(config).empty());
}

// --- What the recovery offer shows ---

TEST_F(DocumentRecoveryTest, DifferencesNameSurfacesMaskSamplesPropsAndSettings) {
  const Level on_disk = make_small_level();
  EXPECT_TRUE(describe_level_differences(on_disk, on_disk).empty());
  Level copy = on_disk;
  copy.name = "Small 2";
  copy.water.surfaces[0].level_m += 1.0;
  copy.water.surfaces[0].fog.density = 0.5;
  copy.water.surfaces.erase(copy.water.surfaces.begin() + 1);  // surface 7
  WaterSurface added;
  added.id = 9;
  added.name = "New pond";
  copy.water.surfaces.push_back(added);
  copy.water.mask.ids[0] = 9;
  copy.water.mask.ids[1] = 9;
  copy.water.mask.ids[static_cast<size_t>(9) * copy.water.mask.width + 12] = 0;
  copy.props[0].yaw_deg = 90.0;
  copy.props.push_back(Prop{"props/crate.glb", {1.0, 1.0, 1.0}, 0.0, 1.0, true, false});
  copy.schedule.captures_per_frame = 1;
  copy.render.fresnel_exponent = 3.0;
  copy.cameras.clear();
  const std::vector<std::string> expected = {
      "name: \"Small\" on disk, \"Small 2\" in the copy",
      "surface 1 \"Upper pond\": changed: level, fog",
      "surface 9 \"New pond\": added",
      "surface 7 \"Lower pond\": removed (it is on disk, not in the copy)",
      "mask: 3 samples changed",
      "prop 0 (props/rock.glb): changed",
      "prop 1 (props/crate.glb): added",
      "reflection schedule changed",
      "water rendering settings changed",
      "camera paths changed",
  };
  EXPECT_EQ(describe_level_differences(on_disk, copy), expected);

  Level fewer_props = on_disk;
  fewer_props.props.clear();
  fewer_props.terrain.heightmap.values[5] = 0.0f;
  EXPECT_EQ(
      describe_level_differences(on_disk, fewer_props),
      (std::vector<std::string>{"terrain: heightmap changed", "prop 0 (props/rock.glb): removed"}));
}

TEST_F(DocumentRecoveryTest, OfferedCopyCarriesItsTimesAndWhatItLacksOnDisk) {
  // The case: a copy autosaved before a surface was added and saved.
  Document document = open_document();
  paint(document, {20.0, 16.0});
  ASSERT_TRUE(document.write_recovery(0.0).ok());
  Level saved = make_small_level();
  WaterSurface added;
  added.id = 3;
  added.name = "Saved pond";
  saved.water.surfaces.push_back(added);
  ASSERT_TRUE(save_level(saved, level_folder).ok());
  age_recovery(document, -30);

  const std::vector<RecoveryInfo> all = list_recoveries(config);
  ASSERT_EQ(all.size(), 1u);
  const RecoveryInfo& info = all[0];
  EXPECT_FALSE(info.newer_than_level);
  ASSERT_TRUE(info.level_time.has_value());
  EXPECT_EQ(*info.level_time - info.copy_time, std::chrono::seconds(30));
  auto differences = recovery_differences(info);
  ASSERT_TRUE(differences.ok()) << differences.error().message();
  ASSERT_EQ(differences->size(), 2u);
  EXPECT_EQ((*differences)[0],
            "surface 3 \"Saved pond\": removed (it is on disk, not in the copy)");
  EXPECT_NE((*differences)[1].find("samples changed"), std::string::npos) << (*differences)[1];

  age_recovery(document, 30);
  EXPECT_TRUE(list_recoveries(config)[0].newer_than_level);
  // A copy equal to the level on disk has no differences (the editor removes such copies).
  ASSERT_TRUE(save_level(document.level(), level_folder).ok());
  EXPECT_TRUE(recovery_differences(list_recoveries(config)[0]).value().empty());
  // The level gone, or not loading: one line says so.
  fs::remove(level_folder / "level.json");
  EXPECT_EQ(recovery_differences(list_recoveries(config)[0]).value(),
            std::vector<std::string>{"the level is no longer on disk"});
  write_text(level_folder / "level.json", "{");
  const auto broken = recovery_differences(list_recoveries(config)[0]).value();
  ASSERT_EQ(broken.size(), 1u);
  EXPECT_EQ(broken[0].rfind("the level on disk does not load: ", 0), 0u) << broken[0];
}

// --- Saving into a folder this process may not write ---

TEST_F(DocumentRecoveryTest, SaveIntoAFolderThatIsNotWritableSaysSoAndNamesTheFolder) {
  Document document = open_document();
  paint(document, {20.0, 16.0});
  fs::permissions(level_folder,
                  fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                  fs::perm_options::remove);
  // Root writes into read-only folders: the save runs in a child that has given up root.
  EXPECT_EXIT(
      {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) std::_Exit(2);
        const Status saved = document.save();
        const bool right =
            !saved.ok() && document.dirty() && write_permission_denied(level_folder) &&
            saved.error().message() == level_folder.string() + ": folder is not writable";
        // Save As into a missing folder below one that is not writable: the same words.
        const Status saved_as = document.save_as(level_folder / "sub" / "level");
        const bool right_as = !saved_as.ok() && saved_as.error().message() ==
                                                    (level_folder / "sub" / "level").string() +
                                                        ": folder is not writable";
        std::_Exit(right && right_as ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
  fs::permissions(level_folder, fs::perms::owner_all, fs::perm_options::add);
  // Something in the way is not a permission problem.
  write_text(dir / "a-file", "x");
  EXPECT_FALSE(write_permission_denied(dir / "a-file"));
  EXPECT_FALSE(write_permission_denied(dir / "missing" / "deeper"));
}

}  // namespace
}  // namespace tarn::editor
