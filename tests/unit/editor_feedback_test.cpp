// Issue 15's "an editor a level designer trusts", the model's part: undo steps name what they
// changed, typed values outside a control's range are clamped with a message that says so, the
// stability hint shows the real numbers, status lines go when their cause ends, and the terrain
// view's default contour interval follows the height range.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "level/surface_settings.h"
#include "level_fixture.h"
#include "model/controls.h"
#include "model/level_editor.h"
#include "model/terrain_view.h"
#include "ui/status_line.h"

namespace tarn::editor {
namespace {

using tarn::testing::grid_level;

// --- Undo names what it undid --------------------------------------------------------------

TEST(EditorUndoNames, EveryStepNamesItsSurfaceOrProp) {
  LevelEditor editor(grid_level(64, 64, 0.5));
  ASSERT_TRUE(editor.rename_surface(1, "North lake"));
  EXPECT_EQ(editor.undo_label(), "Rename surface (A to North lake)");
  ASSERT_TRUE(editor.set_surface_level(1, 3.5));
  EXPECT_EQ(editor.undo_label(), "Set level (North lake)");
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.redo_label(), "Set level (North lake)");
  ASSERT_TRUE(editor.redo());

  WaterSurface surface = *editor.level().water.find(1);
  surface.fog.density = 0.5;
  ASSERT_TRUE(editor.set_fog(1, surface.fog));
  EXPECT_EQ(editor.undo_label(), "Edit fog (North lake)");
  surface.sim.damping = 0.9;
  ASSERT_TRUE(editor.set_sim(1, surface.sim));
  EXPECT_EQ(editor.undo_label(), "Edit simulation (North lake)");
  surface.reflection.importance = 2.0;
  ASSERT_TRUE(editor.set_reflection(1, surface.reflection));
  EXPECT_EQ(editor.undo_label(), "Edit reflection (North lake)");

  ASSERT_TRUE(editor.select_surface(2));
  editor.begin_stroke(BrushMode::kPaint, 2.0);
  editor.stroke_to({20.0, 20.0});
  EXPECT_EQ(editor.undo_label(), "Paint (B)");  // also while the stroke runs
  ASSERT_TRUE(editor.end_stroke());
  EXPECT_EQ(editor.undo_label(), "Paint (B)");
  editor.begin_stroke(BrushMode::kErase, 1.0);
  editor.stroke_to({20.0, 20.0});
  ASSERT_TRUE(editor.end_stroke());
  EXPECT_EQ(editor.undo_label(), "Erase (B)");
  EXPECT_GT(editor.flood_fill({20.0, 20.0}, 1.0), 0u);
  EXPECT_EQ(editor.undo_label(), "Fill (B)");

  const int added = editor.add_surface(2.0);
  ASSERT_NE(added, 0);
  EXPECT_EQ(editor.undo_label(), "New surface (Water " + std::to_string(added) + ")");
  ASSERT_TRUE(editor.delete_surface(added));
  EXPECT_EQ(editor.undo_label(), "Delete surface (Water " + std::to_string(added) + ")");
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ(editor.redo_label(), "Delete surface (Water " + std::to_string(added) + ")");

