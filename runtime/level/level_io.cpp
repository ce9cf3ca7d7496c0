#include "level/level_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include <signal.h>
#include <unistd.h>

#include <OpenImageIO/hash.h>
#include <nlohmann/json.hpp>

#include "level/atomic_file.h"
#include "level/level_images.h"
#include "level/level_schema.h"
#include "level/water_bounds.h"

namespace tarn {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr const char* kFormatName = "tarn-level";

// Parsing throws this internally and load_level turns it into an Error; nothing escapes.
struct ParseFailure {
  Error error;
};

std::string join(const std::string& place, const std::string& key) {
  return schema::field_place(place, key);
}
std::string index(const std::string& place, size_t i) {
  return place + "[" + std::to_string(i) + "]";
}

const char* json_type_name(const json& j) {
  if (j.is_number_integer()) return "an integer";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_array()) return "an array";
  if (j.is_object()) return "an object";
  return "null";
}

// Type-checked access to one JSON object; every key read is remembered so that finish()
// can refuse keys nobody asked for (a typo must not be silently dropped on the next save).
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string place, const std::string& file)
      : j_(j), place_(std::move(place)), file_(file) {
    if (!j_.is_object()) fail(place_, std::string("must be an object, is ") + json_type_name(j_));
  }

  [[noreturn]] void fail(const std::string& place, const std::string& reason) const {
    throw ParseFailure{Error{file_, place.empty() ? "(top level)" : place, reason}};
  }

  bool has(const std::string& key) {
    used_.insert(key);
    return j_.contains(key);
  }
  std::string place(const std::string& key) const { return join(place_, key); }

  const json& required(const std::string& key) {
    if (!has(key)) fail(place(key), "is missing");
    return j_.at(key);
  }

  double number(const json& v, const std::string& at) const {
    if (!v.is_number()) fail(at, std::string("must be a number, is ") + json_type_name(v));
    return v.get<double>();
  }
  double number(const std::string& key) { return number(required(key), place(key)); }
  void number(const std::string& key, double& out) {
    if (has(key)) out = number(j_.at(key), place(key));
  }

  int integer(const json& v, const std::string& at) const {
    const double d = number(v, at);
    if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 2e9) {
      fail(at, "must be an integer");
    }
    return static_cast<int>(d);
  }
  int integer(const std::string& key) { return integer(required(key), place(key)); }
  void integer(const std::string& key, int& out) {
    if (has(key)) out = integer(j_.at(key), place(key));
  }

  std::string string(const std::string& key) {
    const json& v = required(key);
    if (!v.is_string()) fail(place(key), std::string("must be a string, is ") + json_type_name(v));
    return v.get<std::string>();
  }
  void boolean(const std::string& key, bool& out) {
    if (!has(key)) return;
    const json& v = j_.at(key);
    if (!v.is_boolean())
      fail(place(key), std::string("must be true or false, is ") + json_type_name(v));
    out = v.get<bool>();
  }

  template <int N>
  glm::vec<N, double> vector(const std::string& key) {
    const json& v = required(key);
    return vector<N>(v, place(key));
  }
  template <int N>
  void vector(const std::string& key, glm::vec<N, double>& out) {
    if (has(key)) out = vector<N>(j_.at(key), place(key));
  }
  template <int N>
  glm::vec<N, double> vector(const json& v, const std::string& at) const {
    if (!v.is_array() || v.size() != N)
      fail(at, "must be an array of " + std::to_string(N) + " numbers");
    glm::vec<N, double> out;
    for (int i = 0; i < N; ++i)
      out[i] = number(v[static_cast<size_t>(i)], index(at, static_cast<size_t>(i)));
    return out;
  }

  template <typename Enum, size_t K>
  void enumeration(const std::string& key, Enum& out, const std::array<Enum, K>& values) {
    if (!has(key)) return;
    const json& v = j_.at(key);
    std::string allowed;
    for (Enum e : values) {
      if (v.is_string() && v.get<std::string>() == to_string(e)) {
        out = e;
        return;
      }
      allowed += (allowed.empty() ? "" : ", ") + std::string(to_string(e));
    }
    fail(place(key), "must be one of " + allowed);
  }

  void finish() const {
    for (const auto& [key, value] : j_.items()) {
      if (!used_.count(key)) fail(join(place_, key), "is not a known field");
    }
  }

 private:
  const json& j_;
  std::string place_;
  const std::string& file_;
  std::set<std::string> used_;
};

const json& array_field(ObjectReader& r, const std::string& key) {
  const json& v = r.required(key);
  if (!v.is_array()) r.fail(r.place(key), std::string("must be an array, is ") + json_type_name(v));
  return v;
}

