#pragma once
// Small levels built in memory and written to scratch folders, shared by the level tests.

#include <filesystem>
#include <string>

#include "level/level.h"

namespace tarn::testing {

// A scratch folder under the system temp dir, removed with everything in it on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// A flat w x h-sample level, spacing_m apart, every height value height_value of its 0..100 m
// range, nothing painted, surfaces A (id 1) at 10 m and B (id 2) at 20 m.
Level grid_level(int w, int h, double spacing_m, float height_value = 0.0f);

// A 16x12-sample level with two surfaces painted into its mask and one camera path.
Level make_small_level();

// Writes text to a file (for hand-made broken inputs).
void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);

}  // namespace tarn::testing
