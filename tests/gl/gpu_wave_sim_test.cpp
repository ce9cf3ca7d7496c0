// GpuWaveSim steps the CPU wave model on the GPU: same stencil, same sub-steps, same drops.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "gl_test_context.h"
#include "water_fixture.h"
#include "render/gpu_wave_sim.h"
#include "sim/height_field.h"
#include "sim/thread_pool.h"

namespace tarn::render {
namespace {

using testing::max_abs;
using testing::max_abs_diff;

class GpuWaveSimTest : public testing::GlTest {};

sim::SimParams wave_params() {
  sim::SimParams p;
  p.model = sim::Model::kWave;
  p.wave_speed = 5.0f;
  p.cell_m = 2.0f;
  p.damping = 0.99f;
  return p;
}

// 96 x 80 cells with a pinned island and a pinned wall, and three impulses.
sim::HeightField make_field(const sim::SimParams& params) {
  auto created = sim::HeightField::create(96, 80, params, glm::vec2(10.0f, -4.0f));
  EXPECT_TRUE(created.ok()) << created.error().message();
  sim::HeightField field = std::move(created).value();
  for (int j = 30; j < 42; ++j) {
    for (int i = 50; i < 58; ++i)
      field.set_pinned(i, j, true);
  }
  for (int j = 5; j < 60; ++j)
    field.set_pinned(20, j, true);
  field.add_impulse(30, 20, 1.0f);
  field.add_impulse(70, 60, -0.6f);
  field.add_impulse(10, 70, 0.8f);
  return field;
}

TEST_F(GpuWaveSimTest, UploadsTheFieldAsItIs) {
  const sim::HeightField cpu = make_field(wave_params());
  auto gpu = GpuWaveSim::create(cpu);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  EXPECT_EQ(gpu->width(), 96);
  EXPECT_EQ(gpu->height(), 80);
  EXPECT_EQ(max_abs_diff(gpu->download_heights(), cpu.heights()), 0.0f);
  EXPECT_EQ(max_abs_diff(gpu->download_velocities(), cpu.velocities()), 0.0f);
}

TEST_F(GpuWaveSimTest, AgreesWithTheCpuAfter200Steps) {
  sim::HeightField cpu = make_field(wave_params());
  auto gpu = GpuWaveSim::create(cpu);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  sim::ThreadPool pool(2);  // flush-to-zero on this thread too, as the viewer runs
  for (int s = 0; s < 200; ++s) {
    cpu.step(sim::kReferenceDtS, &pool);
    gpu->step(sim::kReferenceDtS);
  }
  EXPECT_EQ(gpu->last_substeps(), 1);
  const std::vector<float> heights = gpu->download_heights();
  ASSERT_GT(max_abs(cpu.heights()), 1e-3f) << "the waves should still be there";
  EXPECT_LT(max_abs_diff(heights, cpu.heights()), 1e-5f);  // impulses are up to 1 m
  EXPECT_LT(max_abs_diff(gpu->download_velocities(), cpu.velocities()), 1e-4f);
  // Pinned cells stay still on the GPU too.
  for (int j = 30; j < 42; ++j) {
    for (int i = 50; i < 58; ++i)
      EXPECT_EQ(heights[static_cast<size_t>(j) * 96 + i], 0.0f);
  }
}

TEST_F(GpuWaveSimTest, SubStepsLikeTheCpu) {
  sim::HeightField cpu = make_field(wave_params());
  auto gpu = GpuWaveSim::create(cpu);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  const double dt_s = 0.45;  // c dt / h = 1.125: two sub-steps at most 0.7 each
  ASSERT_GT(cpu.params().wave_speed * dt_s / cpu.params().cell_m, 0.7);
  for (int s = 0; s < 40; ++s) {
    cpu.step(dt_s);
    gpu->step(dt_s);
  }
  EXPECT_EQ(cpu.last_substeps(), 2);
  EXPECT_EQ(gpu->last_substeps(), 2);
  const std::vector<float> heights = gpu->download_heights();
  for (float h : heights)
    ASSERT_TRUE(std::isfinite(h));
  ASSERT_GT(max_abs(cpu.heights()), 1e-3f);
  EXPECT_LT(max_abs_diff(heights, cpu.heights()), 1e-5f);
}

TEST_F(GpuWaveSimTest, DropMatchesTheCpuDrop) {
  sim::HeightField cpu = make_field(wave_params());
  auto gpu = GpuWaveSim::create(cpu);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  // One in open water, one over the island's edge (pinned cells stay 0), one off the grid.
  const glm::vec2 open_m(10.0f + 2.0f * 40.3f, -4.0f + 2.0f * 55.6f);
  const glm::vec2 shore_m(10.0f + 2.0f * 49.0f, -4.0f + 2.0f * 36.0f);
  for (glm::vec2 p : {open_m, shore_m, glm::vec2(-500.0f, 0.0f)}) {
    cpu.add_drop(p, 7.0f, 0.4f);
    gpu->add_drop(p, 7.0f, 0.4f);
  }
  EXPECT_LT(max_abs_diff(gpu->download_heights(), cpu.heights()), 1e-6f);
  EXPECT_EQ(gpu->download_heights()[static_cast<size_t>(36) * 96 + 50], 0.0f);
  // And the drop spreads the same way afterwards.
  for (int s = 0; s < 60; ++s) {
    cpu.step(sim::kReferenceDtS);
    gpu->step(sim::kReferenceDtS);
  }
  EXPECT_LT(max_abs_diff(gpu->download_heights(), cpu.heights()), 1e-5f);
}

// A flow that turns across the grid (0 to 2.4 m/s, its direction changing with the row) and is
// still over the grid's left quarter: the GPU carries the field along it as the CPU does.
std::vector<glm::vec2> turning_flow(int width, int height) {
  std::vector<glm::vec2> flow(static_cast<size_t>(width) * height, glm::vec2(0.0f));
  for (int j = 0; j < height; ++j) {
    for (int i = width / 4; i < width; ++i) {
      const float angle = 0.05f * static_cast<float>(j);
      const float speed = 2.4f * static_cast<float>(i - width / 4) / static_cast<float>(width);
      flow[static_cast<size_t>(j) * width + i] =
          speed * glm::vec2(std::cos(angle), std::sin(angle));
    }
  }
  return flow;
}

TEST_F(GpuWaveSimTest, CarriesTheFieldAlongTheFlowLikeTheCpu) {
  sim::HeightField cpu = make_field(wave_params());
  cpu.set_flow(turning_flow(96, 80));
  cpu.add_drop({10.0f + 2.0f * 70.0f, -4.0f + 2.0f * 20.0f}, 6.0f, 0.5f);
  sim::HeightField still = make_field(wave_params());
  still.add_drop({10.0f + 2.0f * 70.0f, -4.0f + 2.0f * 20.0f}, 6.0f, 0.5f);
  auto gpu = GpuWaveSim::create(cpu);
  ASSERT_TRUE(gpu.ok()) << gpu.error().message();
  sim::ThreadPool pool(2);
  for (int s = 0; s < 120; ++s) {
    cpu.step(sim::kReferenceDtS, &pool);
    still.step(sim::kReferenceDtS, &pool);
    gpu->step(sim::kReferenceDtS);
  }
  ASSERT_GT(max_abs(cpu.heights()), 1e-3f) << "the waves should still be there";
  ASSERT_GT(max_abs_diff(cpu.heights(), still.heights()), 1e-2f) << "the flow should move them";
  EXPECT_LT(max_abs_diff(gpu->download_heights(), cpu.heights()), 1e-5f);
  EXPECT_LT(max_abs_diff(gpu->download_velocities(), cpu.velocities()), 1e-4f);
}

TEST_F(GpuWaveSimTest, RefusesTheColumnsModel) {
  sim::SimParams p = wave_params();
  p.model = sim::Model::kColumns;
  auto field = sim::HeightField::create(8, 8, p);
  ASSERT_TRUE(field.ok());
  auto gpu = GpuWaveSim::create(*field);
  ASSERT_FALSE(gpu.ok());
  EXPECT_EQ(gpu.error().place, "sim.model");
}

}  // namespace
}  // namespace tarn::render