WaterSurface parse_surface(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  WaterSurface s;
  s.id = r.integer("id");
  s.name = r.string("name");
  s.level_m = r.number("level_m");
  if (r.has("fog")) {
    ObjectReader f(r.required("fog"), r.place("fog"), file);
    f.vector<3>("color", s.fog.color);
    f.number("density", s.fog.density);
    f.finish();
  }
  if (r.has("sim")) {
    ObjectReader m(r.required("sim"), r.place("sim"), file);
    m.enumeration("model", s.sim.model, std::array{SimModel::kWave, SimModel::kColumns});
    m.number("cell_m", s.sim.cell_m);
    m.number("wave_speed", s.sim.wave_speed);
    m.number("damping", s.sim.damping);
    m.finish();
  }
  if (r.has("reflection")) {
    ObjectReader m(r.required("reflection"), r.place("reflection"), file);
    m.number("scale", s.reflection.scale);
    m.number("importance", s.reflection.importance);
    m.finish();
  }
  r.finish();
  return s;
}

Prop parse_prop(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  Prop p;
  p.asset = r.string("asset");
  p.position_m = r.vector<3>("position");
  r.number("yaw_deg", p.yaw_deg);
  r.number("scale", p.scale);
  r.boolean("floating", p.floating);
  r.boolean("obstacle", p.obstacle);
  r.number("density", p.density_kg_m3);
  if (r.has("path")) {
    ObjectReader path(r.required("path"), r.place("path"), file);
    const json& keys = array_field(path, "keys");
    for (size_t i = 0; i < keys.size(); ++i) {
      ObjectReader k(keys[i], index(path.place("keys"), i), file);
      PropPathKey key;
      key.t_s = k.number("t");
      key.position_m = k.vector<3>("pos");
      k.finish();
      p.path.keys.push_back(key);
    }
    path.boolean("loop", p.path.loop);
    path.finish();
  }
  r.finish();
  return p;
}

ScheduleSettings parse_schedule(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  ScheduleSettings s;
  r.enumeration("policy", s.policy, kSchedulePolicies);
  r.integer("captures_per_frame", s.captures_per_frame);
  r.number("budget_ms", s.budget_ms);
  if (r.has("weights")) {
    ObjectReader w(r.required("weights"), r.place("weights"), file);
    w.number("distance", s.weights.distance);
    w.number("angle", s.weights.angle);
    w.number("area", s.weights.area);
    w.number("staleness", s.weights.staleness);
    w.finish();
  }
  r.boolean("interpolate", s.interpolate);
  r.number("share_px", s.share_px);
  r.finish();
  return s;
}

RenderSettings parse_render(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  RenderSettings s;
  if (r.has("effects")) {
    ObjectReader e(r.required("effects"), r.place("effects"), file);
    for (const WaterEffectFlag& effect : kWaterEffectFlags)
      e.boolean(effect.name, s.effects.*effect.flag);
    e.finish();
  }
  r.number("fresnel_exponent", s.fresnel_exponent);
  r.number("distortion", s.distortion);
  if (r.has("terrain_material")) {
    ObjectReader m(r.required("terrain_material"), r.place("terrain_material"), file);
    TerrainMaterial& t = s.terrain_material;
    m.vector<3>("grass_color", t.grass_color);
    m.vector<3>("dry_color", t.dry_color);
    m.vector<3>("rock_color", t.rock_color);
    m.vector<3>("shore_color", t.shore_color);
    m.number("rock_slope_deg", t.rock_slope_deg);
    m.number("shore_band_m", t.shore_band_m);
    m.number("wet_band_m", t.wet_band_m);
    m.vector<2>("detail_scales_m", t.detail_scales_m);
    m.finish();
  }
  r.number("tone_balance_strength", s.tone_balance_strength);
  r.number("foam_decay_per_s", s.foam_decay_per_s);
  r.number("caustics_depth_m", s.caustics_depth_m);
  r.finish();
  return s;
}

SimulationSettings parse_simulation(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  SimulationSettings s;
  r.number("wake_distance_m", s.wake_distance_m);
  r.integer("max_cells_per_step", s.max_cells_per_step);
  r.finish();
  return s;
}

CameraPath parse_camera(const json& j, const std::string& at, const std::string& file) {
  ObjectReader r(j, at, file);
  CameraPath path;
  const json& keys = array_field(r, "keys");
  for (size_t i = 0; i < keys.size(); ++i) {
    ObjectReader k(keys[i], index(r.place("keys"), i), file);
    CameraKey key;
    key.t_s = k.number("t");
    key.position_m = k.vector<3>("pos");
    key.look_at_m = k.vector<3>("look_at");
    k.finish();
    path.keys.push_back(key);
  }
  r.number("fov_deg", path.fov_deg);
  r.boolean("loop", path.loop);
  r.finish();
  return path;
}

// Reads `key` only from files of `needed` or a later version: a version-1 file that names a
// version-2 field is refused, not read as a version-2 level that says 1.
bool has_since(ObjectReader& r, const std::string& key, int needed, int file_version) {
  if (!r.has(key)) return false;
  if (file_version < needed) {
    r.fail(r.place(key),
           "is a version " + std::to_string(needed) +
               " field, but this file says \"version\": " + std::to_string(file_version));
  }
  return true;
}

