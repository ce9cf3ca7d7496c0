// tarn-levelgen OUT_DIR: writes the sample levels OUT_DIR/twin-lakes and OUT_DIR/terraces.
// `make levels` runs it on levels/; the committed images there are its output.
// tarn-levelgen --big-level OUT_DIR: writes only the big level OUT_DIR/big-valley (not
// committed: `make big-level` makes build/levels/big-valley).
// tarn-levelgen --many-ponds-variant N OUT_DIR: writes only OUT_DIR/many-ponds-N, the
// many-pond level with other rolls and ponds (for benchmarks; not committed).

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "apps/levelgen/big_level.h"
#include "apps/levelgen/sample_levels.h"
#include "apps/levelgen/sample_props.h"
#include "common/command_line.h"
#include "level/atomic_file.h"
#include "level/level_io.h"

namespace {

struct LevelgenOptions {
  std::string out_dir;
  bool big_level = false;
  std::optional<int> many_ponds_variant;
};

void declare_levelgen(CLI::App& app, LevelgenOptions& options) {
  tarn::apps::add_positional(app, "OUT_DIR", options.out_dir, "the folder the levels go into");
  tarn::apps::add_flag(app, "--big-level", options.big_level,
                       "write only the big level OUT_DIR/big-valley instead (4097² samples, "
                       "138 surfaces; about 40 MB, generated at build time, not committed)");
  tarn::apps::add_number(app, "--many-ponds-variant", "N", options.many_ponds_variant,
                         tarn::apps::NumberRange{.min = 1.0, .max = 1000.0}, "a variant number",
                         "write only OUT_DIR/many-ponds-N, the many-pond level with other rolls "
                         "and ponds (not committed, for benchmarks)");
}

tarn::Status check_levelgen(const LevelgenOptions& options, const tarn::apps::OptionGiven&) {
  if (options.out_dir.empty()) return tarn::Error{"", "OUT_DIR", "missing (see --help)"};
  if (options.big_level && options.many_ponds_variant)
    return tarn::Error{"", "--many-ponds-variant", "cannot go with --big-level"};
  return tarn::Ok{};
}

const tarn::apps::ToolInterface<LevelgenOptions> kLevelgenCommandLine{
    .usage = "tarn-levelgen [--big-level | --many-ponds-variant N] OUT_DIR",
    .about =
        "Writes the deterministic sample levels OUT_DIR/twin-lakes, OUT_DIR/terraces,\n"
        "OUT_DIR/many-ponds and OUT_DIR/ridge (level.json, terrain.png, water.png). Existing\n"
        "files are replaced atomically and kept as <name>.bak.",
    .declare = declare_levelgen,
    .check = check_levelgen,
};

struct SampleLevel {
  std::string folder;
  std::function<tarn::Level()> make;
};

tarn::Status write_levels(const LevelgenOptions& options) {
  const std::filesystem::path out_dir(options.out_dir);
  std::vector<SampleLevel> levels;
  if (options.big_level) {
    levels = {{"big-valley", [] { return tarn::levelgen::make_big_valley(); }}};
  } else if (const std::optional<int> variant = options.many_ponds_variant) {
    levels = {{"many-ponds-" + std::to_string(*variant),
               [v = *variant] { return tarn::levelgen::make_many_ponds(v); }}};
  } else {
    levels = {{"twin-lakes", tarn::levelgen::make_twin_lakes},
              {"terraces", tarn::levelgen::make_terraces},
              {"many-ponds", [] { return tarn::levelgen::make_many_ponds(); }},
              {"ridge", tarn::levelgen::make_ridge}};
  }
  for (const SampleLevel& sample : levels) {
    const std::filesystem::path folder = out_dir / sample.folder;
    tarn::Level level;
    try {
      level = sample.make();
    } catch (const std::exception& e) {
      // A generator recipe that breaks its own checks (a leaking basin, a camera underground).
      return tarn::Error{"", sample.folder, e.what()};
    }
    if (tarn::Status saved = tarn::save_level(level, folder); !saved) return saved;
    if (!level.props.empty()) {
      // The props' assets, in props/ beside level.json (the level refers to them by path).
      std::vector<tarn::levelgen::GeneratedAsset> assets;
      try {
        assets = tarn::levelgen::make_sample_prop_assets();
      } catch (const std::exception& e) {
        return tarn::Error{"", sample.folder, e.what()};
      }
      std::error_code ec;
      std::filesystem::create_directories(folder / "props", ec);
      if (ec) return tarn::Error{(folder / "props").string(), "", ec.message()};
      tarn::FileTransaction transaction(folder / "props", tarn::FileTransaction::Backups::kNone);
      for (const tarn::levelgen::GeneratedAsset& asset : assets) {
        const std::string name = std::filesystem::path(asset.path).filename().string();
        if (tarn::Status staged = transaction.stage_bytes(name, asset.bytes); !staged)
          return staged;
      }
      if (tarn::Status committed = transaction.commit(); !committed) return committed;
    }
    std::cout << "wrote " << folder.string() << " (" << level.water.surfaces.size()
              << " surfaces)\n";
  }
  return tarn::Ok{};
}

}  // namespace

int main(int argc, char** argv) {
  return tarn::apps::run_tool(kLevelgenCommandLine, argc, argv, write_levels);
}