  Prop crate;
  crate.asset = "props/crate.glb";
  crate.position_m = {10.0, 0.0, 10.0};
  ASSERT_EQ(editor.add_prop(crate), 0);
  EXPECT_EQ(editor.undo_label(), "Place prop (crate.glb)");
  crate.yaw_deg = 30.0;
  ASSERT_TRUE(editor.set_prop(0, crate));
  EXPECT_EQ(editor.undo_label(), "Edit prop (crate.glb)");
  ASSERT_TRUE(editor.delete_prop(0));
  EXPECT_EQ(editor.undo_label(), "Delete prop (crate.glb)");
}

// --- Controls: one table, tooltips from it, clamping says so -------------------------------

TEST(EditorControls, SurfaceControlsTakeUnitAndRangeFromTheSchemasSurfaceTable) {
  std::set<ControlId> seen;
  for (const Control& c : controls()) {
    EXPECT_EQ(&control(c.id), &c);
    EXPECT_TRUE(seen.insert(c.id).second);
    ASSERT_NE(c.range, nullptr) << c.label;
    EXPECT_FALSE(c.help.empty()) << c.label;
    if (c.surface_key.empty()) continue;
    bool found = false;
    for (const schema::SurfaceSetting& setting : schema::surface_settings()) {
      if (c.surface_key != setting.key) continue;
      found = true;
      EXPECT_EQ(c.range, setting.range) << c.label;
      EXPECT_EQ(c.unit, std::string_view(setting.unit)) << c.label;
    }
    EXPECT_TRUE(found) << c.surface_key;
  }
  const Control& wave_speed = control(ControlId::kWaveSpeed);
  EXPECT_EQ(wave_speed.range, &schema::kWaveSpeedRangeMPerS);
  EXPECT_EQ(control_label(wave_speed), "Wave speed (m/s)");
  EXPECT_EQ(control_tooltip(wave_speed), "m/s, 0.01 to 100. How fast waves travel, c");
  EXPECT_EQ(control_tooltip(control(ControlId::kDamping)).substr(0, 27),
            "per step, above 0 to 1. The");
}

TEST(EditorControls, ATypedValueOutsideTheRangeIsClampedAndTheMessageSaysSo) {
  const Control& wave_speed = control(ControlId::kWaveSpeed);
  LimitedValue above = limit_typed_value(wave_speed, 150.0, 5.0);
  EXPECT_EQ(above.value, 100.0);
  EXPECT_EQ(above.message, "Wave speed 150 m/s is above its limit 100 m/s: set to 100");
  LimitedValue below = limit_typed_value(wave_speed, 0.0, 5.0);
  EXPECT_EQ(below.value, 0.01);
  EXPECT_EQ(below.message, "Wave speed 0 m/s is below its limit 0.01 m/s: set to 0.01");
  LimitedValue inside = limit_typed_value(wave_speed, 42.5, 5.0);
  EXPECT_EQ(inside.value, 42.5);
  EXPECT_TRUE(inside.message.empty());
  // A range that excludes its minimum rests one shown decimal above it.
  LimitedValue damping = limit_typed_value(control(ControlId::kDamping), -1.0, 0.99);
  EXPECT_EQ(damping.value, 0.0001);
  EXPECT_EQ(damping.message, "Damping -1 per step must be above 0 per step: set to 0.0001");
  // NaN is never taken: the value before the edit stays.
  LimitedValue nan = limit_typed_value(wave_speed, std::nan(""), 5.0);
  EXPECT_EQ(nan.value, 5.0);
  EXPECT_EQ(nan.message, "Wave speed: not a number, kept 5 m/s");
}

TEST(EditorControls, TheStabilityHintShowsTheRealNumbers) {
  SimSettings calm;
  calm.wave_speed = 5.0;
  calm.cell_m = 2.0;
  EXPECT_EQ(stability_hint(calm, 1.0 / 60.0),
            "c*dt/h = 5 m/s * 0.0167 s / 2 m = 0.04 <= 0.70: stable in one step");
  SimSettings fast;
  fast.wave_speed = 100.0;
  fast.cell_m = 1.0;
  // 100 / 60 = 1.67 > 0.7: ceil(1.67 / 0.7) = 3 sub-steps.
  EXPECT_EQ(stability_hint(fast, 1.0 / 60.0),
            "c*dt/h = 100 m/s * 0.0167 s / 1 m = 1.67 > 0.70: split into 3 sub-steps");
}

// --- Status lines go when their cause ends -------------------------------------------------

TEST(EditorStatusLine, AMessageWithACauseGoesWhenTheCauseEnds) {
  StatusLine status;
  status.show_while("tarn-viewer playing levels/pool", StatusCause::kViewerPlaying);
  status.update({.viewer_playing = true});
  EXPECT_EQ(status.text(), "tarn-viewer playing levels/pool");
  status.update({});  // the viewer exited
  EXPECT_EQ(status.text(), "");

  status.show_while("click the terrain where the new surface goes", StatusCause::kPlacingSurface);
  status.update({.viewer_playing = true, .placing_surface = true});
  EXPECT_FALSE(status.text().empty());
  status.update({.viewer_playing = true});  // Esc, or the button pressed again
  EXPECT_EQ(status.text(), "");

  // An event's message stays whatever ends.
  status.show("undid Paint (Pond 3)");
  status.update({});
  EXPECT_EQ(status.text(), "undid Paint (Pond 3)");
  // A newer message replaces a message with a cause, and then the cause no longer matters.
  status.show_while("dragging the level", StatusCause::kLevelDrag);
  status.show("error: something");
  status.update({});
  EXPECT_TRUE(status.is_error());
}

// --- Terrain view ----------------------------------------------------------------------------

TEST(EditorTerrainView, TheDefaultContourIntervalIsARoundNumberForAboutTwentyFiveLines) {
  EXPECT_EQ(default_contour_interval_m({0.0, 80.0}), 5.0);     // 80 / 25 = 3.2 -> 5
  EXPECT_EQ(default_contour_interval_m({10.0, 30.0}), 1.0);    // 0.8 -> 1
  EXPECT_EQ(default_contour_interval_m({0.0, 1000.0}), 50.0);  // 40 -> 50
  EXPECT_EQ(default_contour_interval_m({0.0, 2.0}), 0.1);      // 0.08 -> 0.1
  EXPECT_EQ(default_contour_interval_m({5.0, 5.0}), 1.0);      // flat
  EXPECT_EQ(default_contour_interval_m({0.0, 40000.0}), kContourIntervalRangeM.max);
}

}  // namespace
}  // namespace tarn::editor