// Structure and types only; value ranges are validate_level's job. `has_flow`: whether the
// level names a flow map (read from its file later).
Level parse_level(const json& root, const std::string& file, bool& has_flow) {
  ObjectReader r(root, "", file);
  const std::string format = r.string("format");
  if (format != kFormatName) {
    r.fail("format", "must be \"tarn-level\", is " + schema::json_literal(format));
  }
  const int version = r.integer("version");
  if (version > kLevelFormatVersion) {
    r.fail("version", "version " + std::to_string(version) +
                          " is newer than this program reads (up to " +
                          std::to_string(kLevelFormatVersion) + "); update tarn");
  }
  if (version < 1) r.fail("version", "must be at least 1");

  Level level;
  level.name = r.string("name");
  {
    ObjectReader t(r.required("terrain"), "terrain", file);
    level.terrain.heightmap_file = t.string("heightmap");
    level.terrain.size_m = t.vector<2>("size_m");
    level.terrain.height_m = t.vector<2>("height_m");
    t.finish();
  }
  {
    ObjectReader w(r.required("water"), "water", file);
    level.water.mask_file = w.string("mask");
    has_flow = has_since(w, "flow", 2, version);
    if (has_flow) level.water.flow_file = w.string("flow");
    const json& surfaces = array_field(w, "surfaces");
    for (size_t i = 0; i < surfaces.size(); ++i) {
      level.water.surfaces.push_back(parse_surface(surfaces[i], index("water.surfaces", i), file));
    }
    w.finish();
  }
  if (r.has("props")) {
    const json& props = array_field(r, "props");
    for (size_t i = 0; i < props.size(); ++i) {
      level.props.push_back(parse_prop(props[i], index("props", i), file));
    }
  }
  if (r.has("schedule")) level.schedule = parse_schedule(r.required("schedule"), "schedule", file);
  if (r.has("render")) level.render = parse_render(r.required("render"), "render", file);
  if (r.has("simulation"))
    level.simulation = parse_simulation(r.required("simulation"), "simulation", file);
  if (r.has("cameras")) {
    const json& cameras = r.required("cameras");
    if (!cameras.is_object()) r.fail("cameras", "must be an object of named camera paths");
    for (const auto& [name, value] : cameras.items()) {
      level.cameras[name] = parse_camera(value, join("cameras", name), file);
    }
  }
  r.finish();
  return level;
}

// nlohmann ends a syntax error with "; last read: '<the token so far>'", which for an
// unterminated string is the rest of the file: a megabyte of input on one error line. Keeps
// the first kMaxLastReadChars bytes of it (never half a UTF-8 character) and says how much
// was cut.
constexpr size_t kMaxLastReadChars = 60;
std::string cut_last_read_excerpt(const std::string& reason) {
  const std::string marker = "last read: '";
  const size_t open = reason.find(marker);
  if (open == std::string::npos) return reason;
  const size_t from = open + marker.size();
  const size_t close = reason.rfind('\'');
  const size_t length =
      close != std::string::npos && close >= from ? close - from : reason.size() - from;
  if (length <= kMaxLastReadChars) return reason;
  size_t keep = kMaxLastReadChars;
  while (keep > 0 && (static_cast<unsigned char>(reason[from + keep]) & 0xC0) == 0x80)
    --keep;  // back to the start of a UTF-8 sequence
  return reason.substr(0, from + keep) + "...' (" + std::to_string(length - keep) +
         " more bytes not shown)";
}

std::string parse_error_place(const std::string& what, std::string& reason) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax ..."
  const std::string marker = "parse error at ";
  const size_t at = what.find(marker);
  if (at == std::string::npos) {
    reason = cut_last_read_excerpt(what);
    return "JSON";
  }
  const std::string rest = what.substr(at + marker.size());
  const size_t colon = rest.find(": ");
  if (colon == std::string::npos) {
    reason = cut_last_read_excerpt(rest);
    return "JSON";
  }
  reason = cut_last_read_excerpt(rest.substr(colon + 2));
  return rest.substr(0, colon);
}

constexpr const char* kSymlinkRefused =
    "is a symbolic link; only files inside the level folder are read";

// "line L, column C" of byte `offset`, as nlohmann places its parse errors.
std::string line_column(const std::string& text, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t k = 0; k < offset && k < text.size(); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Far more than a level needs (level.json nests 6 deep), few enough that a hostile file costs
// nothing to refuse.
constexpr size_t kMaxLevelJsonDepth = 64;

// nlohmann keeps the last of two equal keys in an object; a level file that says
// "version" twice must not be read as whichever came last. This parser callback tracks the
// place of every open object and array and refuses a key its object already has.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    using Event = json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        // A level nests 6 deep; 30,000 nested arrays took 37 s here (each keeps its place, so
        // the places grew with the square of the depth), found by fuzzing.
        if (containers_->size() >= kMaxLevelJsonDepth) {
          throw ParseFailure{Error{file_, "JSON",
                                   "JSON nests deeper than " + std::to_string(kMaxLevelJsonDepth) +
                                       " arrays and objects"}};
        }
        containers_->push_back({child_place(), event == Event::array_start, 0, {}});
        break;
      case Event::object_end:
      case Event::array_end:
        containers_->pop_back();
        break;
      case Event::key: {
        Container& object = containers_->back();
        const std::string key = parsed.get<std::string>();
        if (!object.keys.insert(key).second) {
          throw ParseFailure{Error{file_, join(object.place, key),
                                   "is given twice; a key may appear only once in an object"}};
        }
        last_key_ = key;
        break;
      }
      case Event::value:
        if (!containers_->empty() && containers_->back().is_array) ++containers_->back().count;
        break;
    }
    return true;
  }

 private:
  struct Container {
    std::string place;
    bool is_array = false;
    size_t count = 0;  // elements so far, for arrays
    std::set<std::string> keys;
  };

  // The place of the value that starts now, from its parent.
  std::string child_place() {
    if (containers_->empty()) return "";
    Container& parent = containers_->back();
    if (!parent.is_array) return join(parent.place, last_key_);
    return index(parent.place, parent.count++);
  }

  const std::string& file_;
  // Shared: nlohmann copies the callback.
  std::shared_ptr<std::vector<Container>> containers_ = std::make_shared<std::vector<Container>>();
  std::string last_key_;
};

