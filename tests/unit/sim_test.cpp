// The height-field simulation: both models, pinned cells and shores, stability and
// sub-stepping, threads, read-back and disturbances.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "level/level_io.h"
#include "level/level_schema.h"
#include "sim/disturbances.h"
#include "sim/height_field.h"
#include "sim/surface_domain.h"
#include "sim/thread_pool.h"

namespace tarn::sim {
namespace {

SimParams wave(float damping = 0.99f) {
  SimParams p;
  p.model = Model::kWave;
  p.damping = damping;
  return p;
}

HeightField make_field(int w, int h, const SimParams& p) {
  auto field = HeightField::create(w, h, p);
  EXPECT_TRUE(field.ok()) << field.error().message();
  return std::move(field).value();
}

float max_abs(std::span<const float> values) {
  float m = 0.0f;
  for (float v : values)
    m = std::max(m, std::abs(v));
  return m;
}

bool all_finite(std::span<const float> values) {
  for (float v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

TEST(SimParams, RefusesParametersThatCanNeverBeStable) {
  SimParams p = wave();
  EXPECT_TRUE(validate(p).ok());
  auto refused = [](SimParams q, const char* field) {
    Status s = validate(q);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().place, std::string("sim.") + field);
  };
  p.wave_speed = 0.0f;
  refused(p, "wave_speed");
  p = wave();
  p.wave_speed = std::nanf("");
  refused(p, "wave_speed");
  p = wave();
  p.cell_m = -1.0f;
  refused(p, "cell_m");
  p = wave();
  p.damping = 1.01f;
  refused(p, "damping");
  p.damping = 0.0f;
  refused(p, "damping");
  p.damping = std::numeric_limits<float>::infinity();
  refused(p, "damping");
  EXPECT_FALSE(HeightField::create(8, 8, p).ok());
}

TEST(WaveModel, EnergyFallsWithDamping) {
  HeightField field = make_field(64, 64, wave(0.99f));
  field.add_drop({64.0f, 64.0f}, 8.0f, 0.5f);
  double last = field.energy();
  for (int s = 0; s < 10; ++s) {
    for (int k = 0; k < 20; ++k)
      field.step(0.016);
    const double now = field.energy();
    EXPECT_LT(now, last) << "after " << (s + 1) * 20 << " steps";
    last = now;
  }
}

TEST(WaveModel, EnergyIsNearlyConservedWithoutDamping) {
  HeightField field = make_field(64, 64, wave(1.0f));
  field.add_drop({64.0f, 64.0f}, 8.0f, 0.5f);
  field.step(0.016);  // let kinetic and potential energy both exist
  const double start = field.energy();
  for (int k = 0; k < 400; ++k) {
    field.step(0.016);
    EXPECT_NEAR(field.energy(), start, 0.03 * start) << "step " << k;
  }
}

TEST(WaveModel, ACentredImpulseStaysSymmetric) {
  constexpr int n = 41;
  HeightField field = make_field(n, n, wave());
  field.add_impulse(n / 2, n / 2, 1.0f);
  for (int k = 0; k < 150; ++k)
    field.step(0.05);
  const auto u = field.heights();
  const float scale = max_abs(u);
  ASSERT_GT(scale, 1e-4f);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float here = u[static_cast<size_t>(j) * n + i];
      EXPECT_NEAR(here, u[static_cast<size_t>(j) * n + (n - 1 - i)], 1e-5f * scale);
      EXPECT_NEAR(here, u[static_cast<size_t>(n - 1 - j) * n + i], 1e-5f * scale);
      EXPECT_NEAR(here, u[static_cast<size_t>(i) * n + j], 1e-5f * scale);
    }
  }
}

TEST(WaveModel, PinnedCellsStayAtRest) {
  HeightField field = make_field(32, 32, wave());
  for (int j = 5; j < 27; ++j)
    field.set_pinned(16, j, true);
  field.add_drop({20.0f, 32.0f}, 6.0f, 1.0f);
  for (int k = 0; k < 300; ++k)
    field.step(0.05);
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      if (field.is_pinned(i, j)) {
        EXPECT_EQ(field.heights()[static_cast<size_t>(j) * 32 + i], 0.0f);
      }
    }
  }
}

