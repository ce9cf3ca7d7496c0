// The heights the water grids are displaced by, on the GPU side (render::WaterHeights): a CPU
// surface's texture holds what the world simulated, and a wave surface the world leaves to the
// GPU, stepped there from the frame state's queued work, agrees with the CPU simulation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl_test_context.h"
#include "water_fixture.h"
#include "level/level_io.h"
#include "render/water_heights.h"
#include "world/prop_assets.h"
#include "world/water_simulation.h"

namespace tarn::render {
namespace {

using testing::free_point;
using testing::max_abs;
using testing::max_abs_diff;

class WaterHeightsTest : public testing::GlTest {
 protected:
  static const Level& twin_lakes() {
    static const Level level = [] {
      auto loaded = load_level(std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes");
      EXPECT_TRUE(loaded.ok()) << loaded.error().message();
      return loaded.ok() ? loaded->level : Level{};
    }();
    return level;
  }

  static world::WaterSimulation make(bool gpu, const Level& level = twin_lakes()) {
    world::WaterSimOptions options;
    options.wave_surfaces_on_gpu = gpu;
    auto water = world::WaterSimulation::create(level, options);
    EXPECT_TRUE(water.ok()) << water.error().message();
    return std::move(water).value();
  }

  // Twin Lakes with its props held to their paths and places: the boat sails its loop at the
  // path's height, the crate stays put, the rocks and the jetty stand. None floats: a
  // floating prop on the GPU path rides the still heights the world keeps (the GPU's never
  // come back), not the waves it makes, and a boat bobbing on a wake of its own is chaotic
  // enough that the two paths' footprints part within seconds.
  static const Level& held_props() {
    static const Level level = [] {
      Level held = twin_lakes();
      for (Prop& prop : held.props)
        prop.floating = false;
      return held;
    }();
    return level;
  }

  static world::WaterSimulation make_with_props(bool gpu) {
    world::WaterSimulation water = make(gpu, held_props());
    const std::string folder = std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes";
    world::PropAssets assets;
    assets.load_for(held_props(), folder);
    water.set_props(sim::PropMotion(held_props(), assets.shapes(held_props(), folder)));
    return water;
  }

  // What the renderer is handed each frame, for the water alone.
  static world::FrameState frame_of(world::WaterSimulation& water) {
    world::FrameState frame;
    frame.water = &water;
    frame.mask = &twin_lakes().water.mask;
    frame.gpu_work = water.take_gpu_work();
    return frame;
  }

  static std::vector<float> read_texture(GLuint texture, const world::WaterSimulation::Surface& s) {
    std::vector<float> texels(static_cast<size_t>(s.width) * s.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture, 0, GL_RED, GL_FLOAT,
                      static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
    return texels;
  }
};

TEST_F(WaterHeightsTest, CpuAndGpuSimulationsAgree) {
  world::WaterSimulation cpu = make(false);
  world::WaterSimulation gpu = make(true);
  WaterHeights heights;
  ASSERT_TRUE(heights.sync(frame_of(gpu)).ok());
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    ASSERT_TRUE(gpu.surfaces()[k].on_gpu);
    const glm::vec2 point = free_point(cpu, k);
    ASSERT_TRUE(cpu.drop(point, 2.0f, 0.4f));
    ASSERT_TRUE(gpu.drop(point, 2.0f, 0.4f));
  }
  for (int s = 0; s < 120; ++s) {
    cpu.step(1.0 / 60.0);
    gpu.step(1.0 / 60.0);
    if (s % 40 == 39) {  // a frame drawn now and then
      ASSERT_TRUE(heights.sync(frame_of(gpu)).ok());
    }
  }
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    const std::span<const float> expected = cpu.display_heights(k);
    ASSERT_GT(max_abs(expected), 1e-3f);
    EXPECT_LT(max_abs_diff(heights.gpu_heights(cpu.surfaces()[k].id), expected), 0.4f * 1e-5f)
        << "surface " << k;
  }
}

// The props' interaction on the GPU (its interaction texture: footprints and obstacles, and
// the wake ripples added where the water is drawn) against the CPU's, after the boat has
// sailed for 3 s. The same footprints and ripples go into both; what differs is float
// arithmetic: the GPU sums a footprint's pushed volume in another order (a tree in shared
// memory, not row by row), and llvmpipe's exp and cos are not the C library's. Measured on
// llvmpipe: 1.5e-8 m in the simulated heights (the wake 5.3 cm), 3.6e-7 m in the drawn ones
// (1.8 m where 180 ripples pile up, a float's step there is 1.2e-7 m). The bound, 10 µm,
// leaves room for other CPUs and drivers and is a hundredth of the smallest wave anyone
// could see. Without the interaction the GPU's lake stays still (without the ripples, it
// misses the whole drawn wake) and the test fails by the wake's size.
TEST_F(WaterHeightsTest, PropsDisturbTheGpuWaterAsTheCpuWater) {
  constexpr float kToleranceM = 1e-5f;
  world::WaterSimulation cpu = make_with_props(false);
  world::WaterSimulation gpu = make_with_props(true);
  WaterHeights heights;
  ASSERT_TRUE(heights.sync(frame_of(gpu)).ok());
  for (int s = 0; s < 180; ++s) {
    cpu.step(1.0 / 60.0);
    gpu.step(1.0 / 60.0);
    if (s % 30 == 29) {  // a frame drawn now and then
      ASSERT_TRUE(heights.sync(frame_of(gpu)).ok());
    }
  }
  const size_t lower = *cpu.index_of(2);  // the lower lake, where the boat sails
  const world::WaterSimulation::Surface& surface = cpu.surfaces()[lower];
  const std::span<const float> simulated = cpu.field(lower).heights();
  const std::vector<float> gpu_simulated = heights.gpu_heights(surface.id);
  const float wake_m = max_abs(simulated);
  ASSERT_GT(wake_m, 0.02f) << "the boat's footprint pushes the CPU's water";
  EXPECT_LT(max_abs_diff(gpu_simulated, simulated), kToleranceM) << "simulated, wake " << wake_m;
  // Drawn: the simulation plus the wake ripples.
  const std::span<const float> drawn = cpu.display_heights(lower);
  const std::vector<float> gpu_drawn = read_texture(heights.texture(gpu, lower), surface);
  EXPECT_GT(max_abs(drawn), 0.5f) << "the wake ripples, piled up behind the boat";
  EXPECT_LT(max_abs_diff(gpu_drawn, drawn), kToleranceM) << "drawn, wake " << max_abs(drawn);
  // The rocks are obstacles: their cells stay at zero on both.
  const sim::HeightField& field = cpu.field(lower);
  int obstacle_cells = 0, moving_obstacle_cells = 0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      if (!field.is_pinned(i, j) || gpu.field(lower).is_pinned(i, j)) continue;
      ++obstacle_cells;  // pinned on the CPU by a prop, not by the shore
      if (gpu_simulated[static_cast<size_t>(j) * field.width() + i] != 0.0f)
        ++moving_obstacle_cells;
    }
  }
  EXPECT_GT(obstacle_cells, 0);
  EXPECT_EQ(moving_obstacle_cells, 0) << "of " << obstacle_cells << " cells under obstacles";
}

TEST_F(WaterHeightsTest, TextureHoldsTheCurrentHeights) {
  for (const bool on_gpu : {false, true}) {
    world::WaterSimulation water = make(on_gpu);
    WaterHeights heights;
    ASSERT_TRUE(heights.sync(frame_of(water)).ok());
    const world::WaterSimulation::Surface& s = water.surfaces()[0];
    EXPECT_EQ(max_abs(read_texture(heights.texture(water, 0), s)), 0.0f) << "still at first";
    water.drop(free_point(water, 0), 3.0f, 0.5f);
    water.step(1.0 / 60.0);
    ASSERT_TRUE(heights.sync(frame_of(water)).ok());
    const std::vector<float> texels = read_texture(heights.texture(water, 0), s);
    if (on_gpu) {
      EXPECT_EQ(texels, heights.gpu_heights(s.id));
    } else {
      const auto expected = water.display_heights(0);
      EXPECT_EQ(texels, std::vector<float>(expected.begin(), expected.end()));
    }
    EXPECT_GT(max_abs(texels), 0.1f) << (on_gpu ? "gpu" : "cpu");
  }
}

}  // namespace
}  // namespace tarn::render
