// A random-operation property test of the editor model (issue 14): from a fixed seed, a random
// sequence of edits (paint and erase strokes, cancelled strokes, fills, new, renamed and
// deleted surfaces, surface levels, fog, simulation and reflection settings with slider-style
// coalescing, schedule, render settings, the level name, props added, moved and deleted, and
// undo and redo in the middle), then undo until nothing is left must give back the original
// level byte for byte as saved (level.json and both images), and redo until nothing is left
// the edited one. Runs under ASan + UBSan with the other unit tests (make test-asan).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "level/atomic_file.h"
#include "level/level_io.h"
#include "level_fixture.h"
#include "model/level_editor.h"

namespace fs = std::filesystem;
using tarn::Level;
using tarn::editor::BrushMode;
using tarn::editor::LevelEditor;

namespace {

// Every file of the level as saved into a fresh folder: name -> bytes.
std::map<std::string, std::string> saved_bytes(const Level& level, const fs::path& folder) {
  fs::remove_all(folder);
  const tarn::Status saved = tarn::save_level(level, folder, tarn::FileTransaction::Backups::kNone);
  EXPECT_TRUE(saved) << (saved ? "" : saved.error().message());
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    auto bytes = tarn::read_file(entry.path());
    EXPECT_TRUE(bytes);
    files[entry.path().filename().string()] = bytes ? *bytes : std::string();
  }
  return files;
}

class RandomEdits {
 public:
  RandomEdits(LevelEditor& editor, uint32_t seed) : editor_(editor), random_(seed) {}

  // One random operation; returns its name (for the failure message).
  std::string step() {
    switch (pick(16)) {
      case 0:
      case 1:
      case 2:
        return stroke(BrushMode::kPaint);
      case 3:
        return stroke(BrushMode::kErase);
      case 4: {
        const tarn::WaterSurface* s = editor_.selected_surface();
        if (pick(2) == 0) {
          editor_.fill_to_spill(point(), pick(2) == 0);
          return "fill to spill";
        }
        editor_.flood_fill(point(), (s ? s->level_m : 20.0) + uniform(-5.0, 5.0));
        return "fill";
      }
      case 5:
        editor_.add_surface_at(point(), uniform(0.0, 5.0));
        return "add surface";
      case 6:
        editor_.select_surface(surface_id());
        return "select";
      case 7:
        if (pick(4) == 0)
          editor_.delete_surface(surface_id());
        else
          editor_.rename_surface(surface_id(), "Lake " + std::to_string(pick(100)));
        return "delete or rename surface";
      case 8:
        return surface_settings();
      case 9: {
        tarn::ScheduleSettings schedule = editor_.level().schedule;
        schedule.captures_per_frame = 1 + pick(8);
        schedule.budget_ms = uniform(0.0, 4.0);
        schedule.weights.distance = uniform(0.0, 3.0);
        schedule.interpolate = pick(2) == 0;
        schedule.policy = tarn::kSchedulePolicies[pick(4)];
        editor_.set_schedule(schedule, pick(2) == 0);
        return "schedule";
      }
      case 10: {
        tarn::RenderSettings render = editor_.level().render;
        render.effects.fog = pick(2) == 0;
        render.effects.reflection = pick(2) == 0;
        render.fresnel_exponent = uniform(1.0, 8.0);
        render.distortion = uniform(0.0, 0.1);
        editor_.set_render(render, pick(2) == 0);
        return "render";
      }
      case 11:
        editor_.set_level_name("Level " + std::to_string(pick(100)));
        return "level name";
      case 12:
        return props();
      case 13:
      case 14:
        for (int k = pick(4); k >= 0; --k)
          editor_.undo();
        return "undo";
      default:
        for (int k = pick(4); k >= 0; --k)
          editor_.redo();
        return "redo";
    }
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  double uniform(double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(random_);
  }
  // A world point on the terrain, or a little off it.
  glm::dvec2 point() {
    const glm::dvec2 size = editor_.level().terrain.size_m;
    return {uniform(-0.1, 1.1) * size.x, uniform(-0.1, 1.1) * size.y};
  }
  int surface_id() {
    const auto& surfaces = editor_.level().water.surfaces;
    if (surfaces.empty() || pick(8) == 0) return 1 + pick(5);  // sometimes one that is not there
    return surfaces[static_cast<size_t>(pick(static_cast<int>(surfaces.size())))].id;
  }
  std::string stroke(BrushMode mode) {
    const double spacing = editor_.level().terrain.size_m.x / 16.0;
    editor_.begin_stroke(mode, uniform(0.3, 3.0) * spacing);
    for (int k = 1 + pick(6); k > 0; --k)
      editor_.stroke_to(point());
    if (pick(8) == 0) {
      editor_.cancel_stroke();
      return "cancelled stroke";
    }
    if (pick(8) == 0) return "stroke left open for the next edit to end";
    editor_.end_stroke();
    return mode == BrushMode::kPaint ? "paint" : "erase";
  }
  std::string surface_settings() {
    const int id = surface_id();
    const tarn::WaterSurface* s = editor_.level().water.find(id);
    if (!s) return "settings of a missing surface";
    const bool coalesce = pick(2) == 0;  // a slider drag's later changes
    switch (pick(4)) {
      case 0:
        editor_.set_surface_level(id, s->level_m + uniform(-3.0, 3.0), coalesce);
        return "surface level";
      case 1: {
        tarn::FogSettings fog = s->fog;
        fog.color = {uniform(0.0, 1.0), uniform(0.0, 1.0), uniform(0.0, 1.0)};
        fog.density = uniform(0.0, 2.0);
        editor_.set_fog(id, fog, coalesce);
        return "fog";
      }
      case 2: {
        tarn::SimSettings sim = s->sim;
        sim.wave_speed = uniform(0.5, 20.0);
        sim.damping = uniform(0.9, 1.0);
        sim.cell_m = uniform(0.5, 4.0);
        sim.model = pick(2) == 0 ? tarn::SimModel::kWave : tarn::SimModel::kColumns;
        editor_.set_sim(id, sim, coalesce);
        return "simulation";
      }
      default: {
        tarn::ReflectionSettings reflection = s->reflection;
        reflection.scale = uniform(0.1, 1.0);
        reflection.importance = uniform(0.0, 4.0);
        editor_.set_reflection(id, reflection, coalesce);
        return "reflection";
      }
    }
  }
  std::string props() {
    const size_t count = editor_.level().props.size();
    const glm::dvec2 p = point();
    if (count == 0 || pick(3) == 0) {
      tarn::Prop prop;
      prop.asset = pick(2) == 0 ? "props/rock.glb" : "props/boat.gltf";
      prop.position_m = {p.x, uniform(0.0, 40.0), p.y};
      prop.yaw_deg = uniform(-180.0, 180.0);
      prop.scale = uniform(0.5, 3.0);
      prop.floating = pick(2) == 0;
      editor_.add_prop(prop);
      return "add prop";
    }
    const size_t index = static_cast<size_t>(pick(static_cast<int>(count)));
    if (pick(4) == 0) {
      editor_.delete_prop(index);
      return "delete prop";
    }
    tarn::Prop moved = editor_.level().props[index];
    moved.position_m = {p.x, moved.position_m.y, p.y};
    moved.yaw_deg = uniform(-180.0, 180.0);
    moved.obstacle = pick(2) == 0;
    editor_.set_prop(index, moved, pick(2) == 0);
    return "move prop";
  }

  LevelEditor& editor_;
  std::mt19937 random_;
};

}  // namespace