TEST(WaveModel, APacketReflectsOffAPinnedWall) {
  // A wall across the whole grid at column 40: nothing passes it, and the wave that hits it
  // comes back: the left side then differs from the same run without the wall.
  SimParams p = wave(1.0f);
  HeightField walled = make_field(96, 48, p), open = make_field(96, 48, p);
  for (int j = 0; j < 48; ++j)
    walled.set_pinned(40, j, true);
  for (HeightField* f : {&walled, &open})
    f->add_drop({40.0f, 48.0f}, 6.0f, 1.0f);  // i = 20
  // c = 5 m/s, h = 2 m: the front reaches the wall (20 cells = 40 m) after ~8 s and is back
  // at the source after ~16 s.
  for (int k = 0; k < 1000; ++k) {
    walled.step(0.016);
    open.step(0.016);
  }
  float beyond = 0.0f, difference = 0.0f;
  for (int j = 1; j < 47; ++j) {
    for (int i = 41; i < 95; ++i)
      beyond = std::max(beyond, std::abs(walled.heights()[j * 96 + i]));
    for (int i = 1; i < 40; ++i) {
      difference =
          std::max(difference, std::abs(walled.heights()[j * 96 + i] - open.heights()[j * 96 + i]));
    }
  }
  EXPECT_EQ(beyond, 0.0f);
  EXPECT_GT(difference, 0.02f);
}

TEST(WaveModel, DoesNotBlowUpNearTheStabilityEdge) {
  SimParams p = wave(1.0f);
  // Courant number 0.69: one step, no sub-steps, just inside the 9-point stencil's limit.
  const double dt = 0.69 * p.cell_m / p.wave_speed;
  HeightField field = make_field(48, 48, p);
  field.add_drop({48.0f, 48.0f}, 10.0f, 1.0f);
  for (int k = 0; k < 100000; ++k)
    field.step(dt);
  EXPECT_EQ(field.last_substeps(), 1);
  EXPECT_TRUE(all_finite(field.heights()));
  EXPECT_LT(max_abs(field.heights()), 2.0f);
}

TEST(WaveModel, SubStepsWhenTheStepIsTooLong) {
  SimParams p = wave(1.0f);
  const double dt = 1.5 * p.cell_m / p.wave_speed;  // dt >= h / c: unstable as one step
  HeightField long_steps = make_field(48, 48, p), short_steps = make_field(48, 48, p);
  for (HeightField* f : {&long_steps, &short_steps})
    f->add_drop({48.0f, 48.0f}, 10.0f, 1.0f);
  for (int k = 0; k < 300; ++k) {
    long_steps.step(dt);
    for (int s = 0; s < 3; ++s)
      short_steps.step(dt / 3.0);
  }
  EXPECT_EQ(long_steps.last_substeps(), 3);
  EXPECT_EQ(short_steps.last_substeps(), 1);
  EXPECT_TRUE(all_finite(long_steps.heights()));
  for (size_t k = 0; k < long_steps.heights().size(); ++k) {
    ASSERT_EQ(long_steps.heights()[k], short_steps.heights()[k]) << k;
  }
}

// Issue 14's `wave_speed` 1e9: millions of sub-steps per frame. The level refuses that speed,
// and whatever reaches the step count (a dt of 1e30, NaN, a speed past the schema) is capped at
// kMaxSubsteps, so one frame does a bounded amount of work.
TEST(SubStepCap, EveryStepIsBoundedAndTheSchemasRangesStayUnderTheCap) {
  SimParams huge = wave();
  huge.wave_speed = 1.0e9f;
  huge.cell_m = 0.05f;
  ASSERT_FALSE(validate(huge).ok());  // the level and the editor refuse it by this check
  EXPECT_FALSE(HeightField::create(8, 8, huge).ok());
  // 1e9 m/s over 5 cm cells for a 1/60 s frame would need 4.8e8 sub-steps.
  EXPECT_EQ(substeps_for(huge, 1.0 / 60.0), kMaxSubsteps);
  for (double dt_s : {1.0e30, std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::quiet_NaN(), -1.0, 0.0}) {
    const int n = substeps_for(huge, dt_s);
    EXPECT_GE(n, 1) << dt_s;
    EXPECT_LE(n, kMaxSubsteps) << dt_s;
  }
  // The fastest waves over the finest cells the schema allows: 48 sub-steps for a 1/60 s
  // frame (level_schema.h), 2858 for the longest step the tools take (1 s), both under the cap.
  SimParams fastest = wave();
  fastest.wave_speed = static_cast<float>(schema::kWaveSpeedRangeMPerS.max);
  fastest.cell_m = static_cast<float>(schema::kCellSizeRangeM.min);
  ASSERT_TRUE(validate(fastest).ok());
  EXPECT_EQ(substeps_for(fastest, 1.0 / 60.0), 48);
  HeightField field = make_field(8, 8, fastest);
  field.step(1.0);
  EXPECT_EQ(field.last_substeps(), 2858);
  field.step(1.0e6);  // past any tool's --dt: the cap, not 2.9e9 sub-steps
  EXPECT_EQ(field.last_substeps(), kMaxSubsteps);
}

