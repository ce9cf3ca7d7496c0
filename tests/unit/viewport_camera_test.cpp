// The editor viewport's camera math (editor/ui/viewport_camera.h): zoom toward the point under
// the cursor, framing a sphere (the selected surface's painted samples, a prop), mouse look and
// the fly step with its dt.

#include "ui/viewport_camera.h"

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "level/framing.h"
#include "level_fixture.h"

namespace tarn::editor {
namespace {

constexpr float kAspect = 16.0f / 9.0f;

// Where a world point lands on screen, in normalised device coordinates.
glm::vec2 ndc_of(const CameraState& camera, glm::vec3 point_m) {
  const glm::vec4 clip = camera.view_projection() * glm::vec4(point_m, 1.0f);
  return glm::vec2(clip) / clip.w;
}

ViewportCamera framed_on(const Terrain& terrain) {
  ViewportCamera camera;
  camera.frame(terrain, kAspect);
  return camera;
}

Terrain square_terrain(double side_m) {
  Terrain terrain;
  terrain.size_m = {side_m, side_m};
  return terrain;
}

TEST(ViewportCamera, WheelZoomKeepsThePointUnderTheCursorOnItsPixel) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  // A point off the view's centre (down and to the right of it on screen).
  const glm::vec3 point_m{330.0f, 10.0f, 330.0f};
  const glm::vec2 before = ndc_of(camera.camera(kAspect), point_m);
  ASSERT_GT(glm::length(before), 0.1f) << "the test point must not be at the view's centre";
  const float eye_to_point_before = glm::distance(camera.eye_m(), point_m);

  camera.zoom_steps_toward(3.0f, point_m);
  const glm::vec2 after = ndc_of(camera.camera(kAspect), point_m);
  EXPECT_NEAR(after.x, before.x, 1e-4f);
  EXPECT_NEAR(after.y, before.y, 1e-4f);
  // Nearer by the wheel's factor (0.88 a step).
  EXPECT_NEAR(glm::distance(camera.eye_m(), point_m), eye_to_point_before * 0.88f * 0.88f * 0.88f,
              1e-2f);

  // Zooming toward the view's centre instead moves that point outwards on screen.
  ViewportCamera centred = framed_on(square_terrain(512.0));
  centred.zoom_steps(3.0f);
  EXPECT_GT(glm::length(ndc_of(centred.camera(kAspect), point_m)), glm::length(before) + 0.05f);
}

TEST(ViewportCamera, ZoomTowardAPointStopsAtTheClosestDistanceWithThePointStillInPlace) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  const glm::vec3 point_m{300.0f, 5.0f, 280.0f};
  const glm::vec2 before = ndc_of(camera.camera(kAspect), point_m);
  camera.zoom_steps_toward(200.0f, point_m);  // far past the 1 m limit
  EXPECT_FLOAT_EQ(camera.orbit().distance_m, 1.0f);
  const glm::vec2 after = ndc_of(camera.camera(kAspect), point_m);
  EXPECT_NEAR(after.x, before.x, 1e-3f);
  EXPECT_NEAR(after.y, before.y, 1e-3f);
}

TEST(ViewportCamera, ZoomTowardAPointWorksInTopDown) {
  ViewportCamera camera = framed_on(square_terrain(256.0));
  camera.set_top_down(true);
  const glm::vec3 point_m{40.0f, 0.0f, 200.0f};
  const glm::vec2 before = ndc_of(camera.camera(kAspect), point_m);
  camera.zoom_steps_toward(2.0f, point_m);
  const glm::vec2 after = ndc_of(camera.camera(kAspect), point_m);
  EXPECT_NEAR(after.x, before.x, 1e-4f);
  EXPECT_NEAR(after.y, before.y, 1e-4f);
  EXPECT_EQ(camera.camera(kAspect).forward, glm::vec3(0.0f, -1.0f, 0.0f));
}