TEST(EditorModelProperty, AnyEditsThenFullUndoGiveTheOriginalBytesAndFullRedoTheEdited) {
  tarn::testing::ScratchDir scratch;
  const Level original = tarn::testing::make_small_level();
  const auto original_bytes = saved_bytes(original, scratch / "original");
  constexpr int kSeeds = 60;
  constexpr int kOperations = 40;
  for (uint32_t seed = 1; seed <= kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    LevelEditor editor(original);
    RandomEdits edits(editor, seed);
    std::string done;
    for (int k = 0; k < kOperations; ++k)
      done += edits.step() + ", ";
    SCOPED_TRACE("operations: " + done);
    editor.end_stroke();  // a stroke the sequence left open is part of the edits
    const Level edited = editor.level();
    const auto edited_bytes = saved_bytes(edited, scratch / "edited");

    int undos = 0;
    while (editor.undo())
      ++undos;
    EXPECT_FALSE(editor.can_undo());
    EXPECT_EQ(saved_bytes(editor.level(), scratch / "undone"), original_bytes)
        << "after " << undos << " undo(s)";
    EXPECT_TRUE(editor.level() == original);

    // Redo as many steps as were undone (the sequence may have left steps to redo of its own,
    // past the edited state).
    int redos = 0;
    while (redos < undos && editor.redo())
      ++redos;
    EXPECT_EQ(redos, undos);
    EXPECT_EQ(saved_bytes(editor.level(), scratch / "redone"), edited_bytes)
        << "after " << redos << " redo(s)";
    EXPECT_TRUE(editor.level() == edited);
    if (::testing::Test::HasFailure()) break;  // one seed's report is enough to debug
  }
}

// The property above could pass with a sequence that changed nothing: the edits it makes must
// actually change the level (the test would be empty otherwise).
TEST(EditorModelProperty, TheRandomEditsChangeTheLevel) {
  const Level original = tarn::testing::make_small_level();
  int changed = 0;
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    LevelEditor editor(original);
    RandomEdits edits(editor, seed);
    for (int k = 0; k < 40; ++k)
      edits.step();
    editor.end_stroke();
    if (!(editor.level() == original)) ++changed;
  }
  EXPECT_GE(changed, 9);
}
