#pragma once
// The editor's document: the level being edited, the folder it lives in, whether it has
// unsaved changes, saving through the runtime's atomic save_level, and autosave to a recovery
// folder so a crash loses at most one autosave interval of work. Time comes in as values
// (now_s: any monotonic clock in seconds, e.g. glfwGetTime()); there is no hidden clock.
//
// Dirty: any change since the last successful save (or since opening). Undoing back to the
// saved state makes the document clean again; redoing away from it makes it dirty. A level
// that was never saved (new from a heightmap, or recovered) is dirty until saved. Autosave
// never clears dirty. A failed save returns the Error, keeps dirty and leaves the files on disk
// as they were (save_level's guarantee).
//
// Backups: save_level keeps the files a save replaces as `<name>.bak`. A document writes them
// only on its first save into a folder; its later saves into the same folder leave them alone.
// So the `.bak` files hold the level that was in the folder before this document first wrote
// there — the level as opened, or the other level a Save As replaced — and never the
// document's own first save (Save As onto a level, then Ctrl+S, keeps the replaced level).
//
// Recovery files live under the recovery root, by default $XDG_STATE_HOME/tarn/recovery/ or
// ~/.local/state/tarn/recovery/ (not beside the level: level folders may be read-only, or
// checked into version control, and must hold only the level). Each document gets one folder
//   <root>/<level folder name>-<16 hex digits: FNV-1a of the absolute level folder path>/
// (or <root>/<untitled_recovery_name>/ for a level not saved yet) holding a complete level as
// save_level writes it plus recovery.json:
//   { "format": "tarn-recovery", "version": 1, "level_folder": "/abs/path or empty" }
// A recovery copy exists only while it holds work the level on disk lacks: a successful save
// removes the document's recovery folder, and so does the document becoming clean again (undo
// back to the saved state; drop_recovery_if_clean(), which autosave() calls every time) and
// discard_recovery(). So after a normal exit no copy is left, and a copy found at start means
// an editor did not close normally (or is still running).
// A recovery counts as newer than its level when its level.json was written after the level's
// level.json (or the level is gone).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "level/atomic_file.h"
#include "level/level.h"
#include "model/level_editor.h"

namespace tarn::editor {

inline constexpr double kDefaultAutosaveIntervalS = 120.0;

// $XDG_STATE_HOME/tarn/recovery when XDG_STATE_HOME is set and absolute, else
// $HOME/.local/state/tarn/recovery; empty when neither is usable (autosave then fails with an
// Error). Environment values are passed in (nullptr = unset).
std::filesystem::path default_recovery_root(const char* xdg_state_home, const char* home);

struct SessionConfig {
  std::filesystem::path recovery_root;                     // see default_recovery_root()
  double autosave_interval_s = kDefaultAutosaveIntervalS;  // <= 0 turns autosave off
  // Recovery folder name for a level that has no folder yet. An editor that may run twice at
  // once can make it unique (e.g. "untitled-<pid>").
  std::string untitled_recovery_name = "untitled";
  // Tests only: injects faults into the document's saves (save_level's SaveOptions).
  FileFaultHook save_fault_hook;
};

struct NewLevelOptions {
  std::string name = "Untitled";
  glm::dvec2 size_m{512.0, 512.0};  // terrain extent along x and z
  glm::dvec2 height_m{0.0, 80.0};   // world height of sample value 0 and 1
};

// A new level over the heightmap image at `image` (any format OpenImageIO reads; the first
// channel is used): an all-dry mask of the same size and one surface "Water 1" at the 30th
// percentile of the terrain's sample heights (low ground, so a fill makes a lake at once).
// The heightmap is saved as terrain.png (8/16-bit sources) or terrain.exr (half/float sources),
// or under the source's extension when that is .png, .exr, .tif or .tiff. Errors name the image.
Result<Level> new_level_from_heightmap(const std::filesystem::path& image,
                                       const NewLevelOptions& options);
// The same over a heightmap already read from `image` (read_heightmap's, e.g. for the dialog's
// proposal): `image` only names the file in messages and picks the saved file's name.
Result<Level> new_level_from_heightmap(Heightmap heightmap, const std::filesystem::path& image,
                                       const NewLevelOptions& options);

struct RecoveryInfo {
  std::filesystem::path recovery_folder;  // a level folder (load_level reads it)
  std::filesystem::path level_folder;     // the level it recovers; empty for an untitled level
  bool newer_than_level = false;
  // When the copy was autosaved and when the level on disk was last saved (their level.json
  // files); none for an untitled level or one whose level.json is gone.
  std::filesystem::file_time_type copy_time{};
  std::optional<std::filesystem::file_time_type> level_time = std::nullopt;
};

// The recovery folder a document for `level_folder` (empty: untitled) writes to.
std::filesystem::path recovery_folder_for(const SessionConfig& config,
                                          const std::filesystem::path& level_folder);
// The recovery of the level in `level_folder`, if there is one newer than the level.
std::optional<RecoveryInfo> find_recovery(const SessionConfig& config,
                                          const std::filesystem::path& level_folder);
// Every recovery under the root (for a start-up "recover unsaved work?" list), sorted by
// folder name; unreadable entries are skipped.
std::vector<RecoveryInfo> list_recoveries(const SessionConfig& config);
// Deletes a recovery folder.
Status discard_recovery(const RecoveryInfo& recovery);

// What `copy` changes relative to `on_disk`, one line each, in a fixed order: the name,
// terrain (heightmap samples, size, heights), surfaces by id ("surface 2 \"Pond\": added",
// "removed", "changed: level, fog"), mask samples ("mask: 1234 samples changed"), props by
// index, schedule, water rendering and camera paths. Empty when the levels are equal. Image
// file names are not compared: saves name changed images after their content.
std::vector<std::string> describe_level_differences(const Level& on_disk, const Level& copy);
// describe_level_differences() of the level on disk and the recovery copy. An untitled
// level's copy, or one whose level is gone or does not load, gets one line saying so. Error
// when the copy itself does not load.
Result<std::vector<std::string>> recovery_differences(const RecoveryInfo& recovery);

class Document {
 public:
  // Loads a level folder (or its level.json). Clean. `now_s` starts the autosave timer.
  static Result<Document> open(const std::filesystem::path& path, SessionConfig config,
                               double now_s);
  // A level not saved anywhere yet (e.g. new_level_from_heightmap's). Dirty, no folder.
  static Document create_untitled(Level level, SessionConfig config, double now_s);
  // Loads a recovery. The document's folder is the recovered level's folder (none for an
  // untitled one) and it is dirty: saving writes the recovered level over the old one. The
  // recovery folder stays until that save (or discard_recovery()).
  static Result<Document> recover(const RecoveryInfo& recovery, SessionConfig config, double now_s);

