// libFuzzer harness: level.json parsing and validation (load_level). Each input is written as
// level.json into a scratch folder that also holds a valid 16x12 heightmap and mask (the unit
// tests' small level, terrain.png and water.png, written once), and the folder is loaded.
// Beyond "no crash, no hang, no leak" (the sanitizers and libFuzzer's limits), it checks the
// contract: a refusal is one line, and an accepted level's canonical text loads back as the
// same level.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "level/level_io.h"
#include "level_fixture.h"

namespace {

namespace fs = std::filesystem;

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The harness's own folders, made on the first input, named after the pid and removed at exit.
struct Folders {
  fs::path input;      // level.json from the fuzzer beside the fixture's images
  fs::path roundtrip;  // an accepted level's canonical text beside the same images
};

const Folders& folders() {
  static const Folders made = [] {
    const fs::path root =
        fs::temp_directory_path() / ("tarn-fuzz-level-json-" + std::to_string(::getpid()));
    Folders f{root / "input", root / "roundtrip"};
    static fs::path removed_at_exit = root;
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(removed_at_exit, ignored);
    });
    for (const fs::path& folder : {f.input, f.roundtrip}) {
      fs::remove_all(folder);
      if (!tarn::save_level(tarn::testing::make_small_level(), folder,
                            tarn::FileTransaction::Backups::kNone)) {
        std::abort();
      }
    }
    return f;
  }();
  return made;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Folders& f = folders();
  write(f.input / "level.json", std::string(reinterpret_cast<const char*>(data), size));
  auto loaded = tarn::load_level(f.input);
  if (!loaded) {
    if (loaded.error().message().find('\n') != std::string::npos) std::abort();  // one line
    return 0;
  }
  // Accepted: its canonical text is accepted too and gives the same level. (Image names are
  // the fixture's, inside the folder; the round-trip folder holds the same files.)
  write(f.roundtrip / "level.json", tarn::level_to_json_text(loaded->level));
  auto again = tarn::load_level(f.roundtrip);
  if (!again || !(again->level == loaded->level)) std::abort();
  return 0;
}
