#include "level/level_io.h"

#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "level/atomic_file.h"
#include "level/level_images.h"

namespace tarn {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr const char* kFormatName = "tarn-level";
constexpr double kMaxExtentM = 100000.0;

// Parsing throws this internally and load_level turns it into an Error; nothing escapes.
struct ParseFailure {
  Error error;
};

std::string join(const std::string& place, const std::string& key) {
  return place.empty() ? key : place + "." + key;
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

// Structure and types only; value ranges are validate_level's job.
Level parse_level(const json& root, const std::string& file) {
  ObjectReader r(root, "", file);
  const std::string format = r.string("format");
  if (format != kFormatName) r.fail("format", "must be \"tarn-level\", is \"" + format + "\"");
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
  if (r.has("cameras")) {
    const json& cameras = r.required("cameras");
    if (!cameras.is_object()) r.fail("cameras", "must be an object of named camera paths");
    for (const auto& [name, value] : cameras.items()) {
      level.cameras[name] = parse_camera(value, "cameras." + name, file);
    }
  }
  r.finish();
  return level;
}

// ---- validation -------------------------------------------------------------------------

class Validator {
 public:
  explicit Validator(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& place, const std::string& reason) const {
    throw ParseFailure{Error{file_, place, reason}};
  }
  void finite(double v, const std::string& at) const {
    if (!std::isfinite(v)) fail(at, "must be a finite number");
  }
  void positive(double v, const std::string& at) const {
    finite(v, at);
    if (v <= 0.0) fail(at, "must be greater than 0, is " + format(v));
  }
  void non_negative(double v, const std::string& at) const {
    finite(v, at);
    if (v < 0.0) fail(at, "must not be negative, is " + format(v));
  }
  void in_range(double v, double lo, double hi, const std::string& at) const {
    finite(v, at);
    if (v < lo || v > hi)
      fail(at, "must be in [" + format(lo) + ", " + format(hi) + "], is " + format(v));
  }
  template <int N>
  void finite(const glm::vec<N, double>& v, const std::string& at) const {
    for (int i = 0; i < N; ++i)
      finite(v[i], index(at, static_cast<size_t>(i)));
  }
  void relative_path(const std::string& path, const std::string& at) const {
    if (path.empty()) fail(at, "must not be empty");
    const fs::path p(path);
    if (p.is_absolute()) fail(at, "must be a path relative to the level folder");
    for (const auto& part : p) {
      if (part == "..") fail(at, "must stay inside the level folder (no \"..\")");
    }
  }

  static std::string format(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }

 private:
  const std::string& file_;
};

void validate_fields(const Level& level, const Validator& v) {
  const Terrain& t = level.terrain;
  v.relative_path(t.heightmap_file, "terrain.heightmap");
  v.positive(t.size_m.x, "terrain.size_m[0]");
  v.positive(t.size_m.y, "terrain.size_m[1]");
  if (t.size_m.x > kMaxExtentM || t.size_m.y > kMaxExtentM) {
    v.fail("terrain.size_m", "must be at most " + Validator::format(kMaxExtentM) + " m per side");
  }
  v.finite(t.height_m, "terrain.height_m");
  if (t.height_m.y <= t.height_m.x)
    v.fail("terrain.height_m", "the maximum must be above the minimum");

  v.relative_path(level.water.mask_file, "water.mask");
  // Each file of the folder is written once per save: two fields naming the same file would
  // overwrite one with the other.
  auto same_file = [](const std::string& a, const std::string& b) {
    return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
  };
  if (same_file(t.heightmap_file, "level.json"))
    v.fail("terrain.heightmap", "must not be level.json");
  if (same_file(level.water.mask_file, "level.json"))
    v.fail("water.mask", "must not be level.json");
  if (same_file(t.heightmap_file, level.water.mask_file)) {
    v.fail("water.mask", "must be a different file from terrain.heightmap");
  }
  std::map<int, size_t> seen;
  for (size_t i = 0; i < level.water.surfaces.size(); ++i) {
    const WaterSurface& s = level.water.surfaces[i];
    const std::string at = index("water.surfaces", i);
    if (s.id < 1 || s.id > 65535)
      v.fail(at + ".id", "must be in [1, 65535], is " + std::to_string(s.id));
    if (auto [it, inserted] = seen.emplace(s.id, i); !inserted) {
      v.fail(at + ".id", "id " + std::to_string(s.id) + " is already used by " +
                             index("water.surfaces", it->second));
    }
    v.finite(s.level_m, at + ".level_m");
    for (int c = 0; c < 3; ++c)
      v.in_range(s.fog.color[c], 0.0, 1.0, index(at + ".fog.color", static_cast<size_t>(c)));
    v.non_negative(s.fog.density, at + ".fog.density");
    v.positive(s.sim.cell_m, at + ".sim.cell_m");
    v.positive(s.sim.wave_speed, at + ".sim.wave_speed");
    v.positive(s.sim.damping, at + ".sim.damping");
    if (s.sim.damping > 1.0)
      v.fail(at + ".sim.damping", "must be in (0, 1], is " + Validator::format(s.sim.damping));
    v.positive(s.reflection.scale, at + ".reflection.scale");
    if (s.reflection.scale > 1.0) v.fail(at + ".reflection.scale", "must be in (0, 1]");
    v.non_negative(s.reflection.importance, at + ".reflection.importance");
  }

  for (size_t i = 0; i < level.props.size(); ++i) {
    const Prop& p = level.props[i];
    const std::string at = index("props", i);
    v.relative_path(p.asset, at + ".asset");
    v.finite(p.position_m, at + ".position");
    v.finite(p.yaw_deg, at + ".yaw_deg");
    v.positive(p.scale, at + ".scale");
    v.in_range(p.density_kg_m3, 1.0, 20000.0, at + ".density");
    const std::vector<PropPathKey>& keys = p.path.keys;
    for (size_t k = 0; k < keys.size(); ++k) {
      const std::string key_at = index(at + ".path.keys", k);
      v.finite(keys[k].t_s, key_at + ".t");
      v.finite(keys[k].position_m, key_at + ".pos");
      if (k > 0 && keys[k].t_s <= keys[k - 1].t_s) {
        v.fail(key_at + ".t", "times must increase strictly from key to key");
      }
    }
    if (p.path.loop && keys.size() > 1 && keys.front().position_m != keys.back().position_m) {
      v.fail(at + ".path.keys", "a looping path must end where it starts");
    }
  }

  const ScheduleSettings& s = level.schedule;
  if (s.captures_per_frame < 0 || s.captures_per_frame > 64) {
    v.fail("schedule.captures_per_frame", "must be in [0, 64]");
  }
  v.non_negative(s.budget_ms, "schedule.budget_ms");
  v.non_negative(s.weights.distance, "schedule.weights.distance");
  v.non_negative(s.weights.angle, "schedule.weights.angle");
  v.non_negative(s.weights.area, "schedule.weights.area");
  v.non_negative(s.weights.staleness, "schedule.weights.staleness");

  v.in_range(level.render.fresnel_exponent, 0.5, 16.0, "render.fresnel_exponent");
  v.in_range(level.render.distortion, 0.0, 0.25, "render.distortion");

  for (const auto& [name, path] : level.cameras) {
    const std::string at = "cameras." + name;
    if (name.empty()) v.fail("cameras", "a camera path needs a name");
    if (path.keys.empty()) v.fail(at + ".keys", "needs at least one key");
    v.in_range(path.fov_deg, 1.0, 179.0, at + ".fov_deg");
    for (size_t i = 0; i < path.keys.size(); ++i) {
      const CameraKey& k = path.keys[i];
      const std::string key_at = index(at + ".keys", i);
      v.finite(k.t_s, key_at + ".t");
      v.finite(k.position_m, key_at + ".pos");
      v.finite(k.look_at_m, key_at + ".look_at");
      if (glm::length(k.look_at_m - k.position_m) < 1e-6) {
        v.fail(key_at + ".look_at", "must differ from pos");
      }
      if (i > 0 && k.t_s <= path.keys[i - 1].t_s) {
        v.fail(key_at + ".t", "times must increase strictly from key to key");
      }
    }
    if (path.loop && path.keys.size() > 1 &&
        (path.keys.front().position_m != path.keys.back().position_m ||
         path.keys.front().look_at_m != path.keys.back().look_at_m)) {
      v.fail(at + ".keys", "a looping path must end on the pose it starts with");
    }
  }
}

void validate_images(const Level& level, const std::string& folder_shown) {
  const Heightmap& map = level.terrain.heightmap;
  const std::string height_file = (fs::path(folder_shown) / level.terrain.heightmap_file).string();
  const std::string mask_file = (fs::path(folder_shown) / level.water.mask_file).string();
  Validator heights(height_file);
  if (map.width < kMinImageSide || map.height < kMinImageSide || map.width > kMaxImageSide ||
      map.height > kMaxImageSide ||
      map.values.size() != static_cast<size_t>(map.width) * map.height) {
    heights.fail("image size", "must be between " + std::to_string(kMinImageSide) + " and " +
                                   std::to_string(kMaxImageSide) + " samples per side");
  }
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      if (!std::isfinite(map.at(i, j))) {
        heights.fail("pixel (" + std::to_string(i) + ", " + std::to_string(j) + ")",
                     "is not a finite number");
      }
    }
  }

