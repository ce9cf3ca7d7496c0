#include "level_fixture.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tarn::testing {

namespace fs = std::filesystem;

ScratchDir::ScratchDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("tarn-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ignored);
  fs::remove_all(path_, ignored);
}

Level make_small_level() {
  Level level;
  level.name = "Small";
  level.terrain.size_m = {30.0, 22.0};
  level.terrain.height_m = {-2.0, 10.0};
  Heightmap& map = level.terrain.heightmap;
  map.width = 16;
  map.height = 12;
  map.format = SampleFormat::kUint16;
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      // Exactly representable in 16 bits, so a save/load round trip is exact.
      map.values.push_back(static_cast<float>((i * 977 + j * 3001) % 65536) / 65535.0f);
    }
  }
  WaterMask& mask = level.water.mask;
  mask.width = map.width;
  mask.height = map.height;
  mask.ids.assign(static_cast<size_t>(mask.width) * mask.height, 0);
  for (int j = 2; j < 6; ++j) {
    for (int i = 3; i < 8; ++i)
      mask.ids[static_cast<size_t>(j) * mask.width + i] = 1;
  }
  mask.ids[static_cast<size_t>(9) * mask.width + 12] = 7;

  WaterSurface upper;
  upper.id = 1;
  upper.name = "Upper pond";
  upper.level_m = 4.25;
  WaterSurface lower;
  lower.id = 7;
  lower.name = "Lower pond";
  lower.level_m = 1.1;
  lower.fog.color = {0.1, 0.3, 0.2};
  lower.sim.model = SimModel::kColumns;
  level.water.surfaces = {upper, lower};

  level.props.push_back(Prop{"props/rock.glb", {3.0, 1.0, 4.0}, 30.0, 1.5, false, true});
  level.schedule.policy = SchedulePolicy::kRoundRobin;
  level.schedule.captures_per_frame = 3;

  CameraPath path;
  path.keys = {CameraKey{0.0, {0.0, 20.0, 0.0}, {15.0, 0.0, 11.0}},
               CameraKey{4.0, {30.0, 20.0, 0.0}, {15.0, 0.0, 11.0}}};
  level.cameras["overview"] = path;
  return level;
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

Level grid_level(int w, int h, double spacing_m, float height_value) {
  Level level;
  level.name = "Grid";
  level.terrain.size_m = {(w - 1) * spacing_m, (h - 1) * spacing_m};
  level.terrain.height_m = {0.0, 100.0};
  Heightmap& map = level.terrain.heightmap;
  map.width = w;
  map.height = h;
  map.format = SampleFormat::kUint16;
  map.values.assign(static_cast<size_t>(w) * h, height_value);
  WaterMask& mask = level.water.mask;
  mask.width = w;
  mask.height = h;
  mask.ids.assign(static_cast<size_t>(w) * h, 0);
  WaterSurface a;
  a.id = 1;
  a.name = "A";
  a.level_m = 10.0;
  WaterSurface b;
  b.id = 2;
  b.name = "B";
  b.level_m = 20.0;
  level.water.surfaces = {a, b};
  return level;
}

}  // namespace tarn::testing
