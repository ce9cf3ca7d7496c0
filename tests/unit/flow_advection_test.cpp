// The simulation's ripples drift with the flow: HeightField::step ends with a semi-Lagrangian
// advection of u and v along the cell flow (docs/water-rendering.md, "Flowing water"); with
// zero flow the step is the one it always was, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "level/level.h"
#include "sim/height_field.h"
#include "sim/surface_domain.h"

namespace tarn::sim {
namespace {

constexpr int kWidth = 160, kHeight = 48;

SimParams wave_params() {
  SimParams p;
  p.model = Model::kWave;
  p.wave_speed = 2.0f;
  p.cell_m = 1.0f;
  p.damping = 0.995f;
  return p;
}

HeightField bumped_field(const SimParams& params) {
  auto created = HeightField::create(kWidth, kHeight, params);
  EXPECT_TRUE(created.ok()) << created.error().message();
  HeightField field = std::move(created).value();
  field.add_drop({40.0f, 24.0f}, 4.0f, 0.3f);
  return field;
}

// The centre of the field's energy-like weight u^2, x in metres: a ring spreading out from
// a drop keeps it at the drop's centre; the flow moves it.
double centroid_x_m(const HeightField& field) {
  double weight = 0.0, moment = 0.0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      const double u = field.heights()[static_cast<size_t>(j) * field.width() + i];
      weight += u * u;
      moment += u * u * (field.origin_m().x + static_cast<double>(i) * field.params().cell_m);
    }
  }
  return moment / weight;
}

std::vector<glm::vec2> uniform_flow(glm::vec2 velocity_m_s) {
  return std::vector<glm::vec2>(static_cast<size_t>(kWidth) * kHeight, velocity_m_s);
}

TEST(FlowAdvection, ABumpOnAUniformFlowMovesByTheFlowTimesTheTime) {
  for (const SimParams params : {wave_params(), [] {
                                   SimParams p = wave_params();
                                   p.model = Model::kColumns;
                                   return p;
                                 }()}) {
    SCOPED_TRACE(to_string(params.model));
    HeightField still = bumped_field(params);
    HeightField flowing = bumped_field(params);
    constexpr float kSpeedMS = 1.5f;
    flowing.set_flow(uniform_flow({kSpeedMS, 0.0f}));
    ASSERT_TRUE(flowing.has_flow());
    const double start_m = centroid_x_m(flowing);
    EXPECT_NEAR(start_m, 40.0, 0.05);
    constexpr int kSteps = 240;  // 4 s at the reference 60 Hz
    for (int s = 0; s < kSteps; ++s) {
      still.step(kReferenceDtS);
      flowing.step(kReferenceDtS);
    }
    const double t_s = kSteps * kReferenceDtS;
    // The ring without flow stays where it was dropped; with it, it moved 6 m downstream.
    EXPECT_NEAR(centroid_x_m(still), start_m, 0.2);
    EXPECT_NEAR(centroid_x_m(flowing) - start_m, kSpeedMS * t_s, 1.0);
  }
}

TEST(FlowAdvection, ZeroFlowLeavesTheStepUnchangedBitForBit) {
  HeightField plain = bumped_field(wave_params());
  HeightField zero_flow = bumped_field(wave_params());
  zero_flow.set_flow(uniform_flow({0.0f, 0.0f}));
  EXPECT_FALSE(zero_flow.has_flow());
  // Flow only on pinned cells (the outer ring) moves nothing either.
  HeightField ring_flow = bumped_field(wave_params());
  std::vector<glm::vec2> on_ring = uniform_flow({0.0f, 0.0f});
  on_ring[0] = on_ring[kWidth - 1] = glm::vec2(3.0f, -1.0f);
  ring_flow.set_flow(on_ring);
  EXPECT_FALSE(ring_flow.has_flow());
  for (int s = 0; s < 90; ++s) {
    plain.step(kReferenceDtS);
    zero_flow.step(kReferenceDtS);
    ring_flow.step(kReferenceDtS);
  }
  ASSERT_GT(
      std::abs(plain.heights()[24 * kWidth + 40]) + std::abs(plain.heights()[24 * kWidth + 50]),
      0.0f);
  for (const HeightField* other : {&zero_flow, &ring_flow}) {
    ASSERT_EQ(
        std::memcmp(plain.heights().data(), other->heights().data(), plain.heights().size_bytes()),
        0);
    ASSERT_EQ(std::memcmp(plain.velocities().data(), other->velocities().data(),
                          plain.velocities().size_bytes()),
              0);
  }
}

