// The water LOD as drawn (world/water_lod.h wired into render::WaterRenderer): from a camera
// low over Twin Lakes' lower lake, that lake is drawn a vertex per cell and the farther lakes
// coarse, with fewer water triangles than at full detail; 0 draws every grid in full.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "gl_test_context.h"
#include "level/framing.h"
#include "level/level_io.h"
#include "render/scene_renderer.h"
#include "world/water_lod.h"
#include "world/world.h"

namespace tarn::render {
namespace {

// The golden images' size: a cell covers few pixels, so the LOD shows within the level.
constexpr int kWidth = 320, kHeight = 180;

class WaterLodRender : public testing::GlTest {
 protected:
  void SetUp() override {
    testing::GlTest::SetUp();
    folder_ = std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes";
    auto loaded = load_level(folder_);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    level_ = loaded->level;
    assets_.load_for(level_, folder_);
    world::WorldOptions options;
    options.level_folder = folder_;
    auto made_world = world::World::create(level_, assets_, options);
    ASSERT_TRUE(made_world.ok()) << made_world.error().message();
    world_ = std::make_unique<world::World>(std::move(*made_world));
    auto made_scene = SceneRenderer::create(level_, assets_, folder_);
    ASSERT_TRUE(made_scene.ok()) << made_scene.error().message();
    scene_ = std::make_unique<SceneRenderer>(std::move(*made_scene));
  }

  // A camera 6 m over the lower lake's middle, looking across it towards the level's centre.
  CameraState over_lower_lake() const {
    const world::WaterSimulation& water = world_->water();
    const world::WaterSimulation::Surface& lower = water.surfaces()[*water.index_of(2)];
    const glm::vec2 middle(0.5f * (lower.outer_m.x + lower.outer_m.z),
                           0.5f * (lower.outer_m.y + lower.outer_m.w));
    const glm::vec3 eye(middle.x, lower.level_m + 6.0f, middle.y);
    const glm::vec3 centre(0.5f * static_cast<float>(level_.terrain.size_m.x), lower.level_m,
                           0.5f * static_cast<float>(level_.terrain.size_m.y));
    CameraState camera = look_at(eye, centre, 55.0f, float(kWidth) / kHeight);
    camera.far_m = far_plane_for(level_.terrain);
    return camera;
  }

  size_t render(double lod_px) {
    scene_->set_water_lod_px(lod_px);
    gl::RenderTarget target(kWidth, kHeight);
    const Status drawn = render_view(*world_, 0, over_lower_lake(), time_s_, *scene_, target);
    EXPECT_TRUE(drawn.ok()) << drawn.error().message();
    time_s_ += 1.0 / 60.0;
    return scene_->last_water_triangles();
  }

  std::string folder_;
  Level level_;
  world::PropAssets assets_;
  std::unique_ptr<world::World> world_;
  std::unique_ptr<SceneRenderer> scene_;
  double time_s_ = 0.0;
};

TEST_F(WaterLodRender, FarSurfacesAreDrawnCoarseAndTheNearOneInFull) {
  const world::WaterSimulation& water = world_->water();
  const size_t lower = *water.index_of(2);
  const size_t full_triangles = render(0.0);
  for (size_t k = 0; k < water.surfaces().size(); ++k)
    EXPECT_EQ(scene_->water().lod_stride(k), 1) << "0: full detail, surface " << k;
  const size_t lod_triangles = render(world::kDefaultWaterLodPx);
  EXPECT_EQ(scene_->water().lod_stride(lower), 1) << "the lake under the camera";
  int coarse = 0;
  for (size_t k = 0; k < water.surfaces().size(); ++k) {
    if (k != lower && scene_->water().lod_stride(k) > 1) ++coarse;
  }
  EXPECT_GE(coarse, 1) << "a far lake drawn coarse";
  EXPECT_LT(lod_triangles, full_triangles);
  // The lower lake's own grid alone is drawn at full detail, so no fewer triangles than it.
  const world::WaterSimulation::Surface& s = water.surfaces()[lower];
  EXPECT_GE(lod_triangles, static_cast<size_t>(s.width - 1) * (s.height - 1) * 2);
}

}  // namespace
}  // namespace tarn::render
