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

  static world::WaterSimulation make(bool gpu) {
    world::WaterSimOptions options;
    options.wave_surfaces_on_gpu = gpu;
    auto water = world::WaterSimulation::create(twin_lakes(), options);
    EXPECT_TRUE(water.ok()) << water.error().message();
    return std::move(water).value();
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