// Refuses a path inside the level that is, or passes through, a symbolic link or leaves the
// folder once resolved: nothing outside the level folder is read. (Plain "not found" and
// "not a regular file" are the readers' messages.)
Status check_inside(const fs::path& folder, const std::string& relative) {
  std::error_code ec;
  fs::path at = folder;
  for (const fs::path& part : fs::path(relative)) {
    at /= part;
    const fs::file_status status = fs::symlink_status(at, ec);
    if (ec || status.type() == fs::file_type::not_found) return Ok{};
    if (status.type() == fs::file_type::symlink) return Error{at.string(), "file", kSymlinkRefused};
  }
  const fs::path root = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
  const fs::path resolved = fs::weakly_canonical(at, ec);
  const auto [root_end, _] =
      std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
  if (ec || root_end != root.end())
    return Error{at.string(), "file", "lies outside the level folder"};
  return Ok{};
}

ordered_json vec_json(const auto& v) {
  ordered_json out = ordered_json::array();
  for (int i = 0; i < v.length(); ++i)
    out.push_back(v[i]);
  return out;
}

// A number as itself, a vector as vec_json does.
ordered_json vec_json_or_number(double v) {
  return v;
}
ordered_json vec_json_or_number(const auto& v) {
  return vec_json(v);
}

}  // namespace

fs::path level_json_path(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec) || path.extension() != ".json") return path / "level.json";
  return path;
}

Status validate_level(const Level& level, const std::string& file) {
  if (Status fields = schema::validate_fields(level, file); !fields) return fields;
  if (Status images = schema::validate_images(level, fs::path(file).parent_path().string());
      !images) {
    return images;
  }
  return schema::validate_simulation_budget(level.terrain, level.water.surfaces,
                                            painted_bounds(level.water), file);
}

Result<LoadedLevel> load_level(const fs::path& path) {
  const fs::path json_path = level_json_path(path);
  const std::string file = json_path.string();
  std::error_code ec;
  if (!fs::exists(json_path, ec)) {
    return Error{file, "file",
                 fs::exists(json_path.parent_path(), ec) || json_path.parent_path().empty()
                     ? "not found"
                     : "not found (no such folder)"};
  }
  if (fs::is_symlink(json_path, ec)) return Error{file, "file", kSymlinkRefused};
  if (!fs::is_regular_file(json_path, ec)) return Error{file, "file", "is not a regular file"};
  auto text = read_file(json_path);
  if (!text) return text.error();
  if (text->empty()) return Error{file, "file", "is empty"};
  // nlohmann's lexer ends the input at a NUL byte, so text after one would be dropped unseen.
  if (const size_t nul = text->find('\0'); nul != std::string::npos) {
    return Error{file, line_column(*text, nul), "a NUL byte; JSON text cannot contain one"};
  }

  LoadedLevel loaded;
  loaded.folder = json_path.parent_path();
  bool has_flow = false;
  try {
    json root;
    try {
      root = json::parse(*text, DuplicateKeyCheck(file));
    } catch (const json::parse_error& e) {
      std::string reason;
      const std::string place = parse_error_place(e.what(), reason);
      return Error{file, place, "invalid JSON: " + reason};
    } catch (const json::exception& e) {
      // e.g. "number overflow parsing '1e999'": the only way an infinity could get in.
      std::string what = e.what();
      if (const size_t end = what.find("] "); end != std::string::npos) what = what.substr(end + 2);
      return Error{file, "JSON", "invalid JSON: " + what};
    }
    loaded.level = parse_level(root, file, has_flow);
  } catch (const ParseFailure& failure) {
    return failure.error;
  }
  if (Status fields = schema::validate_fields(loaded.level, file); !fields) return fields.error();

  const std::string folder_shown = loaded.folder.string();
  const fs::path height_path = loaded.folder / loaded.level.terrain.heightmap_file;
  if (Status inside = check_inside(loaded.folder, loaded.level.terrain.heightmap_file); !inside)
    return inside.error();
  auto heightmap = read_heightmap(height_path, height_path.string());
  if (!heightmap) return heightmap.error();
  loaded.level.terrain.heightmap = std::move(*heightmap);

  const fs::path mask_path = loaded.folder / loaded.level.water.mask_file;
  if (Status inside = check_inside(loaded.folder, loaded.level.water.mask_file); !inside)
    return inside.error();
  auto mask = read_water_mask(mask_path, mask_path.string());
  if (!mask) return mask.error();
  loaded.level.water.mask = std::move(*mask);

  if (has_flow) {
    if (Status name = schema::validate_flow_file(loaded.level, file); !name) return name.error();
    const fs::path flow_path = loaded.folder / loaded.level.water.flow_file;
    if (Status inside = check_inside(loaded.folder, loaded.level.water.flow_file); !inside)
      return inside.error();
    auto flow = read_flow_map(flow_path, flow_path.string());
    if (!flow) return flow.error();
    loaded.level.water.flow = std::move(*flow);
  }

  if (Status images = schema::validate_images(loaded.level, folder_shown); !images)
    return images.error();
  const Level& level = loaded.level;
  if (Status budget = schema::validate_simulation_budget(level.terrain, level.water.surfaces,
                                                         painted_bounds(level.water), file);
      !budget) {
    return budget.error();
  }

  for (size_t i = 0; i < loaded.level.props.size(); ++i) {
    const fs::path asset = loaded.folder / loaded.level.props[i].asset;
    // A link could point anywhere: refused like a link for an image, not followed.
    if (Status inside = check_inside(loaded.folder, loaded.level.props[i].asset); !inside)
      return Error{inside.error().file, "props[" + std::to_string(i) + "].asset",
                   inside.error().reason};
    if (!fs::is_regular_file(asset, ec)) {
      loaded.warnings.push_back(asset.string() + ": props[" + std::to_string(i) +
                                "]: asset not found; the prop is left out");
    }
  }
  return loaded;
}

