// tarn-levelgen OUT_DIR: writes the sample levels OUT_DIR/twin-lakes and OUT_DIR/terraces.
// `make levels` runs it on levels/; the committed images there are its output.
// tarn-levelgen --big-level OUT_DIR: writes only the big level OUT_DIR/big-valley (not
// committed: `make big-level` makes build/levels/big-valley).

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
    "usage: tarn-levelgen [--big-level] OUT_DIR\n"
    "\n"
    "Writes the deterministic sample levels OUT_DIR/twin-lakes and OUT_DIR/terraces\n"
    "(level.json, terrain.png, water.png). Existing files are replaced atomically and kept\n"
    "as <name>.bak.\n"
    "\n"
    "options:\n"
    "  --big-level  write only the big level OUT_DIR/big-valley instead (4097² samples,\n"
    "               138 surfaces; about 40 MB, generated at build time, not committed)\n"
    "  -h, --help   print this help and exit\n";

struct SampleLevel {
  const char* folder;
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
  const bool big_level = argc > 1 && std::string_view(argv[1]) == "--big-level";
  if (argc != (big_level ? 3 : 2)) return fail("expected one argument, OUT_DIR (see --help)");
  const std::string_view out_arg = argv[big_level ? 2 : 1];
  if (out_arg.empty()) return fail("OUT_DIR must not be empty");
  if (out_arg.front() == '-') return fail("unknown option " + std::string(out_arg));

  const std::filesystem::path out_dir(out_arg);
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
      return fail(std::string(sample.folder) + ": " + e.what());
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
        return fail(std::string(sample.folder) + ": " + e.what());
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