TEST(WaveModel, ThreadsGiveTheSameResultBitForBit) {
  // The field without a pool steps first, before any pool exists, so a pool that changed the
  // calling thread's float mode (flush-to-zero) would show up as a difference.
  HeightField alone = make_field(200, 150, wave()), shared = make_field(200, 150, wave());
  for (HeightField* f : {&alone, &shared}) {
    f->add_drop({100.0f, 80.0f}, 9.0f, 0.7f);
    f->add_drop({300.0f, 200.0f}, 5.0f, -0.4f);
  }
  for (int k = 0; k < 200; ++k)
    alone.step(0.016);
  ThreadPool pool(3);
  for (int k = 0; k < 200; ++k)
    shared.step(0.016, &pool);
  for (size_t k = 0; k < alone.heights().size(); ++k) {
    ASSERT_EQ(alone.heights()[k], shared.heights()[k]) << k;
  }
}

TEST(WaveModel, ManyStepsInOneCallMatchSingleStepsBitForBit) {
  // The fused two-steps-per-sweep path against plain steps: with islands, threads, and an
  // odd number of sub-steps per step (the last one runs alone).
  for (int threads : {1, 2, 3}) {
    for (double dt : {0.016, 1.2 * 2.0 / 5.0}) {  // 1 and 2 sub-steps per step
      HeightField one = make_field(90, 70, wave()), many = make_field(90, 70, wave());
      for (HeightField* f : {&one, &many}) {
        for (int j = 20; j < 40; ++j)
          f->set_pinned(45, j, true);
        f->set_pinned(10, 10, true);
        f->add_drop({60.0f, 60.0f}, 9.0f, 0.7f);
        f->add_drop({140.0f, 100.0f}, 5.0f, -0.4f);
      }
      ThreadPool pool(threads);
      for (int k = 0; k < 37; ++k)
        one.step(dt, &pool);
      many.step_many(dt, 37, &pool);
      for (size_t k = 0; k < one.heights().size(); ++k) {
        ASSERT_EQ(one.heights()[k], many.heights()[k])
            << "threads " << threads << " dt " << dt << " cell " << k;
        ASSERT_EQ(one.velocities()[k], many.velocities()[k]) << k;
      }
    }
  }
}

TEST(ColumnsModel, StaysBoundedAndSettles) {
  SimParams p = wave();
  p.model = Model::kColumns;
  HeightField field = make_field(64, 64, p);
  field.add_drop({64.0f, 64.0f}, 8.0f, 1.0f);
  float peak_late = 0.0f;
  for (int k = 0; k < 6000; ++k) {
    field.step(0.016);
    ASSERT_LE(max_abs(field.heights()), 1.0f) << "step " << k;
    if (k >= 5900) peak_late = std::max(peak_late, max_abs(field.heights()));
  }
  EXPECT_TRUE(all_finite(field.heights()));
  EXPECT_LT(peak_late, 0.01f);
}

TEST(ColumnsModel, SpreadsWavesOutward) {
  SimParams p = wave();
  p.model = Model::kColumns;
  HeightField field = make_field(64, 64, p);
  field.add_drop({64.0f, 64.0f}, 4.0f, 1.0f);
  const auto far = [&] { return std::abs(field.height_at({64.0f + 30.0f, 64.0f})); };
  EXPECT_EQ(far(), 0.0f);
  float seen = 0.0f;
  for (int k = 0; k < 400; ++k) {
    field.step(0.016);
    seen = std::max(seen, far());
  }
  EXPECT_GT(seen, 1e-4f);
}

TEST(ReadBack, HeightIsBilinearAndNormalsFollowTheSlope) {
  SimParams p = wave();
  HeightField field = make_field(10, 10, p);  // cells 2 m apart, origin 0
  auto u = field.heights();
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i)
      u[static_cast<size_t>(j) * 10 + i] = 0.2f * static_cast<float>(i);  // 0.1 x
  }
  EXPECT_NEAR(field.height_at({5.0f, 7.0f}), 0.5f, 1e-6f);
  EXPECT_NEAR(field.height_at({11.3f, 3.0f}), 1.13f, 1e-5f);
  const glm::vec3 n = field.normal_at({9.0f, 9.0f});
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.1f, 1.0f, 0.0f));
  EXPECT_NEAR(n.x, expected.x, 1e-5f);
  EXPECT_NEAR(n.y, expected.y, 1e-5f);
  EXPECT_NEAR(n.z, 0.0f, 1e-6f);
  EXPECT_EQ(field.height_at({-5.0f, 3.0f}), 0.0f);  // outside: still water
}

