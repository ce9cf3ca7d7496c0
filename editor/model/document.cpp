#include "model/document.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "level/atomic_file.h"
#include "level/level_images.h"
#include "level/level_io.h"

namespace fs = std::filesystem;

namespace tarn::editor {

namespace {

constexpr const char* kRecoveryFormat = "tarn-recovery";
constexpr int kRecoveryVersion = 1;
constexpr const char* kRecoveryFile = "recovery.json";

fs::path normal_absolute(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  absolute = absolute.lexically_normal();
  if (!absolute.has_filename() && absolute.has_parent_path() && absolute != absolute.root_path())
    absolute = absolute.parent_path();
  return absolute;
}

// The folder's path with symbolic links resolved (as far as it exists), so a level opened
// through a link and through its real path shares one recovery folder.
fs::path canonical_folder(const fs::path& path) {
  const fs::path absolute = normal_absolute(path);
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute : canonical;
}

uint64_t fnv1a_64(const std::string& text) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string hex16(uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

// The copy's and the level's level.json times; the recovery is newer when its level.json was
// written after the level's (or the level is gone).
void read_recovery_times(RecoveryInfo& info) {
  std::error_code ec;
  info.copy_time = fs::last_write_time(info.recovery_folder / "level.json", ec);
  if (ec) return;
  if (!info.level_folder.empty()) {
    const auto level = fs::last_write_time(info.level_folder / "level.json", ec);
    if (!ec) info.level_time = level;
  }
  info.newer_than_level = !info.level_time || info.copy_time > *info.level_time;
}

// Reads <folder>/recovery.json; none when it is missing or not a recovery file.
std::optional<RecoveryInfo> read_recovery(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_regular_file(folder / kRecoveryFile, ec) ||
      !fs::is_regular_file(folder / "level.json", ec)) {
    return std::nullopt;
  }
  auto text = read_file(folder / kRecoveryFile);
  if (!text) return std::nullopt;
  const nlohmann::json root = nlohmann::json::parse(*text, nullptr, false);
  if (!root.is_object() || !root.contains("format") || root["format"] != kRecoveryFormat ||
      !root.contains("level_folder") || !root["level_folder"].is_string()) {
    return std::nullopt;
  }
  RecoveryInfo info;
  info.recovery_folder = folder;
  info.level_folder = root["level_folder"].get<std::string>();
  read_recovery_times(info);
  return info;
}

Status remove_recovery_folder(const fs::path& folder) {
  std::error_code ec;
  if (folder.empty() || !fs::exists(folder, ec)) return Ok{};
  // Only ever delete what autosave made: a folder holding recovery.json.
  if (!fs::is_regular_file(folder / kRecoveryFile, ec))
    return Error{folder.string(), "discard recovery", "is not a recovery folder"};
  fs::remove_all(folder, ec);
  if (ec) return Error{folder.string(), "discard recovery", ec.message()};
  return Ok{};
}

std::string heightmap_name_for(const fs::path& image, SampleFormat format) {
  std::string extension = image.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png" || extension == ".exr" || extension == ".tif" || extension == ".tiff")
    return "terrain" + extension;
  return format == SampleFormat::kHalf || format == SampleFormat::kFloat ? "terrain.exr"
                                                                         : "terrain.png";
}

// "level, fog" from the fields of two surfaces with the same id that differ.
std::string changed_surface_fields(const WaterSurface& a, const WaterSurface& b) {
  std::vector<std::string> fields;
  if (a.name != b.name) fields.push_back("name");
  if (a.level_m != b.level_m) fields.push_back("level");
  if (a.fog != b.fog) fields.push_back("fog");
  if (a.sim != b.sim) fields.push_back("simulation");
  if (a.reflection != b.reflection) fields.push_back("reflection");
  std::string joined;
  for (const std::string& field : fields)
    joined += (joined.empty() ? "" : ", ") + field;
  return joined;
}

std::string quoted(const std::string& text) {
  return "\"" + text + "\"";
}

}  // namespace

fs::path default_recovery_root(const char* xdg_state_home, const char* home) {
  if (xdg_state_home && *xdg_state_home && fs::path(xdg_state_home).is_absolute())
    return fs::path(xdg_state_home) / "tarn" / "recovery";
  if (home && *home && fs::path(home).is_absolute())
    return fs::path(home) / ".local" / "state" / "tarn" / "recovery";
  return {};
}

Result<Level> new_level_from_heightmap(const fs::path& image, const NewLevelOptions& options) {
  auto heightmap = read_heightmap(image, image.string());
  if (!heightmap) return heightmap.error();
  return new_level_from_heightmap(std::move(*heightmap), image, options);
}

Result<Level> new_level_from_heightmap(Heightmap heightmap, const fs::path& image,
                                       const NewLevelOptions& options) {
  const std::string shown = image.string();
  Level level;
  level.name = options.name;
  level.terrain.size_m = options.size_m;
  level.terrain.height_m = options.height_m;
  level.terrain.heightmap_file = heightmap_name_for(image, heightmap.format);
  level.terrain.heightmap = std::move(heightmap);
  WaterMask& mask = level.water.mask;
  mask.width = level.terrain.heightmap.width;
  mask.height = level.terrain.heightmap.height;
  mask.ids.assign(static_cast<size_t>(mask.width) * mask.height, 0);
  if (Status valid = validate_level(level, shown); !valid) return valid.error();

  std::vector<float> values = level.terrain.heightmap.values;
  const size_t k = values.size() * 3 / 10;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  WaterSurface surface;
  surface.id = 1;
  surface.name = "Water 1";
  surface.level_m = options.height_m.x + (options.height_m.y - options.height_m.x) * values[k];
  level.water.surfaces.push_back(surface);
  return level;
}

fs::path recovery_folder_for(const SessionConfig& config, const fs::path& level_folder) {
  if (config.recovery_root.empty()) return {};
  if (level_folder.empty()) return config.recovery_root / config.untitled_recovery_name;
  const fs::path absolute = canonical_folder(level_folder);
  return config.recovery_root /
         (absolute.filename().string() + "-" + hex16(fnv1a_64(absolute.string())));
}

std::optional<RecoveryInfo> find_recovery(const SessionConfig& config,
                                          const fs::path& level_folder) {
  const fs::path folder = recovery_folder_for(config, level_folder);
  if (folder.empty()) return std::nullopt;
  std::optional<RecoveryInfo> info = read_recovery(folder);
  if (!info || !info->newer_than_level) return std::nullopt;
  return info;
}

std::vector<RecoveryInfo> list_recoveries(const SessionConfig& config) {
  std::vector<RecoveryInfo> found;
  std::error_code ec;
  if (config.recovery_root.empty() || !fs::is_directory(config.recovery_root, ec)) return found;
  for (fs::directory_iterator it(config.recovery_root, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (!it->is_directory(ec)) continue;
    if (std::optional<RecoveryInfo> info = read_recovery(it->path())) found.push_back(*info);
  }
  std::sort(found.begin(), found.end(), [](const RecoveryInfo& a, const RecoveryInfo& b) {
    return a.recovery_folder.filename() < b.recovery_folder.filename();
  });
  return found;
}

Status discard_recovery(const RecoveryInfo& recovery) {
  return remove_recovery_folder(recovery.recovery_folder);
}

std::vector<std::string> describe_level_differences(const Level& on_disk, const Level& copy) {
  std::vector<std::string> lines;
  if (on_disk.name != copy.name)
    lines.push_back("name: " + quoted(on_disk.name) + " on disk, " + quoted(copy.name) +
                    " in the copy");
  const Terrain& ta = on_disk.terrain;
  const Terrain& tb = copy.terrain;
  // Image file names are not compared: a save names changed images after their content.
  if (ta.heightmap != tb.heightmap) lines.push_back("terrain: heightmap changed");
  if (ta.size_m != tb.size_m || ta.height_m != tb.height_m)
    lines.push_back("terrain: size or heights changed");

  for (const WaterSurface& surface : copy.water.surfaces) {
    const WaterSurface* before = on_disk.water.find(surface.id);
    const std::string label = "surface " + std::to_string(surface.id) + " " + quoted(surface.name);
    if (!before) {
      lines.push_back(label + ": added");
    } else if (*before != surface) {
      lines.push_back(label + ": changed: " + changed_surface_fields(*before, surface));
    }
  }
  for (const WaterSurface& surface : on_disk.water.surfaces) {
    if (!copy.water.find(surface.id))
      lines.push_back("surface " + std::to_string(surface.id) + " " + quoted(surface.name) +
                      ": removed (it is on disk, not in the copy)");
  }

  const WaterMask& ma = on_disk.water.mask;
  const WaterMask& mb = copy.water.mask;
  if (ma.width != mb.width || ma.height != mb.height || ma.ids.size() != mb.ids.size()) {
    lines.push_back("mask: size differs");
  } else {
    size_t changed = 0;
    for (size_t k = 0; k < ma.ids.size(); ++k)
      changed += ma.ids[k] != mb.ids[k] ? 1 : 0;
    if (changed > 0) lines.push_back("mask: " + std::to_string(changed) + " samples changed");
  }

  // Props have no ids: they are compared by their place in the list.
  const size_t common = std::min(on_disk.props.size(), copy.props.size());
  for (size_t k = 0; k < std::max(on_disk.props.size(), copy.props.size()); ++k) {
    const Prop& prop = k < copy.props.size() ? copy.props[k] : on_disk.props[k];
    const std::string label = "prop " + std::to_string(k) + " (" + prop.asset + ")";
    if (k >= common) {
      lines.push_back(label + (k < copy.props.size() ? ": added" : ": removed"));
    } else if (on_disk.props[k] != copy.props[k]) {
      lines.push_back(label + ": changed");
    }
  }
  if (on_disk.schedule != copy.schedule) lines.push_back("reflection schedule changed");
  if (on_disk.render != copy.render) lines.push_back("water rendering settings changed");
  if (on_disk.cameras != copy.cameras) lines.push_back("camera paths changed");
  return lines;
}

Result<std::vector<std::string>> recovery_differences(const RecoveryInfo& recovery) {
  auto copy = load_level(recovery.recovery_folder);
  if (!copy) return copy.error();
  if (recovery.level_folder.empty())
    return std::vector<std::string>{"an untitled level: not saved anywhere yet"};
  std::error_code ec;
  if (!fs::exists(level_json_path(recovery.level_folder), ec))
    return std::vector<std::string>{"the level is no longer on disk"};
  auto on_disk = load_level(recovery.level_folder);
  if (!on_disk)
    return std::vector<std::string>{"the level on disk does not load: " +
                                    on_disk.error().message()};
  return describe_level_differences(on_disk->level, copy->level);
}

// --- Document ---

Document::Document(Level level, fs::path folder, SessionConfig config, double now_s)
    : editor_(std::move(level)),
      folder_(std::move(folder)),
      config_(std::move(config)),
      last_autosave_s_(now_s) {}

Result<Document> Document::open(const fs::path& path, SessionConfig config, double now_s) {
  auto loaded = load_level(path);
  if (!loaded) return loaded.error();
  Document document(std::move(loaded->level), loaded->folder, std::move(config), now_s);
  document.saved_state_id_ = document.editor_.state_id();
  document.warnings_ = std::move(loaded->warnings);
  return document;
}

Document Document::create_untitled(Level level, SessionConfig config, double now_s) {
  return Document(std::move(level), fs::path(), std::move(config), now_s);
}

Result<Document> Document::recover(const RecoveryInfo& recovery, SessionConfig config,
                                   double now_s) {
  auto loaded = load_level(recovery.recovery_folder);
  if (!loaded) return loaded.error();
  // Prop assets are looked up beside the level, not beside its recovery, so load_level's
  // warnings about them do not apply.
  Document document(std::move(loaded->level), recovery.level_folder, std::move(config), now_s);
  // An untitled level's copy lies under another editor's name ("untitled-<pid>"): it goes
  // when this document is saved or discarded, like the document's own.
  document.recovered_from_ = recovery.recovery_folder;
  return document;
}

std::string Document::display_name() const {
  if (!has_folder()) return "Untitled";
  const fs::path absolute = normal_absolute(folder_);
  return absolute.filename().string();
}

bool Document::dirty() const {
  if (editor_.stroke_has_changes()) return true;
  return !saved_state_id_ || *saved_state_id_ != editor_.state_id();
}

std::string Document::title() const {
  return display_name() + (dirty() ? " *" : "");
}

Status Document::save() {
  if (!has_folder())
    return Error{"", "save", "the level has no folder yet: use Save As to choose one"};
  editor_.end_stroke();
  if (Status s = save_into(folder_); !s) return s;
  saved_state_id_ = editor_.state_id();
  editor_.break_coalescing();
  // The level on disk is now the newest state; an older recovery would only confuse. A
  // failure to remove it is harmless: it is older than the level, so it is offered only with
  // that said.
  (void)discard_recovery();
  return Ok{};
}

Status Document::save_into(const fs::path& folder) {
  const fs::path key = canonical_folder(folder);
  const bool first_save_here = !saved_into_.contains(key);
  SaveOptions options;
  options.backups =
      first_save_here ? FileTransaction::Backups::kKeep : FileTransaction::Backups::kNone;
  options.fault_hook = config_.save_fault_hook;
  if (Status s = save_level(editor_.level(), folder, options); !s) return s;
  saved_into_.insert(key);
  return Ok{};
}

bool Document::save_as_replaces_level(const fs::path& folder) const {
  if (folder.empty()) return false;
  if (has_folder() && canonical_folder(folder) == canonical_folder(folder_)) return false;
  std::error_code ec;
  return fs::exists(folder / "level.json", ec);
}

Status Document::save_as(const fs::path& folder) {
  if (folder.empty()) return Error{"", "save as", "no folder given"};
  editor_.end_stroke();
  std::error_code ec;
  // Props name their assets relative to the level folder: bring the files along first, so the
  // saved level loads with its props. A file of the same name already there (the props of a
  // level this Save As replaces) is replaced when its bytes differ, else the saved level
  // would show that other asset; like the level's own files it is kept as `<name>.bak`.
  if (has_folder() && normal_absolute(folder) != normal_absolute(folder_)) {
    for (const Prop& prop : editor_.level().props) {
      const fs::path from = folder_ / prop.asset;
      const fs::path to = folder / prop.asset;
      if (!fs::is_regular_file(from, ec)) continue;
      auto bytes = read_file(from);
      if (!bytes) return bytes.error();
      if (fs::exists(to, ec)) {
        if (auto there = read_file(to); there && *there == *bytes) continue;
      }
      fs::create_directories(to.parent_path(), ec);
      if (ec) return Error{to.parent_path().string(), "create folder", ec.message()};
      FileTransaction copy(to.parent_path(), FileTransaction::Backups::kKeep);
      if (Status staged = copy.stage_bytes(to.filename().string(), *bytes); !staged) return staged;
      if (Status committed = copy.commit(); !committed) return committed;
    }
  }
  if (Status s = save_into(folder); !s) return s;
  (void)discard_recovery();  // the one under the old folder's name
  folder_ = folder;
  saved_state_id_ = editor_.state_id();
  editor_.break_coalescing();
  (void)discard_recovery();
  return Ok{};
}

bool Document::autosave_due(double now_s) const {
  if (!(config_.autosave_interval_s > 0.0) || !dirty()) return false;
  if (autosaved_change_count_ && *autosaved_change_count_ == editor_.change_count()) return false;
  return now_s - last_autosave_s_ >= config_.autosave_interval_s;
}

Result<bool> Document::autosave(double now_s) {
  if (auto dropped = drop_recovery_if_clean(); !dropped) return dropped.error();
  if (!autosave_due(now_s)) return false;
  if (Status s = write_recovery(now_s); !s) {
    last_autosave_s_ = now_s;  // retry after another interval, not every frame
    return s.error();
  }
  return true;
}

fs::path Document::recovery_folder() const {
  return recovery_folder_for(config_, folder_);
}

Status Document::write_recovery(double now_s) {
  const fs::path folder = recovery_folder();
  if (folder.empty())
    return Error{"", "autosave", "no recovery folder (neither XDG_STATE_HOME nor HOME is set)"};
  // An active stroke is saved as far as it got; it stays active. A recovery needs no .bak.
  if (Status s = save_level(editor_.level(), folder, FileTransaction::Backups::kNone); !s) return s;
  nlohmann::ordered_json root;
  root["format"] = kRecoveryFormat;
  root["version"] = kRecoveryVersion;
  root["level_folder"] = has_folder() ? normal_absolute(folder_).string() : std::string();
  FileTransaction transaction(folder, FileTransaction::Backups::kNone);
  if (Status s = transaction.stage_bytes(kRecoveryFile, root.dump(2) + "\n"); !s) return s;
  if (Status s = transaction.commit(); !s) return s;
  last_autosave_s_ = now_s;
  autosaved_change_count_ = editor_.change_count();
  wrote_recovery_ = true;
  return Ok{};
}

Status Document::discard_recovery() {
  if (Status s = remove_recovery_folder(recovery_folder()); !s) return s;
  wrote_recovery_ = false;
  if (Status s = remove_recovery_folder(recovered_from_); !s) return s;
  recovered_from_.clear();
  return Ok{};
}

Result<bool> Document::drop_recovery_if_clean() {
  if (!wrote_recovery_ || dirty()) return false;
  wrote_recovery_ = false;  // a copy that cannot be removed is tried once, not every frame
  if (Status s = remove_recovery_folder(recovery_folder()); !s) return s.error();
  // The next change is autosaved after a whole interval, as after a save.
  autosaved_change_count_.reset();
  return true;
}

}  // namespace tarn::editor