  LevelEditor& editor() { return editor_; }
  const LevelEditor& editor() const { return editor_; }
  const Level& level() const { return editor_.level(); }

  // The level folder; empty until the first save of an untitled level.
  const std::filesystem::path& folder() const { return folder_; }
  bool has_folder() const { return !folder_.empty(); }
  // The folder's name, or "Untitled"; for the window title ("twin-lakes *").
  std::string display_name() const;
  bool dirty() const;
  // display_name() plus " *" while dirty.
  std::string title() const;
  // Problems load_level reported that did not stop loading (missing prop assets, ...).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Ends an active stroke, then saves into folder(). Error (dirty kept) when there is no folder
  // yet or save_level fails. On success: clean, and the recovery folder is removed.
  Status save();
  // As save(), into `folder` (created if missing); on success folder() becomes `folder`.
  // Props' asset files beside the old folder are copied along (their paths are relative), so
  // the level still loads with its props; a file of the same name already in `folder` with
  // other bytes is replaced and kept as `<name>.bak`, one with the same bytes left. It does not
  // ask: callers ask first when save_as_replaces_level(folder).
  Status save_as(const std::filesystem::path& folder);
  // Whether save_as(folder) would replace a level other than this document's own: `folder`
  // holds a level.json and is not folder() (compared with links resolved).
  bool save_as_replaces_level(const std::filesystem::path& folder) const;

  // Autosave: due when autosave is on, the level is dirty, it changed since the last autosave
  // and at least autosave_interval_s passed since the last autosave (or since opening).
  bool autosave_due(double now_s) const;
  // Writes the recovery if due; returns whether it wrote one. On failure the timer restarts
  // too (so a broken recovery root is retried once per interval, not every frame) and the
  // Error comes back. Never changes dirty.
  Result<bool> autosave(double now_s);
  // Writes the recovery now, whatever the timer says.
  Status write_recovery(double now_s);
  std::filesystem::path recovery_folder() const;
  // Removes this document's recovery folder (after "Don't save" on quit), and the copy it was
  // recovered from. Missing is fine.
  Status discard_recovery();
  // When the document is clean (on disk as it is now) and wrote a recovery copy, removes that
  // copy: it holds nothing the level on disk lacks. A copy this document did not write (a
  // crash's, put off with "Not now") is left alone. Returns whether it removed one.
  Result<bool> drop_recovery_if_clean();

  const SessionConfig& config() const { return config_; }
  void set_autosave_interval_s(double interval_s) { config_.autosave_interval_s = interval_s; }

 private:
  Document(Level level, std::filesystem::path folder, SessionConfig config, double now_s);
  // save_level into `folder`, with backups only on this document's first save there.
  Status save_into(const std::filesystem::path& folder);

  LevelEditor editor_;
  std::filesystem::path folder_;
  SessionConfig config_;
  std::optional<uint64_t> saved_state_id_;  // none: not on disk as it is now
  double last_autosave_s_ = 0.0;
  std::optional<uint64_t> autosaved_change_count_;
  bool wrote_recovery_ = false;           // the recovery folder holds a copy this document wrote
  std::filesystem::path recovered_from_;  // the copy recover() loaded, until saved or discarded
  // Folders (links resolved) this document has saved into: later saves there keep the .bak.
  std::set<std::filesystem::path> saved_into_;
  std::vector<std::string> warnings_;
};

}  // namespace tarn::editor