  const WaterMask& mask = level.water.mask;
  Validator masks(mask_file);
  if (mask.width != map.width || mask.height != map.height ||
      mask.ids.size() != static_cast<size_t>(mask.width) * mask.height) {
    masks.fail("image size", std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                                 " does not match the heightmap's " + std::to_string(map.width) +
                                 "x" + std::to_string(map.height));
  }
  std::set<int> known;
  for (const WaterSurface& s : level.water.surfaces)
    known.insert(s.id);
  for (int j = 0; j < mask.height; ++j) {
    for (int i = 0; i < mask.width; ++i) {
      const int id = mask.at(i, j);
      if (id != 0 && !known.count(id)) {
        masks.fail("pixel (" + std::to_string(i) + ", " + std::to_string(j) + ")",
                   "value " + std::to_string(id) + " names no surface in level.json");
      }
    }
  }
}

std::string parse_error_place(const std::string& what, std::string& reason) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax ..."
  const std::string marker = "parse error at ";
  const size_t at = what.find(marker);
  if (at == std::string::npos) {
    reason = what;
    return "JSON";
  }
  const std::string rest = what.substr(at + marker.size());
  const size_t colon = rest.find(": ");
  if (colon == std::string::npos) {
    reason = rest;
    return "JSON";
  }
  reason = rest.substr(colon + 2);
  return rest.substr(0, colon);
}

