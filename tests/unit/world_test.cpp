// The world (runtime/world): a level's water simulated per painted surface, drops and picks,
// the fixed step clock, edits taken in place (only touched surfaces restart), and the frame
// state it hands the renderer. No GL.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "level/level_io.h"
#include "water_fixture.h"
#include "world/fixed_step.h"
#include "world/world.h"

namespace tarn::world {
namespace {

using testing::free_point;
using testing::max_abs;

const LoadedLevel& twin_lakes() {
  static const LoadedLevel loaded = [] {
    auto result = load_level(std::string(TARN_SOURCE_DIR) + "/levels/twin-lakes");
    EXPECT_TRUE(result.ok()) << result.error().message();
    return result.ok() ? *result : LoadedLevel{};
  }();
  return loaded;
}

WaterSimulation make_water(int threads = 0, bool gpu = false) {
  auto water = WaterSimulation::create(twin_lakes().level, {threads, gpu});
  EXPECT_TRUE(water.ok()) << water.error().message();
  return std::move(water).value();
}

std::vector<float> heights(const WaterSimulation& water, size_t index) {
  const auto h = water.display_heights(index);
  return {h.begin(), h.end()};
}

World make_world(PropAssets& assets) {
  WorldOptions options;
  options.level_folder = twin_lakes().folder;
  auto world = World::create(twin_lakes().level, assets, options);
  EXPECT_TRUE(world.ok()) << world.error().message();
  return std::move(world).value();
}

TEST(WorldWater, SimulatesEveryPaintedSurface) {
  const Level& level = twin_lakes().level;
  const WaterSimulation cpu = make_water();
  ASSERT_EQ(cpu.surfaces().size(), level.water.surfaces.size());
  for (size_t k = 0; k < cpu.surfaces().size(); ++k) {
    const WaterSimulation::Surface& s = cpu.surfaces()[k];
    EXPECT_EQ(s.id, level.water.surfaces[k].id);
    EXPECT_FLOAT_EQ(s.level_m, static_cast<float>(level.water.surfaces[k].level_m));
    EXPECT_FALSE(s.on_gpu);
    EXPECT_GE(s.width, 3);
    EXPECT_GE(s.height, 3);
    // The drawn grid reaches past the painted samples, so the mask decides where water ends.
    EXPECT_LE(s.outer_m.x, s.origin_m.x);
    EXPECT_GE(s.outer_m.z, s.origin_m.x + static_cast<float>(s.width - 1) * s.cell_m);
  }
  // Left to the GPU: the world keeps the geometry and queues the work.
  WaterSimulation gpu = make_water(0, true);
  for (const WaterSimulation::Surface& s : gpu.surfaces())
    EXPECT_TRUE(s.on_gpu);
  ASSERT_TRUE(gpu.drop(free_point(gpu, 0), 2.0f, 0.4f));
  gpu.step(1.0 / 60.0);
  gpu.step(1.0 / 60.0);
  const GpuWork work = gpu.take_gpu_work();
  EXPECT_EQ(work.steps_s.size(), 2u);
  ASSERT_EQ(work.drops.size(), 1u);
  EXPECT_EQ(work.drops[0].before_step, 0u);
  EXPECT_TRUE(gpu.take_gpu_work().empty()) << "taken once";
  EXPECT_TRUE(gpu.display_heights(0).empty()) << "GPU heights live on the GPU";
}

// Props on a GPU surface: the world floats them on its still heights and hands the GPU their
// interaction each step (GpuWork's obstacles and pushes, the step they belong to) and keeps
// their wake ripples for the renderer; nothing is pinned or pushed in the CPU's copy.
TEST(WorldWater, PropsOnAGpuSurfaceQueueTheirInteraction) {
  WaterSimulation gpu = make_water(0, true);
  PropAssets assets;
  assets.load_for(twin_lakes().level, twin_lakes().folder);
  const size_t lower = *gpu.index_of(2);
  std::vector<uint8_t> pinned_before(gpu.field(lower).pinned().begin(),
                                     gpu.field(lower).pinned().end());
  gpu.set_props(
      sim::PropMotion(twin_lakes().level, assets.shapes(twin_lakes().level, twin_lakes().folder)));
  for (int s = 0; s < 30; ++s)
    gpu.step(1.0 / 60.0);
  const GpuWork work = gpu.take_gpu_work();
  ASSERT_EQ(work.steps_s.size(), 30u);
  // The jetty and three rocks stand in the lower lake: four boxes a step.
  size_t lower_obstacles = 0;
  for (const GpuWork::Obstacle& o : work.obstacles) {
    EXPECT_LT(o.step, 30u);
    if (o.surface_id == 2) ++lower_obstacles;
  }
  EXPECT_EQ(lower_obstacles, 4u * 30u);
  // The boat pushes the lower lake every step (and the crate as it bobs).
  std::vector<bool> pushed(30, false);
  for (const GpuWork::Push& p : work.pushes) {
    EXPECT_EQ(p.surface_id, 2);
    EXPECT_FLOAT_EQ(p.push.dt_s, 1.0f / 60.0f);
    pushed[p.step] = true;
  }
  EXPECT_EQ(std::count(pushed.begin(), pushed.end(), true), 30);
  EXPECT_GT(gpu.ripples(lower).size(), 0u) << "the boat's wake";
  EXPECT_EQ(max_abs(gpu.field(lower).heights()), 0.0f) << "the CPU's copy stays still";
  EXPECT_TRUE(
      std::equal(pinned_before.begin(), pinned_before.end(), gpu.field(lower).pinned().begin()))
      << "obstacles go to the GPU, not into the CPU's copy";
}

TEST(WorldWater, StillWaterStaysFlat) {
  WaterSimulation water = make_water();
  for (int s = 0; s < 10; ++s)
    water.step(1.0 / 60.0);
  for (size_t k = 0; k < water.surfaces().size(); ++k)
    EXPECT_EQ(max_abs(water.display_heights(k)), 0.0f);
}

TEST(WorldWater, DropLandsOnTheSurfaceThatHasWaterThere) {
  WaterSimulation water = make_water();
  const glm::vec2 point = free_point(water, 1);
  const uint64_t before = water.heights_version(1);
  ASSERT_TRUE(water.drop(point, 2.0f, 0.4f));
  EXPECT_NE(water.heights_version(1), before) << "the renderer must re-upload";
  EXPECT_EQ(max_abs(water.display_heights(0)), 0.0f);
  EXPECT_NEAR(max_abs(water.display_heights(1)), 0.4f, 0.05f);
  EXPECT_EQ(max_abs(water.display_heights(2)), 0.0f);
  EXPECT_FALSE(water.drop(glm::vec2(-50.0f, -50.0f), 2.0f, 0.4f)) << "off the terrain";
}

TEST(WorldWater, RepeatsBitForBitWhateverTheThreadCount) {
  WaterSimulation one = make_water(1);
  WaterSimulation three = make_water(3);
  const glm::vec2 point = free_point(one, 0);
  one.drop(point, 2.0f, 0.4f);
  three.drop(point, 2.0f, 0.4f);
  for (int s = 0; s < 30; ++s) {
    one.step(0.5);  // sub-stepped
    three.step(0.5);
  }
  EXPECT_EQ(heights(one, 0), heights(three, 0));
}

TEST(WorldWater, PickHitsTheFreeWaterUnderTheCursor) {
  const WaterSimulation water = make_water();
  const glm::vec2 point = free_point(water, 2);
  const float level = water.surfaces()[2].level_m;
  // Above the point, looking at it at an angle, so the ray is not vertical.
  const glm::vec3 target(point.x, level, point.y);
  const CameraState camera = look_at(target + glm::vec3(10.0f, 30.0f, 20.0f), target, 55.0f, 1.5f);
  auto hit = water.pick(ray_through_ndc(camera, glm::dvec2(0.0)));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->surface_id, water.surfaces()[2].id);
  EXPECT_NEAR(hit->point_m.x, target.x, 1e-3);
  EXPECT_NEAR(hit->point_m.y, target.y, 1e-3);
  EXPECT_NEAR(hit->point_m.z, target.z, 1e-3);
  // Looking up into the sky there is no water.
  const CameraState up = look_at(target + glm::vec3(0.0f, 5.0f, 0.0f),
                                 target + glm::vec3(3.0f, 50.0f, 0.0f), 55.0f, 1.5f);
  EXPECT_FALSE(water.pick(ray_through_ndc(up, glm::dvec2(0.0))).has_value());
}

TEST(Picking, NdcRayGoesThroughTheImageCentreAlongTheViewDirection) {
  const CameraState camera =
      look_at(glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(4.0f, -1.0f, 7.0f), 60.0f, 2.0f);
  const Ray ray = ray_through_ndc(camera, glm::dvec2(0.0));
  EXPECT_NEAR(glm::length(ray.direction - glm::dvec3(camera.forward)), 0.0, 1e-4);
  EXPECT_NEAR(glm::length(glm::cross(ray.origin_m - glm::dvec3(camera.position_m),
                                     glm::dvec3(camera.forward))),
              0.0, 1e-3);
  // The right edge of the image is to the camera's right.
  const Ray right = ray_through_ndc(camera, glm::dvec2(1.0, 0.0));
  EXPECT_GT(glm::dot(right.direction, glm::dvec3(glm::cross(camera.forward, camera.up))), 0.1);
  // A pixel and its normalised device coordinates give one ray.
  const Ray pixel = ray_through_pixel(camera, {300.0, 50.0}, {400.0, 200.0});
  const Ray ndc = ray_through_ndc(camera, {0.5, 0.5});
  EXPECT_NEAR(glm::length(pixel.direction - ndc.direction), 0.0, 1e-12);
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

// Waves on every surface, then an edit: which surfaces kept their waves?
std::vector<bool> surfaces_still_moving(const World& world) {
  std::vector<bool> moving;
  for (size_t k = 0; k < world.water().surfaces().size(); ++k)
    moving.push_back(max_abs(world.water().display_heights(k)) > 1e-4f);
  return moving;
}

void make_waves(World& world) {
  for (size_t k = 0; k < world.water().surfaces().size(); ++k)
    ASSERT_TRUE(world.drop(free_point(world.water(), k), 2.0f, 0.4f));
  for (int s = 0; s < 5; ++s)
    world.step(1.0 / 60.0);
}

TEST(World, AMaskEditRebuildsOnlyTheSurfaceItTouched) {
  PropAssets assets;
  World world = make_world(assets);
  make_waves(world);
  ASSERT_EQ(surfaces_still_moving(world), std::vector<bool>(world.water().surfaces().size(), true));
  const std::vector<uint64_t> layouts_before = [&] {
    std::vector<uint64_t> v;
    for (const auto& s : world.water().surfaces())
      v.push_back(s.layout_version);
    return v;
  }();

  // Dry one sample of the second surface.
  Level edited = world.level();
  const int id = world.water().surfaces()[1].id;
  const auto at = std::find(edited.water.mask.ids.begin(), edited.water.mask.ids.end(), id);
  ASSERT_NE(at, edited.water.mask.ids.end());
  *at = 0;
  ASSERT_TRUE(world.update_level(edited, twin_lakes().folder, assets).ok());

  const std::vector<bool> moving = surfaces_still_moving(world);
  for (size_t k = 0; k < moving.size(); ++k) {
    const bool touched = world.water().surfaces()[k].id == id;
    EXPECT_EQ(moving[k], !touched) << "surface " << world.water().surfaces()[k].id;
    EXPECT_EQ(world.water().surfaces()[k].layout_version != layouts_before[k], touched);
  }
  EXPECT_EQ(world.level().water.mask, edited.water.mask);
}

TEST(World, ASettingEditRebuildsThatSurfaceAndAScheduleEditNone) {
  PropAssets assets;
  World world = make_world(assets);
  make_waves(world);
  Level edited = world.level();
  edited.water.surfaces[0].fog.density *= 2.0;
  edited.schedule.captures_per_frame = 1;
  ASSERT_TRUE(world.update_level(edited, twin_lakes().folder, assets).ok());
  const std::vector<bool> moving = surfaces_still_moving(world);
  EXPECT_FALSE(moving[0]);
  for (size_t k = 1; k < moving.size(); ++k)
    EXPECT_TRUE(moving[k]) << k;
  EXPECT_EQ(world.schedule().budget.captures_per_frame, 1);
  EXPECT_FLOAT_EQ(world.water().surfaces()[0].fog_density,
                  static_cast<float>(edited.water.surfaces[0].fog.density));
}

TEST(World, AnotherTerrainIsRefused) {
  PropAssets assets;
  World world = make_world(assets);
  Level other = world.level();
  other.terrain.height_m.y += 1.0;
  EXPECT_FALSE(world.update_level(other, twin_lakes().folder, assets).ok());
}

// Looking at the terrain's centre from above and to the south: every lake in view.
CameraState over_the_terrain(const World& world) {
  const Terrain& terrain = world.level().terrain;
  const glm::vec3 centre(terrain.size_m.x / 2, 60.0f, terrain.size_m.y / 2);
  return look_at(centre + glm::vec3(0.0f, 120.0f, 200.0f), centre, 55.0f, 16.0f / 9.0f);
}

TEST(World, FrameStateCarriesThePlanAndItsCaptures) {
  PropAssets assets;
  World world = make_world(assets);
  const CameraState camera = over_the_terrain(world);
  const FrameState frame = world.frame(0, camera, 0.0);
  ASSERT_FALSE(frame.plan.captured_groups.empty());
  ASSERT_EQ(frame.captures.size(), frame.plan.captured_groups.size());
  for (size_t k = 0; k < frame.captures.size(); ++k) {
    EXPECT_EQ(frame.captures[k].group, frame.plan.captured_groups[k]);
    EXPECT_GT(frame.captures[k].scale, 0.0);
    // The renderer keys the capture's slot by the number the plan's blend state names.
    const auto g = std::find_if(frame.plan.groups.begin(), frame.plan.groups.end(),
                                [&](const auto& p) { return p.id == frame.captures[k].group; });
    ASSERT_NE(g, frame.plan.groups.end());
    EXPECT_EQ(frame.captures[k].sequence, g->blend.b->sequence);
    EXPECT_EQ(frame.captures[k].sequence, k + 1);
  }
  EXPECT_EQ(frame.prop_poses.size(), world.level().props.size());
  EXPECT_EQ(frame.water, &world.water());
  ASSERT_NE(world.last_plan(0), nullptr);
  EXPECT_EQ(world.last_plan(0)->captured_groups, frame.plan.captured_groups);
  EXPECT_EQ(world.last_plan(1), nullptr) << "views plan apart";

  // With reflections off the plan is still made (traces show it) but nothing is captured.
  RenderSettings off = world.render_settings();
  off.effects.reflection = false;
  world.set_render_settings(off);
  const FrameState dark = world.frame(1, camera, 0.0);
  EXPECT_FALSE(dark.plan.captured_groups.empty());
  EXPECT_TRUE(dark.captures.empty());
}

TEST(World, AnEditedLevelShowsEachGroupsNextCaptureAtOnce) {
  PropAssets assets;
  World world = make_world(assets);
  const CameraState camera = over_the_terrain(world);
  auto alone = [](const FrameState& f) {
    for (const auto& g : f.plan.groups) {
      if (g.captured && g.blend.b_alone) return true;
    }
    return false;
  };
  EXPECT_TRUE(alone(world.frame(0, camera, 0.0)));  // first captures
  for (int k = 1; k <= 10; ++k)
    world.frame(0, camera, k / 60.0);
  EXPECT_FALSE(alone(world.frame(0, camera, 11 / 60.0)));
  Level edited = world.level();
  edited.water.surfaces[0].fog.density += 0.01;
  ASSERT_TRUE(world.update_level(edited, twin_lakes().folder, assets).ok());
  EXPECT_TRUE(alone(world.frame(0, camera, 12 / 60.0)));
}

// GPU occlusion: the renderer reports frame N's visible water pixels after drawing frame N + 1,
// and frame N + 2 plans with them (a surface absent from the count: 0); a count older than that
// lag is not used (the re-test could miss water that came into view since), nor any with
// measured occlusion off.
TEST(World, PlansWithTheVisiblePixelsMeasuredTwoFramesBefore) {
  PropAssets assets;
  World world = make_world(assets);
  const CameraState camera = over_the_terrain(world);
  ASSERT_GE(world.level().water.surfaces.size(), 2u);
  const int first = world.level().water.surfaces[0].id;
  auto visible_px = [&](const FrameState& f, int id) {
    const auto s = std::find_if(f.plan.surfaces.begin(), f.plan.surfaces.end(),
                                [&](const auto& p) { return p.id == id; });
    EXPECT_NE(s, f.plan.surfaces.end());
    return s->visible_px;
  };
  const FrameState f0 = world.frame(0, camera, 0.0);
  EXPECT_EQ(f0.frame_index, 0u);
  EXPECT_TRUE(f0.measure_visible_px);
  EXPECT_FALSE(visible_px(f0, first)) << "nothing measured yet: the bounds";
  world.report(0, {});
  world.frame(0, camera, 1 / 60.0);
  FrameReport counted;
  counted.visible_px = MeasuredVisiblePx{0, {{first, 1234.0}}};  // frame 0's, read after frame 1
  world.report(0, counted);
  const FrameState f2 = world.frame(0, camera, 2 / 60.0);
  EXPECT_EQ(f2.frame_index, 2u);
  EXPECT_EQ(visible_px(f2, first), 1234.0);
  for (const auto& s : f2.plan.surfaces) {
    if (s.id == first) continue;
    EXPECT_EQ(s.visible_px, 0.0) << "surface " << s.id << " was not drawn";
  }
  world.report(0, {});
  const FrameState f3 = world.frame(0, camera, 3 / 60.0);  // frame 0's count is 3 frames old
  EXPECT_FALSE(visible_px(f3, first));

  world.set_measured_occlusion(false);
  FrameReport late;
  late.visible_px = MeasuredVisiblePx{f3.frame_index - 1, {{first, 5.0}}};
  world.report(0, late);
  const FrameState off = world.frame(0, camera, 4 / 60.0);
  EXPECT_FALSE(off.measure_visible_px);
  EXPECT_FALSE(visible_px(off, first));
}

TEST(World, FloatingPropsMoveTheirPoseWhenStepped) {
  PropAssets assets;
  World world = make_world(assets);
  const Level& level = world.level();
  const auto boat = std::find_if(level.props.begin(), level.props.end(),
                                 [](const Prop& p) { return !p.path.keys.empty(); });
  ASSERT_NE(boat, level.props.end()) << "twin-lakes has a boat on a path";
  const size_t index = static_cast<size_t>(boat - level.props.begin());
  const CameraState camera = look_at(glm::vec3(0, 100, 0), glm::vec3(100, 0, 100), 55.0f, 1.5f);
  const glm::mat4 start = world.frame(0, camera, 0.0).prop_poses[index];
  EXPECT_EQ(start, prop_placement(*boat)) << "placed where the level puts it until stepped";
  for (int s = 0; s < 60; ++s)
    world.step(1.0 / 30.0);
  const glm::mat4 later = world.frame(0, camera, 2.0).prop_poses[index];
  EXPECT_GT(glm::length(glm::vec3(later[3]) - glm::vec3(start[3])), 1.0f) << "the boat sails";
}

}  // namespace
}  // namespace tarn::world
