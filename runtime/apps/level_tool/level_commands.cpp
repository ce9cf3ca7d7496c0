#include "level_tool/level_commands.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/command_line.h"
#include "core/parse_number.h"
#include "level/level_io.h"
#include "level/surface_settings.h"
#include "level/terrain_grid.h"
#include "level/water_outline.h"
#include "level_tool/gltf_export.h"
#include "model/level_editor.h"

namespace tarn::level_tool {

namespace {

namespace fs = std::filesystem;

void add_level(CLI::App& app, std::string& level_path) {
  apps::add_positional(app, "LEVEL", level_path, "a level folder or its level.json");
}

Status needs_level(const std::string& level_path) {
  if (level_path.empty())
    return Error{"", "LEVEL", "missing: give a level folder or its level.json"};
  return Ok{};
}

// Loads the level; its warnings (a prop asset missing) go to stderr.
Result<LoadedLevel> load(const std::string& level_path) {
  auto loaded = load_level(level_path);
  if (loaded) {
    for (const std::string& warning : loaded->warnings)
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  return loaded;
}

void print_json(const nlohmann::json& j) {
  std::fputs((j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n").c_str(),
             stdout);
}

// --- info ---

struct LevelOnly {
  std::string level_path;
};

const apps::ToolInterface<LevelOnly> kInfoCommandLine{
    .usage = "tarn-level info LEVEL",
    .about =
        "Prints a JSON summary of the level: its terrain, each water surface (id, name, level_m,\n"
        "area_m2: the surface's mask cells, each the area around its sample, and cells: how "
        "many),\n"
        "the props and the camera paths.",
    .declare = [](CLI::App& app, LevelOnly& o) { add_level(app, o.level_path); },
    .check = [](const LevelOnly& o, const apps::OptionGiven&) { return needs_level(o.level_path); },
};

nlohmann::json level_summary(const Level& level) {
  nlohmann::json surfaces = nlohmann::json::array();
  for (const WaterSurface& s : level.water.surfaces) {
    size_t cells = 0;
    double area_m2 = 0.0;
    for (const SampleRect& rect : wet_rectangles(level.water.mask, s.id)) {
      const glm::dvec2 lo = sample_cell_m(level.terrain, rect.min_i, rect.min_j).first;
      const glm::dvec2 hi = sample_cell_m(level.terrain, rect.max_i, rect.max_j).second;
      area_m2 += (hi.x - lo.x) * (hi.y - lo.y);
      cells += static_cast<size_t>(rect.max_i - rect.min_i + 1) * (rect.max_j - rect.min_j + 1);
    }
    surfaces.push_back({{"id", s.id},
                        {"name", s.name},
                        {"level_m", s.level_m},
                        {"area_m2", area_m2},
                        {"cells", cells}});
  }
  nlohmann::json props = nlohmann::json::array();
  for (const Prop& p : level.props) {
    props.push_back({{"asset", p.asset},
                     {"position", {p.position_m.x, p.position_m.y, p.position_m.z}},
                     {"yaw_deg", p.yaw_deg},
                     {"scale", p.scale},
                     {"floating", p.floating},
                     {"obstacle", p.obstacle}});
  }
  nlohmann::json cameras = nlohmann::json::array();
  for (const auto& [name, path] : level.cameras) {
    cameras.push_back({{"name", name},
                       {"keys", path.keys.size()},
                       {"start_s", path.keys.front().t_s},
                       {"end_s", path.keys.back().t_s},
                       {"fov_deg", path.fov_deg},
                       {"loop", path.loop}});
  }
  const Heightmap& map = level.terrain.heightmap;
  return {{"name", level.name},
          {"terrain",
           {{"size_m", {level.terrain.size_m.x, level.terrain.size_m.y}},
            {"height_m", {level.terrain.height_m.x, level.terrain.height_m.y}},
            {"samples", {map.width, map.height}}}},
          {"surfaces", surfaces},
          {"props", props},
          {"cameras", cameras}};
}

Status info(const LevelOnly&, const LoadedLevel& loaded) {
  print_json(level_summary(loaded.level));
  return Ok{};
}

// --- validate ---

const apps::ToolInterface<LevelOnly> kValidateCommandLine{
    .usage = "tarn-level validate LEVEL",
    .about =
        "Loads and checks the level as every tool does (docs/level-format.md): prints\n"
        "`LEVEL.json: valid` and exits 0, or prints the one error: line and exits 1.",
    .declare = [](CLI::App& app, LevelOnly& o) { add_level(app, o.level_path); },
    .check = [](const LevelOnly& o, const apps::OptionGiven&) { return needs_level(o.level_path); },
};

Status validate(const LevelOnly& o, const LoadedLevel&) {
  std::printf("%s: valid\n", level_json_path(o.level_path).c_str());
  return Ok{};
}

// --- set ---

struct SetOptions {
  std::string level_path;
  std::optional<int> surface_id;
  std::vector<std::string> assignments;  // "KEY=VALUE", in order
};

const std::string kSetFooter =
    "\nsettings (KEY, what VALUE is, its unit and range):\n" + schema::surface_settings_help();

const apps::ToolInterface<SetOptions> kSetCommandLine{
    .usage = "tarn-level set LEVEL --surface ID KEY=VALUE...",
    .about =
        "Changes settings of one water surface and saves the level with the atomic save every\n"
        "tool uses (the level before stays beside it as .bak files). A bad key or value is\n"
        "refused with one error: line and the level is left untouched.",
    .declare =
        [](CLI::App& app, SetOptions& o) {
          add_level(app, o.level_path);
          apps::add_number(app, "--surface", "ID", o.surface_id,
                           apps::NumberRange{1.0, double{schema::kMaxSurfaceId}}, "a surface id",
                           "the id of the surface to change");
          app.add_option("KEY=VALUE", o.assignments, "the settings to change (below)")
              ->type_name("")
              ->expected(1, -1);
        },
    .check = [](const SetOptions& o, const apps::OptionGiven&) -> Status {
      if (Status level = needs_level(o.level_path); !level) return level;
      if (!o.surface_id) return Error{"", "--surface", "missing: the id of the surface to change"};
      if (o.assignments.empty())
        return Error{"", "KEY=VALUE", "missing: at least one setting to change (see --help)"};
      return Ok{};
    },
    .footer = kSetFooter.c_str(),
};

Status set_settings(const SetOptions& o, const LoadedLevel& loaded) {
  Level level = loaded.level;
  const std::string file = level_json_path(o.level_path).string();
  std::vector<WaterSurface>& surfaces = level.water.surfaces;
  const auto it = std::find_if(surfaces.begin(), surfaces.end(),
                               [&](const WaterSurface& s) { return s.id == *o.surface_id; });
  if (it == surfaces.end()) {
    std::string ids;
    for (const WaterSurface& s : surfaces)
      ids += (ids.empty() ? "" : ", ") + std::to_string(s.id);
    return Error{file, "--surface",
                 "no surface with id " + std::to_string(*o.surface_id) +
                     " (the level has: " + (ids.empty() ? "none" : ids) + ")"};
  }
  const std::string place = "water.surfaces[" + std::to_string(it - surfaces.begin()) + "]";
  nlohmann::json changed = nlohmann::json::object();
  for (const std::string& assignment : o.assignments) {
    const size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      return Error{"", schema::printable(assignment), "needs KEY=VALUE (see --help)"};
    const std::string key = assignment.substr(0, equals), value = assignment.substr(equals + 1);
    if (Status set = schema::set_surface_setting(*it, key, value, place, file); !set) return set;
    changed[key] = value;
  }
  // The schema's rules, all of them: ranges, and the simulation budget a cell size may break.
  if (Status valid = validate_level(level, file); !valid) return valid;
  if (Status saved = save_level(level, loaded.folder); !saved) return saved;
  print_json({{"id", it->id}, {"changed", changed}});
  return Ok{};
}

// --- export ---

struct ExportOptions {
  std::string level_path;
  std::string out;
  GltfExportOptions gltf;
};

const apps::ToolInterface<ExportOptions> kExportCommandLine{
    .usage = "tarn-level export LEVEL OUT.glb|OUT.gltf [options]",
    .about =
        "Writes the level as glTF 2.0 (docs/gltf-export.md): the terrain simplified to an error\n"
        "bound, each water surface over its mask cells at its level with its settings in extras,\n"
        "the props with their meshes, the camera paths as animated cameras. Prints the triangle\n"
        "counts. The file is written atomically: a failure leaves any old OUT as it was.",
    .declare =
        [](CLI::App& app, ExportOptions& o) {
          add_level(app, o.level_path);
          apps::add_positional(app, "OUT", o.out, "the .glb or .gltf file to write");
          apps::add_number(app, "--terrain-error", "M", o.gltf.terrain_error_m,
                           apps::NumberRange{kMinTerrainErrorM, kMaxTerrainErrorM}, "metres",
                           "the terrain mesh's largest vertical error in metres (default 0.1)");
          apps::add_choice(
              app, "--buffers", "embedded|separate", {"embedded", "separate"},
              [&o](size_t k) {
                o.gltf.buffers = k == 0 ? GltfBuffers::kEmbedded : GltfBuffers::kSeparate;
              },
              "a .gltf's binary data: base64 inside it (default) or a .bin beside it");
        },
    .check = [](const ExportOptions& o, const apps::OptionGiven& given) -> Status {
      if (Status level = needs_level(o.level_path); !level) return level;
      if (o.out.empty()) return Error{"", "OUT", "missing: the .glb or .gltf file to write"};
      const std::string ext = fs::path(o.out).extension().string();
      if (ext != ".glb" && ext != ".gltf") return Error{"", "OUT", "must end in .glb or .gltf"};
      if (given("--buffers") && ext == ".glb")
        return Error{"", "--buffers", "is for a .gltf: a .glb holds its data in itself"};
      return Ok{};
    },
};

Status export_gltf(const ExportOptions& o, const LoadedLevel& loaded) {
  auto summary = export_level_gltf(loaded.level, loaded.folder, o.out, o.gltf);
  if (!summary) return summary.error();
  for (const std::string& warning : summary->warnings)
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  std::printf("%s\n", describe(*summary, o.out).c_str());
  return Ok{};
}

// --- fill ---

struct FillOptions {
  std::string level_path;
  std::optional<glm::dvec2> at_m;  // world x, z
  std::string name;
  bool into_other_surfaces = false;
};

const apps::ToolInterface<FillOptions> kFillCommandLine{
    .usage = "tarn-level fill LEVEL --at X,Z [--name NAME] [--into-other-surfaces]",
    .about =
        "Fills the hollow under the terrain point X,Z (metres) up to its spill level, the\n"
        "lowest pass out of it, as the editor's Fill tool does (runtime/level/spill_basin.h):\n"
        "a new surface at that level, saved with the atomic save every tool uses. Prints\n"
        "{\"id\", \"level_m\", \"cells\"}. Ground that drains off the terrain's edge is no\n"
        "hollow: refused, the level untouched.",
    .declare =
        [](CLI::App& app, FillOptions& o) {
          add_level(app, o.level_path);
          apps::add_value(app, "--at", "X,Z", "the terrain point to fill from, metres",
                          [&o](const std::string& text) -> std::string {
                            const size_t comma = text.find(',');
                            const auto x = parse_number<double>(text.substr(0, comma));
                            const auto z = comma == std::string::npos
                                               ? std::nullopt
                                               : parse_number<double>(text.substr(comma + 1));
                            if (!x || !z) return "needs X,Z: two finite numbers in metres";
                            o.at_m = glm::dvec2(*x, *z);
                            return "";
                          });
          apps::add_text(app, "--name", "NAME", o.name, "needs a name",
                         "the new surface's name (default \"Water <id>\")");
          apps::add_flag(app, "--into-other-surfaces", o.into_other_surfaces,
                         "let the water run into other surfaces' samples (taken over)");
        },
    .check = [](const FillOptions& o, const apps::OptionGiven&) -> Status {
      if (Status level = needs_level(o.level_path); !level) return level;
      if (!o.at_m) return Error{"", "--at", "missing: the terrain point X,Z to fill from"};
      return Ok{};
    },
};

Status fill(const FillOptions& o, const LoadedLevel& loaded) {
  const std::string file = (loaded.folder / "level.json").string();
  editor::LevelEditor editor(loaded.level);
  editor.select_surface(0);  // always a new surface, as a click on dry ground in the editor
  char at[64];
  std::snprintf(at, sizeof at, "(%g, %g)", o.at_m->x, o.at_m->y);
  const auto result = editor.fill_to_spill(*o.at_m, o.into_other_surfaces);
  if (!result.committed()) {
    switch (result.refusal) {
      case editor::SpillRefusal::kOffTerrain:
        return Error{file, "--at", std::string(at) + " is off the terrain"};
      case editor::SpillRefusal::kInOtherSurface:
        return Error{file, "--at",
                     std::string(at) +
                         " is in another surface's water (--into-other-surfaces takes it over)"};
      case editor::SpillRefusal::kNoHollow:
        return Error{file, "--at",
                     std::string(at) + " is in no hollow" +
                         (result.fill && result.fill->basin.spills_off_edge
                              ? ": the water runs off the terrain's edge"
                              : "")};
      default:
        return Error{file, "--at", editor::spill_refusal_text(result.refusal)};
    }
  }
  const auto& filled = result.fill;
  if (!o.name.empty()) editor.rename_surface(filled->surface_id, o.name);
  if (Status valid = validate_level(editor.level(), file); !valid) return valid;
  if (Status saved = save_level(editor.level(), loaded.folder); !saved) return saved;
  print_json({{"id", filled->surface_id},
              {"level_m", filled->basin.spill_level_m},
              {"cells", filled->samples_changed},
              {"spills_off_edge", filled->basin.spills_off_edge}});
  return Ok{};
}

// A subcommand's main: parses `args` with `tool`, loads the level its options name and runs
// `body` on it; every refusal is run_tool's one error: line.
template <typename Options, Status (*body)(const Options&, const LoadedLevel&)>
int run_on_level(const apps::ToolInterface<Options>& tool, std::span<const std::string> args) {
  return apps::run_tool(tool, std::vector<std::string>(args.begin(), args.end()),
                        [](const Options& o) -> Status {
                          auto loaded = load(o.level_path);
                          if (!loaded) return loaded.error();
                          return body(o, *loaded);
                        });
}

constexpr std::array<apps::Subcommand, 5> kLevelSubcommands = {{
    {"info", "a JSON summary: surfaces (id, name, level, area, cells), props, cameras",
     [](std::span<const std::string> args) {
       return run_on_level<LevelOnly, info>(kInfoCommandLine, args);
     }},
    {"validate", "exit 0 if the level loads, else the one error: line",
     [](std::span<const std::string> args) {
       return run_on_level<LevelOnly, validate>(kValidateCommandLine, args);
     }},
    {"set", "change a surface's settings by name (KEY=VALUE), saved atomically",
     [](std::span<const std::string> args) {
       return run_on_level<SetOptions, set_settings>(kSetCommandLine, args);
     }},
    {"export", "the level as glTF 2.0 (.glb or .gltf) for game engines and Blender",
     [](std::span<const std::string> args) {
       return run_on_level<ExportOptions, export_gltf>(kExportCommandLine, args);
     }},
    {"fill", "fill the hollow under a point to its spill level, as a new surface",
     [](std::span<const std::string> args) {
       return run_on_level<FillOptions, fill>(kFillCommandLine, args);
     }},
}};

}  // namespace

std::span<const apps::Subcommand> level_subcommands() {
  return kLevelSubcommands;
}

int run_level_tool(const std::vector<std::string>& args) {
  return apps::run_subcommand_tool(
      "tarn-level SUBCOMMAND LEVEL [options]",
      "A level from the command line, for pipelines and scripts.",
      {"SUBCOMMAND", "subcommand", "subcommands (tarn-level SUB --help for its options):"},
      kLevelSubcommands, args);
}

}  // namespace tarn::level_tool