namespace {

// "-" and 16 hex digits of XXH64: the end of a content file name's stem.
constexpr size_t kHashSuffixSize = 17;

bool has_hash_suffix(const std::string& stem) {
  return stem.size() > kHashSuffixSize && stem[stem.size() - kHashSuffixSize] == '-' &&
         std::all_of(stem.end() - (kHashSuffixSize - 1), stem.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) || (c >= 'a' && c <= 'f');
         });
}

// An earlier save's hash is replaced, not appended to: "water-<old>" -> "water".
std::string without_hash_suffix(const std::string& stem) {
  return has_hash_suffix(stem) ? stem.substr(0, stem.size() - kHashSuffixSize) : stem;
}

// level_to_json_text with the image names a save chose.
std::string level_json_text(const Level& level, const std::string& heightmap_file,
                            const std::string& mask_file, const std::string& flow_file) {
  ordered_json root;
  root["format"] = kFormatName;
  // The oldest version that holds the level, so a level that uses nothing new keeps its bytes.
  const int version = required_format_version(level);
  root["version"] = version;
  root["name"] = level.name;
  const Terrain& t = level.terrain;
  root["terrain"] = {{"heightmap", heightmap_file},
                     {"size_m", vec_json(t.size_m)},
                     {"height_m", vec_json(t.height_m)}};
  ordered_json surfaces = ordered_json::array();
  for (const WaterSurface& s : level.water.surfaces) {
    surfaces.push_back(
        {{"id", s.id},
         {"name", s.name},
         {"level_m", s.level_m},
         {"fog", {{"color", vec_json(s.fog.color)}, {"density", s.fog.density}}},
         {"sim",
          {{"model", to_string(s.sim.model)},
           {"cell_m", s.sim.cell_m},
           {"wave_speed", s.sim.wave_speed},
           {"damping", s.sim.damping}}},
         {"reflection", {{"scale", s.reflection.scale}, {"importance", s.reflection.importance}}}});
  }
  root["water"] = {{"mask", mask_file}};
  if (!level.water.flow.empty()) root["water"]["flow"] = flow_file;
  root["water"]["surfaces"] = surfaces;
  ordered_json props = ordered_json::array();
  for (const Prop& p : level.props) {
    props.push_back({{"asset", p.asset},
                     {"position", vec_json(p.position_m)},
                     {"yaw_deg", p.yaw_deg},
                     {"scale", p.scale},
                     {"floating", p.floating},
                     {"obstacle", p.obstacle}});
    // Written only when set, so levels without them keep their bytes.
    if (p.density_kg_m3 != Prop{}.density_kg_m3) props.back()["density"] = p.density_kg_m3;
    if (!p.path.keys.empty()) {
      ordered_json keys = ordered_json::array();
      for (const PropPathKey& k : p.path.keys) {
        keys.push_back({{"t", k.t_s}, {"pos", vec_json(k.position_m)}});
      }
      props.back()["path"] = {{"loop", p.path.loop}, {"keys", keys}};
    }
  }
  root["props"] = props;
  const ScheduleSettings& s = level.schedule;
  root["schedule"] = {{"policy", to_string(s.policy)},
                      {"captures_per_frame", s.captures_per_frame},
                      {"budget_ms", s.budget_ms},
                      {"weights",
                       {{"distance", s.weights.distance},
                        {"angle", s.weights.angle},
                        {"area", s.weights.area},
                        {"staleness", s.weights.staleness}}},
                      {"interpolate", s.interpolate}};
  // Written only when set, so levels that keep the default keep their bytes.
  if (s.share_px != ScheduleSettings{}.share_px) root["schedule"]["share_px"] = s.share_px;
  // Written only when it differs from the defaults, so levels that never touch it stay as
  // they were.
  if (level.render != RenderSettings{}) {
    ordered_json effects = ordered_json::object();
    // A version-1 file lists the version-1 effects only, as levels saved before the newer
    // ones did (the newer ones are then at their defaults, or the level would need 2).
    for (const WaterEffectFlag& effect : kWaterEffectFlags) {
      if (effect.since_version <= version) effects[effect.name] = level.render.effects.*effect.flag;
    }
    root["render"] = {{"effects", effects},
                      {"fresnel_exponent", level.render.fresnel_exponent},
                      {"distortion", level.render.distortion}};
    // Each material key only where it differs from the default, so a level that changes one
    // colour says just that.
    const TerrainMaterial& m = level.render.terrain_material;
    const TerrainMaterial defaults;
    ordered_json material = ordered_json::object();
    const auto put = [&material](const char* key, const auto& value, const auto& default_value) {
      if (value != default_value) material[key] = vec_json_or_number(value);
    };
    put("grass_color", m.grass_color, defaults.grass_color);
    put("dry_color", m.dry_color, defaults.dry_color);
    put("rock_color", m.rock_color, defaults.rock_color);
    put("shore_color", m.shore_color, defaults.shore_color);
    put("rock_slope_deg", m.rock_slope_deg, defaults.rock_slope_deg);
    put("shore_band_m", m.shore_band_m, defaults.shore_band_m);
    put("wet_band_m", m.wet_band_m, defaults.wet_band_m);
    put("detail_scales_m", m.detail_scales_m, defaults.detail_scales_m);
    if (!material.empty()) root["render"]["terrain_material"] = material;
    // Written only when set, like share_px: render sections saved before it keep their bytes.
    if (level.render.tone_balance_strength != RenderSettings{}.tone_balance_strength) {
      root["render"]["tone_balance_strength"] = level.render.tone_balance_strength;
    }
    // Newer keys only when they differ, so a level written before them keeps its bytes.
    const RenderSettings render_defaults;
    if (level.render.foam_decay_per_s != render_defaults.foam_decay_per_s)
      root["render"]["foam_decay_per_s"] = level.render.foam_decay_per_s;
    if (level.render.caustics_depth_m != render_defaults.caustics_depth_m)
      root["render"]["caustics_depth_m"] = level.render.caustics_depth_m;
  }
  // Likewise: old levels keep their bytes.
  if (level.simulation != SimulationSettings{}) {
    root["simulation"] = {{"wake_distance_m", level.simulation.wake_distance_m},
                          {"max_cells_per_step", level.simulation.max_cells_per_step}};
  }
  ordered_json cameras = ordered_json::object();
  for (const auto& [name, path] : level.cameras) {
    ordered_json keys = ordered_json::array();
    for (const CameraKey& k : path.keys) {
      keys.push_back(
          {{"t", k.t_s}, {"pos", vec_json(k.position_m)}, {"look_at", vec_json(k.look_at_m)}});
    }
    cameras[name] = {{"fov_deg", path.fov_deg}, {"loop", path.loop}, {"keys", keys}};
  }
  root["cameras"] = cameras;
  return root.dump(2) + "\n";
}

}  // namespace