TEST(SurfaceField, ALakeFromARealMaskReflectsOffItsShores) {
  auto loaded = load_level(TARN_SOURCE_DIR "/levels/twin-lakes");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message();
  const Level& level = loaded->level;
  const WaterSurface& lake = level.water.surfaces.at(0);
  auto made = make_surface_field(level, lake);
  ASSERT_TRUE(made.ok()) << made.error().message();
  HeightField field = std::move(made).value();
  field = [&] {
    // Undamped, so energy only leaves through the boundary, and pinned shores let none out.
    WaterSurface undamped = lake;
    undamped.sim.damping = 1.0;
    return std::move(make_surface_field(level, undamped)).value();
  }();

  // Free cells are exactly the painted, under-water ones; the ring is pinned.
  int free_cells = 0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      if (field.is_pinned(i, j)) continue;
      ++free_cells;
      ASSERT_TRUE(i > 0 && j > 0 && i < field.width() - 1 && j < field.height() - 1);
      const glm::vec2 p = field.origin_m() + glm::vec2(i, j) * field.params().cell_m;
      ASSERT_LT(level.terrain.height_at_m(p.x, p.y), lake.level_m);
    }
  }
  EXPECT_GT(free_cells, 500);

  // Drop a bump at a free cell near the middle of the lake and let it reach every shore.
  glm::vec2 centre{0.0f};
  int count = 0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      if (!field.is_pinned(i, j)) {
        centre += field.origin_m() + glm::vec2(i, j) * field.params().cell_m;
        ++count;
      }
    }
  }
  centre /= static_cast<float>(count);
  field.add_drop(centre, 6.0f, 0.5f);
  field.step(0.016);
  const double start = field.energy();
  ThreadPool pool(2);
  for (int k = 0; k < 3000; ++k)
    field.step(0.016, &pool);  // 48 s: many shore crossings
  EXPECT_GT(field.energy(), 0.8 * start) << "a shore that absorbed waves would drain energy";
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      if (field.is_pinned(i, j)) {
        ASSERT_EQ(field.heights()[static_cast<size_t>(j) * field.width() + i], 0.0f);
      }
    }
  }
}

TEST(SurfaceField, AnObstacleFootprintPinsTheCellsUnderItAndWavesBounceOffIt) {
  HeightField field = make_field(64, 64, wave(1.0f));
  // A 10 m x 5 m rock turned 90 degrees: 5 m along x, 10 m along z.
  const int pinned =
      pin_obstacle(field, {64.0f, 64.0f}, {5.0f, 2.5f}, std::numbers::pi_v<float> / 2.0f);
  EXPECT_EQ(pinned, 3 * 5);               // cells every 2 m: x in {62, 64, 66}, z in {60, ..., 68}
  EXPECT_TRUE(field.is_pinned(32, 34));   // (64, 68) is inside
  EXPECT_FALSE(field.is_pinned(34, 32));  // (68, 64) is not
  field.add_drop({40.0f, 64.0f}, 6.0f, 0.5f);
  field.step(0.016);
  const double start = field.energy();
  for (int k = 0; k < 1500; ++k)
    field.step(0.016);
  EXPECT_GT(field.energy(), 0.9 * start);
  for (int j = 30; j <= 34; ++j)
    EXPECT_EQ(field.heights()[static_cast<size_t>(j) * 64 + 32], 0.0f);
}

TEST(SurfaceField, RefusesASurfaceWithNothingPainted) {
  auto loaded = load_level(TARN_SOURCE_DIR "/levels/twin-lakes");
  ASSERT_TRUE(loaded.ok());
  WaterSurface ghost = loaded->level.water.surfaces.at(0);
  ghost.id = 999;
  auto made = make_surface_field(loaded->level, ghost);
  ASSERT_FALSE(made.ok());
  EXPECT_NE(made.error().reason.find("no painted water"), std::string::npos);
}