ordered_json vec_json(const auto& v) {
  ordered_json out = ordered_json::array();
  for (int i = 0; i < v.length(); ++i)
    out.push_back(v[i]);
  return out;
}

}  // namespace

fs::path level_json_path(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec) || path.extension() != ".json") return path / "level.json";
  return path;
}

Status validate_level(const Level& level, const std::string& file) {
  try {
    validate_fields(level, Validator(file));
    validate_images(level, fs::path(file).parent_path().string());
  } catch (const ParseFailure& failure) {
    return failure.error;
  }
  return Ok{};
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
  if (!fs::is_regular_file(json_path, ec)) return Error{file, "file", "is not a regular file"};
  auto text = read_file(json_path);
  if (!text) return text.error();
  if (text->empty()) return Error{file, "file", "is empty"};

  LoadedLevel loaded;
  loaded.folder = json_path.parent_path();
  try {
    json root;
    try {
      root = json::parse(*text);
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
    loaded.level = parse_level(root, file);
    validate_fields(loaded.level, Validator(file));
  } catch (const ParseFailure& failure) {
    return failure.error;
  }

  const std::string folder_shown = loaded.folder.string();
  const fs::path height_path = loaded.folder / loaded.level.terrain.heightmap_file;
  auto heightmap = read_heightmap(height_path, height_path.string());
  if (!heightmap) return heightmap.error();
  loaded.level.terrain.heightmap = std::move(*heightmap);

  const fs::path mask_path = loaded.folder / loaded.level.water.mask_file;
  auto mask = read_water_mask(mask_path, mask_path.string());
  if (!mask) return mask.error();
  loaded.level.water.mask = std::move(*mask);

  try {
    validate_images(loaded.level, folder_shown);
  } catch (const ParseFailure& failure) {
    return failure.error;
  }

  for (size_t i = 0; i < loaded.level.props.size(); ++i) {
    const fs::path asset = loaded.folder / loaded.level.props[i].asset;
    if (!fs::is_regular_file(asset, ec)) {
      loaded.warnings.push_back(asset.string() + ": props[" + std::to_string(i) +
                                "]: asset not found; the prop is left out");
    }
  }
  return loaded;
}

std::string level_to_json_text(const Level& level) {
  ordered_json root;
  root["format"] = kFormatName;
  root["version"] = kLevelFormatVersion;
  root["name"] = level.name;
  const Terrain& t = level.terrain;
  root["terrain"] = {{"heightmap", t.heightmap_file},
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
  root["water"] = {{"mask", level.water.mask_file}, {"surfaces", surfaces}};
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
  // Written only when it differs from the defaults, so levels that never touch it stay as
  // they were.
  if (level.render != RenderSettings{}) {
    ordered_json effects = ordered_json::object();
    for (const WaterEffectFlag& effect : kWaterEffectFlags)
      effects[effect.name] = level.render.effects.*effect.flag;
    root["render"] = {{"effects", effects},
                      {"fresnel_exponent", level.render.fresnel_exponent},
                      {"distortion", level.render.distortion}};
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

Status save_level(const Level& level, const fs::path& folder, FileTransaction::Backups backups) {
  const fs::path json_path = folder / "level.json";
  if (Status valid = validate_level(level, json_path.string()); !valid) return valid;
  // Asked before anything is written, so the error names the folder rather than the first
  // temporary file an image writer failed to open.
  if (write_permission_denied(folder)) return Error{folder.string(), "", "folder is not writable"};
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error{folder.string(), "create folder", ec.message()};

  FileTransaction transaction(folder, backups);
  const Terrain& t = level.terrain;
  if (Status s = transaction.stage(t.heightmap_file,
                                   [&](const fs::path& temp) {
                                     return write_heightmap(t.heightmap, temp, t.heightmap_file);
                                   });
      !s) {
    return s;
  }
  const Water& w = level.water;
  if (Status s = transaction.stage(
          w.mask_file,
          [&](const fs::path& temp) { return write_water_mask(w.mask, temp, w.mask_file); });
      !s) {
    return s;
  }
  if (Status s = transaction.stage_bytes("level.json", level_to_json_text(level)); !s) return s;
  return transaction.commit();
}

}  // namespace tarn