std::string level_to_json_text(const Level& level) {
  return level_json_text(level, level.terrain.heightmap_file, level.water.mask_file,
                         level.water.flow_file);
}

std::string content_file_name(const std::string& name, const std::string& bytes) {
  const fs::path path(name);
  char hash[17];
  std::snprintf(
      hash, sizeof hash, "%016llx",
      static_cast<unsigned long long>(OIIO::xxhash::XXH64(bytes.data(), bytes.size(), 0)));
  const std::string stem = without_hash_suffix(path.stem().string());
  return (path.parent_path() / (stem + "-" + hash + path.extension().string())).generic_string();
}

namespace {

// What the folder holds before a save: whether there is a level.json at all (loading or not)
// and the images it names, where those are regular files inside the folder.
struct CommittedLevel {
  bool exists = false;
  std::string heightmap_file;
  std::string mask_file;
  std::string flow_file;  // empty: none (a version-1 level)
};

std::string committed_image(const json& root, const char* section, const char* key,
                            const fs::path& folder) {
  if (!root.is_object() || !root.contains(section) || !root[section].is_object() ||
      !root[section].contains(key) || !root[section][key].is_string()) {
    return {};
  }
  const std::string name = root[section][key].get<std::string>();
  std::error_code ec;
  if (name.empty() || fs::path(name).is_absolute() || name.find('\0') != std::string::npos ||
      fs::path(name).lexically_normal() == "level.json" || !check_inside(folder, name) ||
      !fs::is_regular_file(folder / name, ec)) {
    return {};
  }
  return name;
}

CommittedLevel read_committed_level(const fs::path& folder) {
  CommittedLevel committed;
  std::error_code ec;
  const fs::path json_path = folder / "level.json";
  if (!fs::exists(fs::symlink_status(json_path, ec))) return committed;
  committed.exists = true;
  if (!fs::is_regular_file(fs::symlink_status(json_path, ec))) return committed;
  auto text = read_file(json_path);
  if (!text) return committed;
  const json root = json::parse(*text, nullptr, /*allow_exceptions=*/false);
  committed.heightmap_file = committed_image(root, "terrain", "heightmap", folder);
  committed.mask_file = committed_image(root, "water", "mask", folder);
  committed.flow_file = committed_image(root, "water", "flow", folder);
  return committed;
}

// The files one save has made so far: temporaries, and images under names no committed
// level.json names yet. Until commit() they are removed when the save gives up (a killed
// process leaves them as leftovers the loader ignores and the next save sweeps).
class SaveScratch {
 public:
  explicit SaveScratch(const FileSteps& steps) : steps_(steps) {}
  ~SaveScratch() {
    if (committed_) return;
    for (const fs::path& path : made_)
      (void)steps_.remove(path);
  }
  SaveScratch(const SaveScratch&) = delete;
  SaveScratch& operator=(const SaveScratch&) = delete;
  void made(const fs::path& path) { made_.push_back(path); }
  void committed() { committed_ = true; }

