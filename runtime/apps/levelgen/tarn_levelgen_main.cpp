// tarn-levelgen OUT_DIR: writes the sample levels OUT_DIR/twin-lakes, terraces, many-ponds
// and ridge.
// `make levels` runs it on levels/; the committed images there are its output.
// tarn-levelgen --big-level OUT_DIR: writes only the big level OUT_DIR/big-valley (not
// committed: `make big-level` makes build/levels/big-valley).
// tarn-levelgen --many-ponds-variant N OUT_DIR: writes only OUT_DIR/many-ponds-N, the
// many-pond level with other rolls and ponds (for benchmarks; not committed).

#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "apps/levelgen/big_level.h"
#include "apps/levelgen/sample_levels.h"
#include "apps/levelgen/sample_props.h"
#include "level/atomic_file.h"
#include "level/level_io.h"

namespace {

constexpr std::string_view kUsage =
    "usage: tarn-levelgen [--big-level | --many-ponds-variant N] OUT_DIR\n"
    "\n"
    "Writes the deterministic sample levels OUT_DIR/twin-lakes, OUT_DIR/terraces,\n"
    "OUT_DIR/many-ponds and OUT_DIR/ridge (level.json, terrain.png, water.png). Existing\n"
    "files are replaced atomically and kept as <name>.bak.\n"
    "\n"
    "options:\n"
    "  --big-level  write only the big level OUT_DIR/big-valley instead (4097² samples,\n"
    "               138 surfaces; about 40 MB, generated at build time, not committed)\n"
    "  --many-ponds-variant N\n"
    "               write only OUT_DIR/many-ponds-N, the many-pond level with other rolls\n"
    "               and ponds (N a whole number 1..1000; not committed, for benchmarks)\n"
    "  -h, --help   print this help and exit\n";

struct SampleLevel {
  std::string folder;
  std::function<tarn::Level()> make;
};

int fail(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    }
  }
  const std::string_view mode = argc > 1 ? std::string_view(argv[1]) : std::string_view();
  const bool big_level = mode == "--big-level";
  const bool variant_level = mode == "--many-ponds-variant";
  const int mode_args = big_level ? 1 : variant_level ? 2 : 0;
  if (argc != 2 + mode_args) return fail("expected one argument, OUT_DIR (see --help)");
  int variant = 0;
  if (variant_level) {
    const std::string text = argv[2];
    if (text.empty() || text.size() > 4 ||
        text.find_first_not_of("0123456789") != std::string::npos ||
        (variant = std::stoi(text)) < 1 || variant > 1000) {
      return fail("--many-ponds-variant: needs a whole number 1..1000");
    }
  }
  const std::string_view out_arg = argv[1 + mode_args];
  if (out_arg.empty()) return fail("OUT_DIR must not be empty");
  if (out_arg.front() == '-') return fail("unknown option " + std::string(out_arg));

  const std::filesystem::path out_dir(out_arg);
  std::vector<SampleLevel> levels;
  if (big_level) {
    levels = {{"big-valley", [] { return tarn::levelgen::make_big_valley(); }}};
  } else if (variant_level) {
    levels = {{"many-ponds-" + std::to_string(variant),
               [variant] { return tarn::levelgen::make_many_ponds(variant); }}};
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
      return fail(sample.folder + ": " + e.what());
    }
    if (tarn::Status saved = tarn::save_level(level, folder); !saved) {
      return fail(saved.error().message());
    }
    if (!level.props.empty()) {
      // The props' assets, in props/ beside level.json (the level refers to them by path).
      std::vector<tarn::levelgen::GeneratedAsset> assets;
      try {
        assets = tarn::levelgen::make_sample_prop_assets();
      } catch (const std::exception& e) {
        return fail(sample.folder + ": " + e.what());
      }
      std::error_code ec;
      std::filesystem::create_directories(folder / "props", ec);
      if (ec) return fail((folder / "props").string() + ": " + ec.message());
      tarn::FileTransaction transaction(folder / "props", tarn::FileTransaction::Backups::kNone);
      for (const tarn::levelgen::GeneratedAsset& asset : assets) {
        const std::string name = std::filesystem::path(asset.path).filename().string();
        if (tarn::Status staged = transaction.stage_bytes(name, asset.bytes); !staged) {
          return fail(staged.error().message());
        }
      }
      if (tarn::Status committed = transaction.commit(); !committed) {
        return fail(committed.error().message());
      }
    }
    std::cout << "wrote " << folder.string() << " (" << level.water.surfaces.size()
              << " surfaces)\n";
  }
  return 0;
}