// Every point of the sphere's silhouette inside the view, its centre at the view's centre, and
// the sphere filling most of the narrower side.
void expect_frames(const ViewportCamera& camera, const FrameSphere& sphere) {
  const CameraState state = camera.camera(kAspect);
  const glm::vec2 centre = ndc_of(state, sphere.centre_m);
  EXPECT_NEAR(centre.x, 0.0f, 1e-4f);
  EXPECT_NEAR(centre.y, 0.0f, 1e-4f);
  // Points of the sphere at right angles to the view direction, as far out as it reaches.
  const glm::vec3 forward = state.forward;
  const glm::vec3 right = glm::normalize(glm::cross(forward, state.up));
  const glm::vec3 up = glm::cross(right, forward);
  float reach = 0.0f;
  for (const glm::vec3 dir : {right, -right, up, -up}) {
    const glm::vec2 p = ndc_of(state, sphere.centre_m + dir * sphere.radius_m);
    EXPECT_LE(std::abs(p.x), 1.0f);
    EXPECT_LE(std::abs(p.y), 1.0f);
    reach = std::max(reach, std::max(std::abs(p.x), std::abs(p.y)));
  }
  EXPECT_GT(reach, 0.7f) << "the framed sphere should fill most of the view";
}

TEST(ViewportCamera, FrameSphereCentresAndFitsItKeepingTheViewDirection) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  camera.rotate_px(120.0f, -40.0f);
  const glm::vec3 forward_before = camera.camera(kAspect).forward;
  const FrameSphere pond{{100.0f, 12.0f, 400.0f}, 15.0f};
  camera.frame_sphere(pond, kAspect);
  EXPECT_NEAR(glm::distance(camera.camera(kAspect).forward, forward_before), 0.0f, 1e-5f);
  expect_frames(camera, pond);
  EXPECT_LT(camera.orbit().distance_m, 100.0f) << "a 15 m pond is framed from close by";

  // The top-down view stays top-down and frames it too.
  camera.set_top_down(true);
  camera.frame_sphere(pond, kAspect);
  expect_frames(camera, pond);
}

TEST(ViewportCamera, FrameSphereNeverComesCloserThanTheSmallestFramedRadius) {
  ViewportCamera camera = framed_on(square_terrain(64.0));
  camera.frame_sphere({{10.0f, 0.0f, 10.0f}, 0.0f}, kAspect);  // one painted sample
  expect_frames(camera, {{10.0f, 0.0f, 10.0f}, ViewportCamera::kMinFrameRadiusM});
}

TEST(ViewportCamera, PaintedSurfaceSphereSpansTheSurfacesSamplesAtItsLevel) {
  // 33 x 33 samples 2 m apart; surface A (id 1, at 10 m) painted on samples i 4..10, j 20..24.
  Level level = testing::grid_level(33, 33, 2.0);
  for (int j = 20; j <= 24; ++j)
    for (int i = 4; i <= 10; ++i)
      level.water.mask.ids[static_cast<size_t>(j) * 33 + i] = 1;
  const std::optional<FrameSphere> sphere = painted_surface_sphere(level, 1);
  ASSERT_TRUE(sphere);
  EXPECT_NEAR(sphere->centre_m.x, 14.0f, 1e-4f);  // samples 4..10 at 8..20 m
  EXPECT_NEAR(sphere->centre_m.z, 44.0f, 1e-4f);  // samples 20..24 at 40..48 m
  EXPECT_NEAR(sphere->centre_m.y, 10.0f, 1e-4f);
  EXPECT_NEAR(sphere->radius_m, 0.5f * std::sqrt(12.0f * 12.0f + 8.0f * 8.0f), 1e-4f);
  // Surface B has nothing painted; surface 7 does not exist.
  EXPECT_FALSE(painted_surface_sphere(level, 2));
  EXPECT_FALSE(painted_surface_sphere(level, 7));
}