TEST(Disturbances, ARippleRingExpandsAndDecays) {
  RippleLayer layer;
  Ripple r;
  r.centre_m = {0.0f, 0.0f};
  r.born_s = 1.0;
  r.speed_m_s = 2.0f;
  r.decay_s = 1.0f;
  layer.add(r);
  EXPECT_EQ(layer.height_at({0.0f, 0.0f}, 0.5), 0.0f);  // not born yet
  // At t = 3 s the crest is at radius 4 m; the centre is then calm.
  EXPECT_GT(layer.height_at({4.0f, 0.0f}, 3.0), 0.0f);
  EXPECT_EQ(layer.height_at({0.0f, 0.0f}, 3.0), 0.0f);
  EXPECT_NEAR(layer.height_at({0.0f, 4.0f}, 3.0), layer.height_at({4.0f, 0.0f}, 3.0), 1e-6f);
  // Later crests are lower.
  EXPECT_LT(layer.height_at({8.0f, 0.0f}, 5.0), layer.height_at({4.0f, 0.0f}, 3.0));
  layer.expire(30.0);
  EXPECT_EQ(layer.size(), 0u);
}

TEST(Disturbances, AFastMovingPointLeavesAVShapedWake) {
  RippleLayer layer;
  Ripple style;
  style.speed_m_s = 1.0f;
  style.decay_s = 20.0f;
  style.width_m = 1.0f;
  // 40 m along +x in 10 s: 4 m/s, four times the ring speed -> half-angle asin(1/4) ~ 14.5 deg.
  layer.add_wake({0.0f, 0.0f}, {40.0f, 0.0f}, 0.0, 10.0, style, 0.5f);
  const double now = 10.0;
  // 20 m behind the point the wake is 20 * tan(14.5 deg) ~ 5.2 m wide on each side.
  auto energy_near = [&](glm::vec2 p) {
    float e = 0.0f;
    for (float dx = -1.0f; dx <= 1.0f; dx += 0.25f)
      e += std::abs(layer.height_at(p + glm::vec2(dx, 0.0f), now));
    return e;
  };
  EXPECT_GT(energy_near({20.0f, 4.5f}), 1e-3f);  // inside the V
  EXPECT_EQ(energy_near({20.0f, 12.0f}), 0.0f);  // well outside it
  EXPECT_EQ(energy_near({45.0f, 0.0f}), 0.0f);   // ahead of the point
}

TEST(Disturbances, ASinkingFootprintPushesWaterOutAllRoundAndKeepsVolume) {
  HeightField field = make_field(64, 64, wave());
  Footprint crate;
  crate.centre_m = {64.0f, 64.0f};
  crate.half_size_m = {2.0f, 2.0f};
  crate.velocity_m_s = {0.0f, -1.0f, 0.0f};  // only sinking
  apply_footprint(field, crate, 0.1f);
  double volume = 0.0;
  for (float v : field.heights())
    volume += v;
  EXPECT_NEAR(volume, 0.0, 1e-4);
  EXPECT_LT(field.height_at({64.0f, 64.0f}), 0.0f);
  EXPECT_GT(field.height_at({68.0f, 64.0f}), 0.0f);
  EXPECT_GT(field.height_at({64.0f, 60.0f}), 0.0f);
}

TEST(Disturbances, AMovingFootprintPushesWaterDownInsideAndUpAhead) {
  HeightField field = make_field(64, 64, wave());
  Footprint boat;
  boat.centre_m = {64.0f, 64.0f};
  boat.half_size_m = {4.0f, 2.0f};
  boat.bottom_m = -0.5f;
  boat.top_m = 1.0f;
  boat.velocity_m_s = {3.0f, 0.0f, 0.0f};
  double volume_before = 0.0;
  for (float v : field.heights())
    volume_before += v;
  apply_footprint(field, boat, 0.1f);
  double volume_after = 0.0;
  for (float v : field.heights())
    volume_after += v;
  EXPECT_LT(field.height_at({64.0f, 64.0f}), 0.0f);  // pushed down inside
  EXPECT_GT(field.height_at({70.0f, 64.0f}), 0.0f);  // raised at the bow
  EXPECT_EQ(field.height_at({56.0f, 64.0f}), 0.0f);  // nothing at the stern yet
  EXPECT_NEAR(volume_after, volume_before, 1e-4);
  // Stepping carries the disturbance away from the object.
  for (int k = 0; k < 100; ++k)
    field.step(0.016);
  EXPECT_NE(field.height_at({64.0f + 20.0f, 64.0f}), 0.0f);
}

}  // namespace
}  // namespace tarn::sim