TEST(FlowAdvection, OnlyFlowingCellsMoveAndStepManyStaysStepBitForBit) {
  // Flow in the left half only: the right half's cells are stepped as without flow, and
  // step_many (which then steps one at a time) is step() repeated.
  std::vector<glm::vec2> left_half = uniform_flow({0.0f, 0.0f});
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth / 2; ++i)
      left_half[static_cast<size_t>(j) * kWidth + i] = glm::vec2(1.0f, 0.5f);
  HeightField one_by_one = bumped_field(wave_params());
  HeightField many = bumped_field(wave_params());
  one_by_one.set_flow(left_half);
  many.set_flow(left_half);
  for (int s = 0; s < 30; ++s)
    one_by_one.step(kReferenceDtS);
  many.step_many(kReferenceDtS, 30);
  ASSERT_EQ(
      std::memcmp(one_by_one.heights().data(), many.heights().data(), many.heights().size_bytes()),
      0);
  // A cell of the still half reads what the step alone gives: one step from the same state.
  HeightField flowing = bumped_field(wave_params());
  HeightField plain = bumped_field(wave_params());
  flowing.set_flow(left_half);
  flowing.step(kReferenceDtS);
  plain.step(kReferenceDtS);
  EXPECT_EQ(flowing.heights()[24 * kWidth + 120], plain.heights()[24 * kWidth + 120]);
  EXPECT_NE(flowing.heights()[24 * kWidth + 40], plain.heights()[24 * kWidth + 40]);
}

TEST(FlowAdvection, ASurfaceFieldTakesTheFlowOfItsOwnSamples) {
  // A 33 x 33 m terrain at 0 m, sample (i, j) at (i, j) m; surface 1 at 1 m over the left
  // half, surface 2 over the right; the flow map flows everywhere at (0.5, 0) m/s.
  Level level;
  level.terrain.size_m = {32.0, 32.0};
  level.terrain.height_m = {0.0, 10.0};
  level.terrain.heightmap.width = level.terrain.heightmap.height = 33;
  level.terrain.heightmap.values.assign(33 * 33, 0.0f);
  level.water.mask.width = level.water.mask.height = 33;
  level.water.mask.ids.assign(33 * 33, 0);
  for (int j = 2; j < 31; ++j)
    for (int i = 2; i < 31; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 33 + i] = i < 16 ? 1 : 2;
  for (const int id : {1, 2}) {
    WaterSurface s;
    s.id = id;
    s.level_m = 1.0;
    level.water.surfaces.push_back(s);
  }
  auto plain = make_surface_field(level, level.water.surfaces[0]);
  ASSERT_TRUE(plain.ok()) << plain.error().message();
  EXPECT_TRUE(plain->flow().empty()) << "no flow map, no flow";
  level.water.flow.width = level.water.flow.height = 33;
  level.water.flow.velocity_m_s.assign(33 * 33, glm::vec2(0.5f, 0.0f));
  auto field = make_surface_field(level, level.water.surfaces[0]);
  ASSERT_TRUE(field.ok()) << field.error().message();
  ASSERT_TRUE(field->has_flow());
  for (int j = 0; j < field->height(); ++j) {
    for (int i = 0; i < field->width(); ++i) {
      const glm::vec2 flow = field->flow()[static_cast<size_t>(j) * field->width() + i];
      const glm::vec2 at_m =
          field->origin_m() +
          glm::vec2(static_cast<float>(i), static_cast<float>(j)) * field->params().cell_m;
      const bool own = at_m.x >= 1.5f && at_m.x < 15.5f && at_m.y >= 1.5f && at_m.y < 30.5f;
      EXPECT_EQ(flow, own ? glm::vec2(0.5f, 0.0f) : glm::vec2(0.0f)) << i << ", " << j;
    }
  }
}

}  // namespace
}  // namespace tarn::sim
