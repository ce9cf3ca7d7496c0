#pragma once
// The pool test level with a world and a renderer for it, as the GL tests of the water shader
// set it up (header-only; needs the suite's GL context).

#include <gtest/gtest.h>

#include <memory>

#include "pool_level.h"
#include "render/scene_renderer.h"
#include "world/world.h"

namespace tarn::testing {

struct PoolScene {
  Level level;
  world::PropAssets assets;
  std::unique_ptr<world::World> world;
  std::unique_ptr<render::SceneRenderer> scene;

  // Fills the members; a failure is reported through gtest (check with HasFatalFailure).
  void create() {
    level = make_pool_level();
    auto made_world = world::World::create(level, assets);
    ASSERT_TRUE(made_world.ok()) << made_world.error().message();
    world = std::make_unique<world::World>(std::move(*made_world));
    auto made_scene = render::SceneRenderer::create(level, assets, ".");
    ASSERT_TRUE(made_scene.ok()) << made_scene.error().message();
    scene = std::make_unique<render::SceneRenderer>(std::move(*made_scene));
  }
};

}  // namespace tarn::testing