TEST(ViewportCamera, PropSphereScalesTheAssetsBoundsAboveThePropsPosition) {
  Prop prop;
  prop.position_m = {5.0, 2.0, -3.0};
  prop.scale = 2.0;
  const FrameSphere sphere = prop_sphere(prop, {-1.0f, 0.0f, -2.0f}, {1.0f, 2.0f, 2.0f});
  EXPECT_NEAR(sphere.centre_m.y, 4.0f, 1e-5f);  // 2 m + the bounds' middle (1) x scale 2
  EXPECT_NEAR(sphere.centre_m.x, 5.0f, 1e-5f);
  EXPECT_NEAR(sphere.radius_m, std::sqrt(4.0f + 4.0f + 16.0f), 1e-5f);  // half of 2 x (2, 2, 4)
}

TEST(ViewportCamera, LookTurnsAboutTheEye) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  const glm::vec3 eye = camera.eye_m();
  const glm::vec3 forward = camera.camera(kAspect).forward;
  camera.look_px(80.0f, 30.0f);
  EXPECT_NEAR(glm::distance(camera.eye_m(), eye), 0.0f, 1e-2f);
  EXPECT_GT(glm::distance(camera.camera(kAspect).forward, forward), 0.1f);
  // Dragging right turns the view right: the new forward has a component along the old right.
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  EXPECT_GT(glm::dot(camera.camera(kAspect).forward, right), 0.1f);
}

TEST(ViewportCamera, FlyStepMovesAtTheSpeedForDtSeconds) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  const glm::vec3 eye = camera.eye_m();
  const glm::vec3 forward = camera.camera(kAspect).forward;
  const float speed = camera.fly_speed_m_per_s(false);
  EXPECT_GE(speed, 2.0f);
  EXPECT_FLOAT_EQ(camera.fly_speed_m_per_s(true), ViewportCamera::kFastFactor * speed);

  camera.fly_step({.forward = 1.0f}, 0.5);  // W for half a second
  EXPECT_NEAR(glm::distance(camera.eye_m(), eye + forward * speed * 0.5f), 0.0f, 1e-2f);
  EXPECT_NEAR(glm::distance(camera.camera(kAspect).forward, forward), 0.0f, 1e-5f)
      << "flying does not turn the view";

  // Two quarter-second steps are one half-second step; Shift goes four times as far.
  ViewportCamera halves = framed_on(square_terrain(512.0));
  halves.fly_step({.right = 1.0f, .up = -1.0f}, 0.25);
  halves.fly_step({.right = 1.0f, .up = -1.0f}, 0.25);
  ViewportCamera whole = framed_on(square_terrain(512.0));
  whole.fly_step({.right = 1.0f, .up = -1.0f}, 0.5);
  EXPECT_NEAR(glm::distance(halves.eye_m(), whole.eye_m()), 0.0f, 1e-2f);
  EXPECT_LT(whole.eye_m().y, eye.y) << "Q flies down";
  ViewportCamera fast = framed_on(square_terrain(512.0));
  fast.fly_step({.right = 1.0f, .up = -1.0f, .fast = true}, 0.5);
  EXPECT_NEAR(glm::distance(fast.eye_m(), eye), 4.0f * glm::distance(whole.eye_m(), eye), 1e-1f);

  // No keys, or no time: no move.
  ViewportCamera still = framed_on(square_terrain(512.0));
  still.fly_step({}, 0.5);
  still.fly_step({.forward = 1.0f}, 0.0);
  EXPECT_EQ(still.eye_m(), eye);
}

TEST(ViewportCamera, FlyStepInTopDownMovesOverTheMap) {
  ViewportCamera camera = framed_on(square_terrain(512.0));
  camera.set_top_down(true);
  const glm::vec3 eye = camera.eye_m();
  const float speed = camera.fly_speed_m_per_s(false);
  camera.fly_step({.forward = 1.0f, .right = 1.0f}, 1.0);  // W + D: north-east
  EXPECT_NEAR(camera.eye_m().x - eye.x, speed, 1e-2f);
  EXPECT_NEAR(camera.eye_m().z - eye.z, -speed, 1e-2f);
  EXPECT_NEAR(camera.eye_m().y, eye.y, 1e-3f);
}

}  // namespace
}  // namespace tarn::editor