 private:
  const FileSteps& steps_;
  std::vector<fs::path> made_;
  bool committed_ = false;
};

Status check_target(const fs::path& target) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(target, ec)))
    return Error{target.string(), "save", "a folder is in the way of the file"};
  return check_replaceable(target);
}

// EACCES or EROFS from any step means the same as the check before the save: say so in the
// words the editor offers Save As for.
Error folder_error_for(const Error& error, const fs::path& folder) {
  const std::string denied = std::strerror(EACCES), read_only = std::strerror(EROFS);
  if (error.reason == denied || error.reason == read_only)
    return Error{folder.string(), "", "folder is not writable"};
  return error;
}

// Writes one image to a temporary file and gives it its final name: the committed file's when
// the bytes are the same (nothing is renamed, the temporary goes), else a name derived from
// the content (into a folder with a level) or `name` (into one without). Returns the name.
Result<std::string> place_image(const FileSteps& steps, SaveScratch& scratch,
                                const fs::path& folder, const std::string& name,
                                const std::string& committed_name, bool folder_has_level,
                                const std::function<Status(const fs::path&)>& write) {
  // Before any temporary file is made beside it.
  if (!folder_has_level)
    if (Status target = check_target(folder / name); !target) return target.error();
  const fs::path temp = temp_path_for(folder, name);
  std::error_code ec;
  fs::create_directories(temp.parent_path(), ec);
  if (ec) return Error{temp.parent_path().string(), "create folder", ec.message()};
  scratch.made(temp);
  if (Status written = steps.write_with(temp, write); !written) return written.error();
  auto bytes = read_file(temp);
  if (!bytes) return bytes.error();
  if (!committed_name.empty()) {
    auto committed_bytes = read_file(folder / committed_name);
    if (committed_bytes && *committed_bytes == *bytes) {
      (void)steps.remove(temp);  // a leftover if this fails: the next save sweeps it
      return committed_name;
    }
  }
  const std::string final_name = folder_has_level ? content_file_name(name, *bytes) : name;
  const fs::path target = folder / final_name;
  if (Status replaceable = check_target(target); !replaceable) return replaceable.error();
  // A file already there under a content name holds these bytes (or is a leftover): it is
  // replaced, but a failed save does not remove it.
  std::error_code ec_exists;
  const bool existed = fs::exists(fs::symlink_status(target, ec_exists));
  if (Status renamed = steps.rename(temp, target); !renamed) return renamed.error();
  if (!existed) scratch.made(target);
  return final_name;
}

// Whether a file name is a content name a save of `name` could have made: its stem without
// the hash, "-", 16 hex digits, its extension.
bool is_content_name_of(const std::string& file_name, const std::string& name) {
  const fs::path file(file_name), original(name);
  const std::string stem = file.stem().string();
  return file.extension() == original.extension() && has_hash_suffix(stem) &&
         stem.substr(0, stem.size() - kHashSuffixSize) ==
             without_hash_suffix(original.stem().string());
}

}  // namespace

