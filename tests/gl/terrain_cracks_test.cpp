// No cracks between the terrain's LOD levels: the terrain alone is drawn over a clear colour
// nothing else has (magenta), from several cameras and at several error bounds so that many
// level transitions are in view, and no pixel whose ray must meet the ground (it reaches
// below the lowest terrain height over the terrain, having entered it above the ground) may
// keep the clear colour. A crack or a T-junction gap shows the clear colour: back faces are
// culled, so through a hole nothing is drawn.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "gl/render_target.h"
#include "gl_test_context.h"
#include "level/terrain_lod.h"
#include "render/png_writer.h"
#include "render/terrain_renderer.h"
#include "terrain_fixture.h"

namespace tarn::render {
namespace {

constexpr int kWidth = 640, kHeight = 360;

class TerrainCracks : public testing::GlTest {};

struct Shot {
  glm::vec3 eye_m;
  glm::vec3 look_at_m;
};

// Whether the ray from the eye through pixel (x, y) must meet the terrain: it gets below the
// lowest height inside the extent (1 m margin), and where it enters the extent it is above
// the ground there by more than the height the error bound lets a coarser level move the
// terrain's edge (that moves the silhouette, and is no crack).
bool must_hit_ground(const Terrain& terrain, const CameraState& camera, int x, int y,
                     float lowest_m, const TerrainDetail& detail) {
  const glm::mat4 inverse = glm::inverse(camera.view_projection());
  const glm::vec2 ndc((static_cast<float>(x) + 0.5f) / kWidth * 2.0f - 1.0f,
                      1.0f - (static_cast<float>(y) + 0.5f) / kHeight * 2.0f);
  const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - camera.position_m);
  if (dir.y >= -1e-4f) return false;
  const glm::vec3 eye = camera.position_m;
  const float t_low = (lowest_m - 0.01f - eye.y) / dir.y;
  const glm::vec3 low = eye + dir * t_low;
  const auto size = glm::vec2(terrain.size_m);
  if (low.x < 1.0f || low.z < 1.0f || low.x > size.x - 1.0f || low.z > size.y - 1.0f) return false;
  // Where the ray enters the extent's xz rectangle.
  float t_enter = 0.0f;
  for (int axis : {0, 2}) {
    const float extent = axis == 0 ? size.x : size.y;
    if (eye[axis] < 0.0f) t_enter = std::max(t_enter, -eye[axis] / dir[axis]);
    if (eye[axis] > extent) t_enter = std::max(t_enter, (extent - eye[axis]) / dir[axis]);
  }
  const glm::vec3 enter = eye + dir * t_enter;
  const double edge_error_m =
      detail.error_px * glm::length(enter - eye) / detail.pixels_per_unit_slope;
  return enter.y > terrain.height_at_m(enter.x, enter.z) + edge_error_m + 0.5;
}

TEST_F(TerrainCracks, NoClearColourBelowTheHorizonAtAnyLodTransition) {
  const Terrain terrain = tarn::testing::lod_landscape(1025);
  auto renderer = TerrainRenderer::create(terrain);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message();
  const TerrainLodTree tree(terrain);
  float lowest_m = 1e9f;
  for (int j = 0; j < terrain.heightmap.height; ++j)
    for (int i = 0; i < terrain.heightmap.width; ++i)
      lowest_m = std::min(lowest_m, static_cast<float>(terrain.sample_height_m(i, j)));

  const std::vector<Shot> shots = {
      {{1024.0f, 260.0f, 150.0f}, {1024.0f, 60.0f, 1100.0f}},   // over the valley, looking along it
      {{200.0f, 170.0f, 260.0f}, {1500.0f, 40.0f, 1600.0f}},    // low, across the whole terrain
      {{1024.0f, 450.0f, -250.0f}, {1024.0f, 0.0f, 1024.0f}},   // high, outside it
      {{1700.0f, 140.0f, 1800.0f}, {1300.0f, 90.0f, 1500.0f}},  // near the ground, looking down
  };
  const SceneLighting lighting;
  gl::RenderTarget target(kWidth, kHeight);
  int checked_views = 0;
  std::set<int> all_levels;
  for (const double error_px : {0.5, 1.5, 6.0}) {
    for (size_t s = 0; s < shots.size(); ++s) {
      const CameraState camera =
          look_at(shots[s].eye_m, shots[s].look_at_m, 55.0f, float(kWidth) / kHeight);
      const TerrainDetail detail = TerrainDetail::of(camera, kHeight, error_px);
      // The views must cross levels, or they test nothing.
      TerrainLodView lod_view;
      lod_view.eye_m = camera.position_m;
      lod_view.pixels_per_unit_slope = detail.pixels_per_unit_slope;
      lod_view.error_px = error_px;
      std::set<int> levels;
      for (const TerrainLodPatch& patch : tree.select(lod_view))
        levels.insert(patch.level);
      EXPECT_GE(levels.size(), 2u) << "shot " << s << " at " << error_px << " px";
      all_levels.insert(levels.begin(), levels.end());

      target.bind();
      glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      renderer->draw(RenderView::of(camera), lighting, detail);
      glDisable(GL_CULL_FACE);
      glDisable(GL_DEPTH_TEST);
      const std::vector<uint8_t> pixels = target.read_rgb8();

      int ground = 0, holes = 0;
      for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
          if (!must_hit_ground(terrain, camera, x, y, lowest_m, detail)) continue;
          ++ground;
          const uint8_t* p = &pixels[(static_cast<size_t>(y) * kWidth + x) * 3];
          if (p[0] == 255 && p[1] == 0 && p[2] == 255) ++holes;
        }
      }
      EXPECT_GT(ground, kWidth * kHeight / 4) << "shot " << s;
      EXPECT_EQ(holes, 0) << holes << " clear pixels below the horizon, shot " << s << " at "
                          << error_px << " px";
      if (holes > 0) {
        if (const char* dump = std::getenv("TARN_TEST_DUMP")) {
          (void)write_png_rgb8(std::string(dump) + "/cracks-" + std::to_string(s) + "-" +
                                   std::to_string(static_cast<int>(error_px)) + ".png",
                               kWidth, kHeight, pixels);
        }
      }
      ++checked_views;
    }
  }
  EXPECT_EQ(checked_views, 12);
  EXPECT_GE(all_levels.size(), 5u);
}

}  // namespace
}  // namespace tarn::render
