// Buoyancy (floaters on a rigid body) and props in motion on simulated water.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/buoyancy.h"
#include "sim/prop_motion.h"
#include "sim/surface_domain.h"

namespace tarn::sim {
namespace {

constexpr float kDtS = 1.0f / 60.0f;

struct FloatingBox {
  glm::vec3 half{1.0f, 0.5f, 0.75f};  // 2 m x 1 m x 1.5 m
  RigidBody body;
  std::vector<Floater> floaters;
  float volume_m3;

  FloatingBox(float density, glm::ivec3 counts = {4, 2, 3}) {
    body = make_box_body(half, density);
    floaters = spread_floaters_in_box(glm::vec3(0.0f), half, counts);
    volume_m3 = 8.0f * half.x * half.y * half.z;
  }
  void run(const WaterQuery& water, const BuoyancyParams& params, float seconds) {
    for (int k = 0; k < static_cast<int>(seconds / kDtS); ++k) {
      integrate_body(body, floater_forces(body, floaters, volume_m3, params, water), params, kDtS);
    }
  }
};

TEST(Buoyancy, FloaterSubmergedFraction) {
  EXPECT_FLOAT_EQ(floater_submerged_fraction(-1.0f, 0.5f), 0.0f);
  EXPECT_FLOAT_EQ(floater_submerged_fraction(0.25f, 0.5f), 0.25f);
  EXPECT_FLOAT_EQ(floater_submerged_fraction(0.5f, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(floater_submerged_fraction(1.0f, 0.5f), 1.0f);
  EXPECT_FLOAT_EQ(floater_submerged_fraction(3.0f, 0.5f), 1.0f);
}

TEST(Buoyancy, FloatersShareTheBoxAndSpanItsHeight) {
  const auto floaters = spread_floaters_in_box(glm::vec3(0.0f), {1.0f, 0.5f, 0.75f}, {4, 2, 3});
  ASSERT_EQ(floaters.size(), 24u);
  float lowest = 1e9f, highest = -1e9f;
  for (const Floater& f : floaters) {
    lowest = std::min(lowest, f.offset_m.y - f.radius_m);
    highest = std::max(highest, f.offset_m.y + f.radius_m);
  }
  EXPECT_FLOAT_EQ(lowest, -0.5f);
  EXPECT_FLOAT_EQ(highest, 0.5f);
}

TEST(Buoyancy, BoxOfHalfWaterDensitySettlesHalfSubmerged) {
  for (const glm::ivec3 counts : {glm::ivec3(4, 2, 3), glm::ivec3(2, 3, 2), glm::ivec3(3, 4, 3)}) {
    FloatingBox box(500.0f, counts);
    box.body.position_m = glm::vec3(0.0f, 0.4f, 0.0f);  // dropped from above the surface
    box.run(FlatWater(0.0f), BuoyancyParams{}, 20.0f);
    const float height_m = 2.0f * box.half.y;
    const float error = std::abs(box.body.position_m.y) / height_m;  // centre at the waterline
    std::printf("floaters %dx%dx%d: centre %+.5f m, error %.3f %% of the height\n", counts.x,
                counts.y, counts.z, box.body.position_m.y, 100.0 * error);
    EXPECT_LT(error, 0.05f);
    EXPECT_LT(glm::length(box.body.velocity_m_s), 0.01f);
    EXPECT_GT((box.body.orientation * glm::vec3(0, 1, 0)).y, 0.999f);  // stays level
  }
}

TEST(Buoyancy, BoxOfQuarterDensityFloatsHigher) {
  FloatingBox box(250.0f);
  box.run(FlatWater(0.0f), BuoyancyParams{}, 20.0f);
  // A quarter submerged: the centre sits a quarter of the 1 m height above the waterline.
  EXPECT_NEAR(box.body.position_m.y, 0.25f, 0.05f);
}

TEST(Buoyancy, DenserThanWaterSinks) {
  FloatingBox box(1500.0f);
  box.run(FlatWater(0.0f), BuoyancyParams{}, 3.0f);
  EXPECT_LT(box.body.position_m.y, -2.0f);
  EXPECT_LT(box.body.velocity_m_s.y, -0.5f);
}

TEST(Buoyancy, TiltedBoxRightsItself) {
  FloatingBox box(500.0f);
  box.body.orientation = glm::angleAxis(glm::radians(25.0f), glm::vec3(1, 0, 0));
  box.run(FlatWater(0.0f), BuoyancyParams{}, 20.0f);
  EXPECT_GT((box.body.orientation * glm::vec3(0, 1, 0)).y, 0.999f);
}

TEST(Buoyancy, SlipAxisLetsTheBodyGlideAlongIt) {
  BuoyancyParams keel;
  keel.slip_axis_body = glm::vec3(1, 0, 0);
  keel.slip = 1.0f;
  FloatingBox along(500.0f), across(500.0f);
  along.body.velocity_m_s = glm::vec3(2.0f, 0.0f, 0.0f);
  across.body.velocity_m_s = glm::vec3(0.0f, 0.0f, 2.0f);
  along.run(FlatWater(0.0f), keel, 2.0f);
  across.run(FlatWater(0.0f), keel, 2.0f);
  EXPECT_GT(std::abs(along.body.velocity_m_s.x), 1.9f);  // no drag along the keel
  EXPECT_LT(std::abs(across.body.velocity_m_s.z), 0.5f);
}

TEST(Buoyancy, StableAtSixtyHertzForASmallLightProp) {
  // 20 cm cube of density 300: the stiffest case a level is likely to hold.
  const glm::vec3 half(0.1f);
  RigidBody body = make_box_body(half, 300.0f);
  const auto floaters = spread_floaters_in_box(glm::vec3(0.0f), half, {2, 2, 2});
  body.position_m.y = 0.5f;
  for (int k = 0; k < 60 * 20; ++k) {
    integrate_body(body, floater_forces(body, floaters, 0.008f, {}, FlatWater(0.0f)), {}, kDtS);
    ASSERT_TRUE(std::isfinite(body.position_m.y));
  }
  EXPECT_NEAR(body.position_m.y, 0.1f - 0.2f * 0.3f, 0.01f);  // 30 % submerged, within 5 %
  EXPECT_LT(glm::length(body.velocity_m_s), 0.01f);
}

// --- props on simulated water ---

struct Pond {
  Level level;
  HeightField field;
  RippleLayer ripples;
  SurfaceWater water;

  explicit Pond(int size = 64)
      : field(*HeightField::create(size, size, SimParams{Model::kWave, 5.0f, 1.0f, 0.995f, 1.0f})) {
    water = SurfaceWater{1, 0.0f, &field, &ripples};
  }
};

Prop path_prop(glm::dvec3 from, glm::dvec3 to, double duration_s) {
  Prop p;
  p.asset = "boat.glb";
  p.path.keys = {{0.0, from}, {duration_s, to}};
  return p;
}

// |u|-weighted mean distance of the field's disturbance from a point.
float mean_disturbance_distance(const HeightField& field, glm::vec2 from_m) {
  double weighted = 0.0, total = 0.0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      const double u = std::abs(field.heights()[static_cast<size_t>(j) * field.width() + i]);
      const glm::vec2 p = field.origin_m() + glm::vec2(i, j) * field.params().cell_m;
      weighted += u * glm::length(p - from_m);
      total += u;
    }
  }
  return total > 0.0 ? static_cast<float>(weighted / total) : 0.0f;
}

TEST(PropMotion, MovingPropMakesWavesThatTravelAway) {
  Pond pond(96);
  // A 2 m x 1 m x 1 m box half under water, moving 12 m in 3 s, then standing still.
  pond.level.props.push_back(path_prop({30, 0, 48}, {42, 0, 48}, 3.0));
  PropMotion props(pond.level, {PropShape{{-1.0f, -0.5f, -0.5f}, {1.0f, 0.5f, 0.5f}}});
  std::vector<SurfaceWater> surfaces{pond.water};
  double now = 0.0;
  auto run = [&](float seconds) {
    for (int k = 0; k < static_cast<int>(seconds / kDtS); ++k) {
      props.step(surfaces, now, kDtS);
      pond.field.step(kDtS);
      now += kDtS;
    }
  };
  run(3.0f);
  EXPECT_NEAR(props.body(0).position_m.x, 42.0f, 0.1f);
  EXPECT_GT(pond.ripples.size(), 10u);  // a wake along the track
  const glm::vec2 stop(42.0f, 48.0f);
  run(0.5f);
  const float near_s = mean_disturbance_distance(pond.field, stop);
  run(2.0f);
  const float later = mean_disturbance_distance(pond.field, stop);
  std::printf("disturbance mean distance from the prop: %.1f m, 2 s later %.1f m\n", near_s, later);
  EXPECT_GT(later, near_s + 3.0f);
  // Water 20 m to the side of the track has been reached.
  EXPECT_GT(std::abs(pond.field.height_at({36.0f, 68.0f})) +
                std::abs(pond.field.height_at({36.0f, 28.0f})),
            1e-5f);
}

TEST(PropMotion, StillPropLeavesStillWaterStill) {
  Pond pond;
  Prop crate;
  crate.asset = "crate.glb";
  crate.floating = true;
  crate.position_m = {32.0, 0.0, 32.0};  // origin at the box's bottom centre (bounds below)
  crate.density_kg_m3 = 500.0;
  pond.level.props.push_back(crate);
  // Bounds from y = -0.5 to 0.5 around the origin: it starts exactly at equilibrium.
  PropMotion props(pond.level, {PropShape{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}});
  std::vector<SurfaceWater> surfaces{pond.water};
  for (int k = 0; k < 120; ++k)
    props.step(surfaces, k * double{kDtS}, kDtS);
  EXPECT_NEAR(props.body(0).position_m.y, 0.0f, 0.01f);
  EXPECT_EQ(pond.ripples.size(), 0u);
}

TEST(PropMotion, FloatingCrateBobsOnAPassingWave) {
  Pond pond;
  Prop crate;
  crate.asset = "crate.glb";
  crate.floating = true;
  crate.position_m = {32.0, 0.0, 32.0};
  pond.level.props.push_back(crate);
  PropMotion props(pond.level, {PropShape{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}});
  std::vector<SurfaceWater> surfaces{pond.water};
  pond.field.add_drop({24.0f, 32.0f}, 4.0f, 0.5f);
  float lowest = 1e9f, highest = -1e9f;
  for (int k = 0; k < 240; ++k) {
    props.step(surfaces, k * double{kDtS}, kDtS);
    pond.field.step(kDtS);
    lowest = std::min(lowest, props.body(0).position_m.y);
    highest = std::max(highest, props.body(0).position_m.y);
  }
  std::printf("crate bobbed between %+.3f and %+.3f m\n", lowest, highest);
  EXPECT_GT(highest - lowest, 0.05f);
}

TEST(PropMotion, SinkingPropRestsOnTheTerrain) {
  Pond pond;
  pond.level.terrain.size_m = {64.0, 64.0};
  pond.level.terrain.height_m = {-5.0, 5.0};
  pond.level.terrain.heightmap = Heightmap{2, 2, {0.0f, 0.0f, 0.0f, 0.0f}, SampleFormat::kFloat};
  Prop anchor;
  anchor.asset = "anchor.glb";
  anchor.floating = true;
  anchor.density_kg_m3 = 3000.0;
  anchor.position_m = {32.0, 0.0, 32.0};
  pond.level.props.push_back(anchor);
  PropMotion props(pond.level, {PropShape{{-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}}});
  std::vector<SurfaceWater> surfaces{pond.water};
  for (int k = 0; k < 600; ++k)
    props.step(surfaces, k * double{kDtS}, kDtS);
  EXPECT_NEAR(props.vertical_extent_m(0).x, -5.0f, 0.05f);
}

TEST(PropMotion, ObstaclesThroughTheSurfacePinCellsAndSunkenOnesDoNot) {
  Pond pond;
  Prop rock;
  rock.asset = "rock.glb";
  rock.obstacle = true;
  rock.position_m = {20.0, 0.0, 20.0};
  pond.level.props.push_back(rock);
  rock.position_m = {40.0, -3.0, 40.0};  // wholly under water
  pond.level.props.push_back(rock);
  const PropShape shape{{-2.0f, -1.0f, -2.0f}, {2.0f, 1.0f, 2.0f}};
  PropMotion props(pond.level, {shape, shape});
  std::vector<SurfaceWater> surfaces{pond.water};
  EXPECT_EQ(props.pin_obstacles(surfaces), 25);  // 5 x 5 cell centres in a 4 m square
  EXPECT_TRUE(pond.field.is_pinned(20, 20));
  EXPECT_FALSE(pond.field.is_pinned(40, 40));
}

TEST(PropMotion, WavesBounceOffAnObstacle) {
  // A ring dropped 12 m in front of a pinned rock, with and without the rock: the rock sends
  // a wave back towards the drop and shadows the water behind it.
  auto run = [](bool with_rock) {
    Pond pond(96);
    Prop rock;
    rock.asset = "rock.glb";
    rock.obstacle = true;
    rock.position_m = {60.0, 0.0, 48.0};
    pond.level.props.push_back(rock);
    PropMotion props(pond.level, {PropShape{{-3.0f, -2.0f, -6.0f}, {3.0f, 1.0f, 6.0f}}});
    std::vector<SurfaceWater> surfaces{pond.water};
    if (with_rock) {
      EXPECT_GT(props.pin_obstacles(surfaces), 50);
    }
    pond.field.add_drop({45.0f, 48.0f}, 3.0f, 0.5f);
    // c = 5 m/s: the front reaches the rock's face (12 m) after 2.4 s and is back at the
    // drop after 4.8 s; measured at 4.5 s, 3 m in front of the drop point on the way back.
    for (int k = 0; k < static_cast<int>(4.5f / kDtS); ++k)
      pond.field.step(kDtS);
    return std::pair(pond.field.height_at({48.0f, 48.0f}), pond.field.height_at({72.0f, 48.0f}));
  };
  const auto [front_open, behind_open] = run(false);
  const auto [front_rock, behind_rock] = run(true);
  std::printf("in front: %+.4f m open, %+.4f m with the rock; behind: %+.4f / %+.4f m\n",
              front_open, front_rock, behind_open, behind_rock);
  EXPECT_GT(std::abs(front_rock - front_open), 2e-3f);             // the reflected wave
  EXPECT_LT(std::abs(behind_rock), 0.5f * std::abs(behind_open));  // the rock's shadow
}

TEST(PropMotion, MissingAssetLeavesThePropOut) {
  Pond pond;
  pond.level.props.push_back(path_prop({10, 0, 10}, {50, 0, 10}, 2.0));
  PropMotion props(pond.level, {std::nullopt});
  std::vector<SurfaceWater> surfaces{pond.water};
  for (int k = 0; k < 60; ++k)
    props.step(surfaces, k * double{kDtS}, kDtS);
  EXPECT_FALSE(props.present(0));
  EXPECT_EQ(pond.ripples.size(), 0u);
}

TEST(PropMotion, PathPropFacesAlongThePath) {
  Pond pond;
  pond.level.props.push_back(path_prop({32, 0, 10}, {32, 0, 50}, 10.0));  // along +Z
  PropMotion props(pond.level, {PropShape{{-1.0f, -0.5f, -0.5f}, {1.0f, 0.5f, 0.5f}}});
  std::vector<SurfaceWater> surfaces{pond.water};
  for (int k = 0; k < 60; ++k)
    props.step(surfaces, k * double{kDtS}, kDtS);
  const glm::vec3 forward = props.body(0).orientation * glm::vec3(1, 0, 0);
  EXPECT_NEAR(forward.z, 1.0f, 1e-4f);
  const glm::vec4 nose = props.model_matrix(0) * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(nose.z - props.body(0).position_m.z, 1.0f, 1e-4f);
}

}  // namespace
}  // namespace tarn::sim