namespace {

// After the commit: removes the old level's images the new one does not name, and leftovers of
// saves that died before their commit (temporaries, content-named images of the same stems)
// beside the new images. Failures are left alone: the loader ignores such files.
void sweep_unreferenced(const FileSteps& steps, const fs::path& folder, const CommittedLevel& old,
                        const std::vector<std::string>& names) {
  const auto is_kept = [&](const fs::path& path) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& name) {
      return (folder / name).lexically_normal() == path.lexically_normal();
    });
  };
  for (const std::string& old_name : {old.heightmap_file, old.mask_file, old.flow_file}) {
    if (!old_name.empty() && !is_kept(folder / old_name)) (void)steps.remove(folder / old_name);
  }
  std::set<fs::path> folders;
  for (const std::string& name : names)
    folders.insert((folder / name).parent_path());
  for (const fs::path& images : folders) {
    std::error_code ec;
    for (fs::directory_iterator it(images, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file_name = it->path().filename().string();
      if (!it->is_regular_file(ec) || is_kept(it->path())) continue;
      // Content names of the same stems, and the plain name they derive from (an old image a
      // killed save did not get to remove).
      bool leftover = false;
      for (const std::string& name : names) {
        const fs::path own(fs::path(name).filename());
        leftover = leftover || is_content_name_of(file_name, own.string()) ||
                   file_name == without_hash_suffix(own.stem().string()) + own.extension().string();
      }
      // A temporary of a process that is gone (a live one may be saving right now).
      if (is_temp_name(file_name)) {
        const size_t pid_at = file_name.find(".tmp-") + 5;
        const long pid = std::strtol(file_name.c_str() + pid_at, nullptr, 10);
        leftover = ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
      }
      if (leftover) (void)steps.remove(it->path());
    }
  }
}

}  // namespace

Status save_level(const Level& level, const fs::path& folder, const SaveOptions& options) {
  const fs::path json_path = folder / "level.json";
  if (Status valid = validate_level(level, json_path.string()); !valid) return valid;
  // Asked before anything is written, so the error names the folder rather than the first
  // temporary file an image writer failed to open.
  if (write_permission_denied(folder)) return Error{folder.string(), "", "folder is not writable"};
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{folder.string(), "create folder", ec.message()};
  if (Status target = check_target(json_path); !target) return target;

  const FileSteps steps(options.fault_hook);
  const CommittedLevel old = read_committed_level(folder);
  SaveScratch scratch(steps);
  const auto fail = [&](const Error& error) -> Status { return folder_error_for(error, folder); };

  // 1. The images, under names no committed level.json names unless their bytes are the same.
  const Terrain& t = level.terrain;
  auto heightmap_file = place_image(
      steps, scratch, folder, t.heightmap_file, old.heightmap_file, old.exists,
      [&](const fs::path& temp) { return write_heightmap(t.heightmap, temp, t.heightmap_file); });
  if (!heightmap_file) return fail(heightmap_file.error());
  const Water& w = level.water;
  auto mask_file = place_image(
      steps, scratch, folder, w.mask_file, old.mask_file, old.exists,
      [&](const fs::path& temp) { return write_water_mask(w.mask, temp, w.mask_file); });
  if (!mask_file) return fail(mask_file.error());
  std::vector<std::string> names = {*heightmap_file, *mask_file};
  std::string flow_file;
  if (!w.flow.empty()) {
    auto placed = place_image(
        steps, scratch, folder, w.flow_file, old.flow_file, old.exists,
        [&](const fs::path& temp) { return write_flow_map(w.flow, temp, w.flow_file); });
    if (!placed) return fail(placed.error());
    flow_file = *placed;
    names.push_back(flow_file);
  }
  // Their folder entries are durable before level.json may name them.
  std::set<fs::path> image_folders;
  for (const std::string& name : names)
    image_folders.insert((folder / name).parent_path());
  for (const fs::path& images : image_folders)
    if (Status synced = steps.fsync_folder(images); !synced) return fail(synced.error());

  // 2. level.json beside the old one, fsynced: before the backups, so a full disk or an I/O
  // error here leaves even the `.bak` files as they were.
  const fs::path json_temp = temp_path_for(folder, "level.json");
  scratch.made(json_temp);
  if (Status written = steps.write_bytes(
          json_temp, level_json_text(level, *heightmap_file, *mask_file, flow_file));
      !written) {
    return fail(written.error());
  }

  // 3. The old level's files as `<name>.bak` (hard links: nothing is copied or moved).
  if (options.backups == FileTransaction::Backups::kKeep && old.exists) {
    for (const std::string& name :
         {old.heightmap_file, old.mask_file, old.flow_file, std::string("level.json")}) {
      if (name.empty()) continue;
      if (Status kept = steps.link_or_copy(folder / name, folder / (name + ".bak")); !kept)
        return fail(kept.error());
    }
  }

  // 4. level.json's rename over the old one: the commit.
  if (Status renamed = steps.rename(json_temp, json_path); !renamed) return fail(renamed.error());
  scratch.committed();
  // The new level is in place; a failure from here on is reported (it may not be durable yet)
  // but leaves the new level, not the old one.
  if (Status synced = steps.fsync_folder(folder); !synced) return fail(synced.error());

  // 5. Only now that the rename is durable: what no level names any more.
  sweep_unreferenced(steps, folder, old, names);
  return Ok{};
}

Status save_level(const Level& level, const fs::path& folder, FileTransaction::Backups backups) {
  SaveOptions options;
  options.backups = backups;
  return save_level(level, folder, options);
}

}  // namespace tarn
