// LevelEditor's promise: an edit it accepts never makes a level that save_level refuses, and
// an edit it refuses leaves the level as it was. One table of edits, valid and invalid, each
// applied to a fresh editor; the rules are the level schema's (level_schema.h).

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "level/level_io.h"
#include "level/level_schema.h"
#include "level_fixture.h"
#include "model/level_editor.h"

namespace tarn::editor {
namespace {

using tarn::testing::ScratchDir;

// The small test level stretched over 2 km, so the simulation's cell budget is within reach of
// a cell-size edit or a stroke: the upper pond paints about 530 x 540 m.
Level base_level() {
  Level level = tarn::testing::make_small_level();
  level.terrain.size_m = {2000.0, 2000.0};
  return level;
}

Prop prop_at(double x_m, double z_m) {
  Prop p;
  p.asset = "props/boat.glb";
  p.position_m = {x_m, 1.0, z_m};
  return p;
}

struct EditCase {
  const char* name;
  bool accepted;
  std::function<bool(LevelEditor&)> edit;  // true when the editor says it changed the level
  std::function<void(LevelEditor&)> setup = [](LevelEditor&) {};
};

SimSettings sim_of(const LevelEditor& e, int id) {
  return e.level().water.find(id)->sim;
}

std::vector<EditCase> edit_cases() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with_prop = [](auto change) {
    return [change](LevelEditor& e) {
      Prop p = prop_at(300.0, 400.0);
      change(p);
      return e.add_prop(p) >= 0;
    };
  };
  auto with_sim = [](auto change) {
    return [change](LevelEditor& e) {
      SimSettings sim = sim_of(e, 1);
      change(sim);
      return e.set_sim(1, sim);
    };
  };
  auto paint_everything = [](LevelEditor& e) {
    e.select_surface(1);
    e.begin_stroke(BrushMode::kPaint, 1500.0);
    e.stroke_to({1000.0, 1000.0});
    return e.end_stroke();
  };
  return {
      // --- accepted ---
      {"set a surface level", true, [](LevelEditor& e) { return e.set_surface_level(1, 5.0); }},
      {"fog density", true,
       [](LevelEditor& e) {
         FogSettings fog = e.level().water.find(1)->fog;
         fog.density = 0.5;
         return e.set_fog(1, fog);
       }},
      {"a finer cell within the budget", true, with_sim([](SimSettings& s) { s.cell_m = 0.5; })},
      {"reflection scale", true,
       [](LevelEditor& e) {
         return e.set_reflection(1, ReflectionSettings{0.8, 2.0});
       }},
      {"captures per frame", true,
       [](LevelEditor& e) {
         ScheduleSettings s = e.level().schedule;
         s.captures_per_frame = 8;
         return e.set_schedule(s);
       }},
      {"fresnel exponent", true,
       [](LevelEditor& e) {
         RenderSettings r = e.level().render;
         r.fresnel_exponent = 4.0;
         return e.set_render(r);
       }},
      {"place a prop", true, with_prop([](Prop&) {})},
      {"place a prop on a path", true, with_prop([](Prop& p) {
         p.path.keys = {{0.0, {300.0, 1.0, 400.0}}, {5.0, {350.0, 1.0, 400.0}}};
       })},
      {"move a prop", true, [](LevelEditor& e) { return e.set_prop(0, prop_at(10.0, 12.0)); }},
      {"delete a prop", true, [](LevelEditor& e) { return e.delete_prop(0); }},
      {"add a surface", true, [](LevelEditor& e) { return e.add_surface(3.0) != 0; }},
      {"rename a surface", true, [](LevelEditor& e) { return e.rename_surface(1, "Mere"); }},
      {"delete a surface", true, [](LevelEditor& e) { return e.delete_surface(7); }},
      {"paint a stroke", true,
       [](LevelEditor& e) {
         e.begin_stroke(BrushMode::kPaint, 200.0);
         e.stroke_to({1000.0, 1000.0});
         return e.end_stroke();
       }},
      {"paint the whole terrain at 1 m cells", true, paint_everything},

      // --- refused: props ---
      {"prop asset leaving the folder", false, with_prop([](Prop& p) { p.asset = "../x.glb"; })},
      {"prop asset absolute", false, with_prop([](Prop& p) { p.asset = "/tmp/x.glb"; })},
      {"prop asset with a newline", false, with_prop([](Prop& p) { p.asset = "a\nb.glb"; })},
      {"prop density below 1", false, with_prop([](Prop& p) { p.density_kg_m3 = 0.5; })},
      {"prop density above 20000", false, with_prop([](Prop& p) { p.density_kg_m3 = 30000.0; })},
      {"prop scale 1e9", false, with_prop([](Prop& p) { p.scale = 1e9; })},
      {"prop yaw 1e39", false, with_prop([](Prop& p) { p.yaw_deg = 1e39; })},
      {"prop position NaN", false, with_prop([nan](Prop& p) { p.position_m.y = nan; })},
      {"path keys out of order", false, with_prop([](Prop& p) {
         p.path.keys = {{5.0, {300.0, 1.0, 400.0}}, {1.0, {350.0, 1.0, 400.0}}};
       })},
      {"path key time NaN", false, with_prop([nan](Prop& p) {
         p.path.keys = {{0.0, {300.0, 1.0, 400.0}}, {nan, {350.0, 1.0, 400.0}}};
       })},
      {"path key times at the edges of double", false, with_prop([](Prop& p) {
         p.path.loop = true;
         p.path.keys = {{-1.7e308, {300.0, 1.0, 400.0}}, {1.7e308, {300.0, 1.0, 400.0}}};
       })},
      {"looping path that does not close", false, with_prop([](Prop& p) {
         p.path.loop = true;
         p.path.keys = {{0.0, {300.0, 1.0, 400.0}}, {5.0, {350.0, 1.0, 400.0}}};
       })},
      {"move a prop out of the folder", false,
       [](LevelEditor& e) {
         Prop p = e.level().props[0];
         p.asset = "../../etc/passwd";
         return e.set_prop(0, p);
       }},

      // --- refused: surfaces ---
      {"surface level 1e9", false, [](LevelEditor& e) { return e.set_surface_level(1, 1e9); }},
      {"fog density 100", false,
       [](LevelEditor& e) {
         FogSettings fog = e.level().water.find(1)->fog;
         fog.density = 100.0;
         return e.set_fog(1, fog);
       }},
      {"wave speed 1e9", false, with_sim([](SimSettings& s) { s.wave_speed = 1e9; })},
      {"cell 0.0034", false, with_sim([](SimSettings& s) { s.cell_m = 0.0034; })},
      {"damping 0", false, with_sim([](SimSettings& s) { s.damping = 0.0; })},
      {"a finer cell over the budget", false, with_sim([](SimSettings& s) { s.cell_m = 0.1; })},
      {"reflection importance 1e308", false,
       [](LevelEditor& e) {
         return e.set_reflection(1, ReflectionSettings{0.5, 1e308});
       }},
      {"add a surface at 1e9 m", false, [](LevelEditor& e) { return e.add_surface(1e9) != 0; }},
      {"add a surface past the count limit", false,
       [](LevelEditor& e) { return e.add_surface(1.0) != 0; },
       [](LevelEditor& e) {
         while (e.level().water.surfaces.size() < static_cast<size_t>(schema::kMaxSurfaces))
           ASSERT_NE(e.add_surface(1.0), 0);
       }},
      {"paint the whole terrain at fine cells", false, paint_everything,
       [](LevelEditor& e) {
         SimSettings sim = sim_of(e, 1);
         sim.cell_m = 0.45;  // fine for the pond as painted, over the budget for 2 km
         ASSERT_TRUE(e.set_sim(1, sim));
       }},

      // --- refused: schedule and render ---
      {"captures per frame 65", false,
       [](LevelEditor& e) {
         ScheduleSettings s = e.level().schedule;
         s.captures_per_frame = 65;
         return e.set_schedule(s);
       }},
      {"schedule weight 1e308", false,
       [](LevelEditor& e) {
         ScheduleSettings s = e.level().schedule;
         s.weights.distance = 1e308;
         return e.set_schedule(s);
       }},
      {"negative budget", false,
       [](LevelEditor& e) {
         ScheduleSettings s = e.level().schedule;
         s.budget_ms = -1.0;
         return e.set_schedule(s);
       }},
      {"distortion 1", false,
       [](LevelEditor& e) {
         RenderSettings r = e.level().render;
         r.distortion = 1.0;
         return e.set_render(r);
       }},
  };
}

TEST(EditorEditsSave, EveryAcceptedEditSavesAndEveryRefusedOneChangesNothing) {
  ASSERT_TRUE(validate_level(base_level(), "level.json").ok());
  for (const EditCase& c : edit_cases()) {
    SCOPED_TRACE(c.name);
    LevelEditor editor(base_level());
    c.setup(editor);
    const Level before = editor.level();
    const bool changed = c.edit(editor);
    EXPECT_EQ(changed, c.accepted);
    if (changed) {
      ScratchDir dir;
      const Status saved = save_level(editor.level(), dir.path());
      EXPECT_TRUE(saved.ok()) << saved.error().message();
    } else {
      EXPECT_TRUE(editor.level() == before) << "a refused edit changed the level";
    }
  }
}

}  // namespace
}  // namespace tarn::editor
