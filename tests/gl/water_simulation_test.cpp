// The viewer's water: one simulated field per painted surface, on the CPU or the GPU, drops
// and ray picks, the height textures the renderer displaces by, and the fixed step clock.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl_test_context.h"
#include "level/level_io.h"
#include "render/fixed_step.h"
#include "render/water_simulation.h"

namespace tarn::render {
namespace {

class WaterSimulationTest : public testing::GlTest {
 protected:
  static const Level& twin_lakes() {
    static const Level level = [] {
      auto loaded = load_level(std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes");
      EXPECT_TRUE(loaded.ok()) << loaded.error().message();
      return loaded.ok() ? loaded->level : Level{};
    }();
    return level;
  }

  static WaterSimulation make(WaterBackend backend, int threads = 0) {
    auto water = WaterSimulation::create(twin_lakes(), {backend, threads});
    EXPECT_TRUE(water.ok()) << water.error().message();
    return std::move(water).value();
  }

  // A free cell of surface `index` near the middle of its free cells (world x, z).
  static glm::vec2 free_point(const WaterSimulation& water, size_t index) {
    const WaterSimulation::Surface& s = water.surfaces()[index];
    std::vector<glm::vec2> free;
    for (int j = 0; j < s.height; ++j) {
      for (int i = 0; i < s.width; ++i) {
        const glm::vec2 p = s.origin_m + glm::vec2(i, j) * s.cell_m;
        if (water.is_free_at(index, p)) free.push_back(p);
      }
    }
    EXPECT_FALSE(free.empty());
    return free.empty() ? glm::vec2(0.0f) : free[free.size() / 2];
  }
};

float max_abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float m = 0.0f;
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

float max_abs(const std::vector<float>& a) {
  float m = 0.0f;
  for (float x : a)
    m = std::max(m, std::abs(x));
  return m;
}

TEST_F(WaterSimulationTest, SimulatesEveryPaintedSurface) {
  const WaterSimulation cpu = make(WaterBackend::kCpu);
  ASSERT_EQ(cpu.surfaces().size(), twin_lakes().water.surfaces.size());
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    const WaterSimulation::Surface& s = cpu.surfaces()[k];
    EXPECT_EQ(s.id, twin_lakes().water.surfaces[k].id);
    EXPECT_FLOAT_EQ(s.level_m, static_cast<float>(twin_lakes().water.surfaces[k].level_m));
    EXPECT_FALSE(s.on_gpu);
    EXPECT_GE(s.width, 3);
    EXPECT_GE(s.height, 3);
  }
  const WaterSimulation gpu = make(WaterBackend::kGpu);
  for (const WaterSimulation::Surface& s : gpu.surfaces())
    EXPECT_TRUE(s.on_gpu);
}

TEST_F(WaterSimulationTest, StillWaterStaysFlat) {
  WaterSimulation water = make(WaterBackend::kCpu);
  for (int s = 0; s < 10; ++s)
    water.step(1.0 / 60.0);
  for (size_t k = 0; k < water.surfaces().size(); ++k)
    EXPECT_EQ(max_abs(water.heights(k)), 0.0f);
}

TEST_F(WaterSimulationTest, DropLandsOnTheSurfaceThatHasWaterThere) {
  WaterSimulation water = make(WaterBackend::kCpu);
  const glm::vec2 point = free_point(water, 1);
  ASSERT_TRUE(water.drop(point, 2.0f, 0.4f));
  EXPECT_EQ(max_abs(water.heights(0)), 0.0f);
  EXPECT_NEAR(max_abs(water.heights(1)), 0.4f, 0.05f);
  EXPECT_EQ(max_abs(water.heights(2)), 0.0f);
  EXPECT_FALSE(water.drop(glm::vec2(-50.0f, -50.0f), 2.0f, 0.4f)) << "off the terrain";
}

TEST_F(WaterSimulationTest, CpuAndGpuBackendsAgree) {
  WaterSimulation cpu = make(WaterBackend::kCpu);
  WaterSimulation gpu = make(WaterBackend::kGpu);
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    const glm::vec2 point = free_point(cpu, k);
    ASSERT_TRUE(cpu.drop(point, 2.0f, 0.4f));
    ASSERT_TRUE(gpu.drop(point, 2.0f, 0.4f));
  }
  for (int s = 0; s < 120; ++s) {
    cpu.step(1.0 / 60.0);
    gpu.step(1.0 / 60.0);
  }
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    const std::vector<float> expected = cpu.heights(k);
    ASSERT_GT(max_abs(expected), 1e-3f);
    EXPECT_LT(max_abs_diff(gpu.heights(k), expected), 0.4f * 1e-5f) << "surface " << k;
  }
}

