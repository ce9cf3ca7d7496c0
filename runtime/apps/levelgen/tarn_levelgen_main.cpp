// tarn-levelgen OUT_DIR: writes the sample levels OUT_DIR/twin-lakes and OUT_DIR/terraces.
// `make levels` runs it on levels/; the committed images there are its output.
// tarn-levelgen --big-level OUT_DIR: writes only the big level OUT_DIR/big-valley (not
// committed: `make big-level` makes build/levels/big-valley).

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <functional>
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
};

void declare_levelgen(CLI::App& app, LevelgenOptions& options) {
  tarn::apps::add_positional(app, "OUT_DIR", options.out_dir, "the folder the levels go into");
  tarn::apps::add_flag(app, "--big-level", options.big_level,
                       "write only the big level OUT_DIR/big-valley instead (4097² samples, "
                       "138 surfaces; about 40 MB, generated at build time, not committed)");
}

tarn::Status check_levelgen(const LevelgenOptions& options, const tarn::apps::OptionGiven&) {
  if (options.out_dir.empty()) return tarn::Error{"", "OUT_DIR", "missing (see --help)"};
  return tarn::Ok{};
}

const tarn::apps::ToolInterface<LevelgenOptions> kLevelgenCommandLine{
    .usage = "tarn-levelgen [--big-level] OUT_DIR",
    .about =
        "Writes the deterministic sample levels OUT_DIR/twin-lakes and OUT_DIR/terraces\n"
        "(level.json, terrain.png, water.png). Existing files are replaced atomically and\n"
        "kept as <name>.bak.",
    .declare = declare_levelgen,
    .check = check_levelgen,
};

struct SampleLevel {
  const char* folder;
  std::function<tarn::Level()> make;
};

tarn::Status write_levels(const LevelgenOptions& options) {
  const bool big_level = options.big_level;
  const std::filesystem::path out_dir(options.out_dir);
  const std::vector<SampleLevel> levels =
      big_level ? std::vector<SampleLevel>{{"big-valley",
                                            [] { return tarn::levelgen::make_big_valley(); }}}
                : std::vector<SampleLevel>{{"twin-lakes", tarn::levelgen::make_twin_lakes},
                                           {"terraces", tarn::levelgen::make_terraces}};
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