TEST_F(WaterSimulationTest, RepeatsBitForBitWhateverTheThreadCount) {
  WaterSimulation one = make(WaterBackend::kCpu, 1);
  WaterSimulation three = make(WaterBackend::kCpu, 3);
  const glm::vec2 point = free_point(one, 0);
  one.drop(point, 2.0f, 0.4f);
  three.drop(point, 2.0f, 0.4f);
  for (int s = 0; s < 30; ++s) {
    one.step(0.5);  // sub-stepped
    three.step(0.5);
  }
  EXPECT_EQ(one.heights(0), three.heights(0));
}

TEST_F(WaterSimulationTest, HeightTextureHoldsTheCurrentHeights) {
  for (WaterBackend backend : {WaterBackend::kCpu, WaterBackend::kGpu}) {
    WaterSimulation water = make(backend);
    water.drop(free_point(water, 0), 3.0f, 0.5f);
    water.step(1.0 / 60.0);
    const WaterSimulation::Surface& s = water.surfaces()[0];
    std::vector<float> texels(static_cast<size_t>(s.width) * s.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(water.height_texture(0), 0, GL_RED, GL_FLOAT,
                      static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
    EXPECT_EQ(texels, water.heights(0));
    EXPECT_GT(max_abs(texels), 0.1f);
  }
}

TEST_F(WaterSimulationTest, PickHitsTheWaterUnderTheCursor) {
  const WaterSimulation water = make(WaterBackend::kCpu);
  const glm::vec2 point = free_point(water, 2);
  const float level = water.surfaces()[2].level_m;
  // Above the point, looking at it at an angle, so the ray is not vertical.
  const glm::vec3 target(point.x, level, point.y);
  const CameraState camera = look_at(target + glm::vec3(10.0f, 30.0f, 20.0f), target, 55.0f, 1.5f);
  auto hit = water.pick(camera_ray(camera, glm::vec2(0.0f)));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->surface_index, 2);
  EXPECT_NEAR(hit->point_m.x, target.x, 1e-3f);
  EXPECT_NEAR(hit->point_m.y, target.y, 1e-3f);
  EXPECT_NEAR(hit->point_m.z, target.z, 1e-3f);
  // Looking up into the sky there is no water.
  const CameraState up = look_at(target + glm::vec3(0.0f, 5.0f, 0.0f),
                                 target + glm::vec3(3.0f, 50.0f, 0.0f), 55.0f, 1.5f);
  EXPECT_FALSE(water.pick(camera_ray(up, glm::vec2(0.0f))).has_value());
}

TEST(CameraRay, GoesThroughTheImageCentreAlongTheViewDirection) {
  const CameraState camera =
      look_at(glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(4.0f, -1.0f, 7.0f), 60.0f, 2.0f);
  const Ray ray = camera_ray(camera, glm::vec2(0.0f));
  EXPECT_NEAR(glm::length(ray.direction - camera.forward), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(glm::cross(ray.origin_m - camera.position_m, camera.forward)), 0.0f,
              1e-3f);
  // The right edge of the image is to the camera's right.
  const Ray right = camera_ray(camera, glm::vec2(1.0f, 0.0f));
  EXPECT_GT(glm::dot(right.direction, glm::cross(camera.forward, camera.up)), 0.1f);
}

TEST(FixedStep, TakesWholeStepsAndCarriesTheRest) {
  FixedStep clock;  // 1/60 s
  EXPECT_EQ(clock.advance(0.010), 0);
  EXPECT_EQ(clock.advance(0.010), 1);  // 20 ms: one step, 3.3 ms carried
  EXPECT_EQ(clock.advance(1.0 / 30.0), 2);
  EXPECT_NEAR(clock.accumulated_s, 0.020 - 1.0 / 60.0, 1e-9);
}

TEST(FixedStep, ASlowFrameTakesAtMostFourStepsAndDropsTheRest) {
  FixedStep clock;
  EXPECT_EQ(clock.advance(0.5), 4);
  EXPECT_EQ(clock.accumulated_s, 0.0);
  EXPECT_EQ(clock.advance(0.005), 0);
  EXPECT_EQ(clock.advance(-1.0), 0) << "time never runs backwards";
}

}  // namespace
}  // namespace tarn::render
