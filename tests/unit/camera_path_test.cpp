// Camera-path sampling: through every key, held at the ends, smooth and wrapping on loops.

#include <gtest/gtest.h>

#include "core/camera.h"
#include "level/camera_path.h"

namespace tarn {
namespace {

CameraPath three_keys() {
  CameraPath path;
  path.keys = {CameraKey{0.0, {0, 10, 0}, {5, 0, 5}}, CameraKey{2.0, {20, 10, 0}, {5, 0, 5}},
               CameraKey{5.0, {20, 30, 40}, {0, 0, 0}}};
  return path;
}

void expect_near(glm::dvec3 a, glm::dvec3 b, double tolerance = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraPath, PassesThroughEveryKey) {
  const CameraPath path = three_keys();
  for (const CameraKey& key : path.keys) {
    const CameraPose pose = sample_camera_path(path, key.t_s);
    expect_near(pose.position_m, key.position_m);
    expect_near(pose.look_at_m, key.look_at_m);
  }
}

TEST(CameraPath, HoldsTheEndPosesOutsideItsTimeSpan) {
  const CameraPath path = three_keys();
  expect_near(sample_camera_path(path, -3.0).position_m, path.keys.front().position_m);
  expect_near(sample_camera_path(path, 99.0).position_m, path.keys.back().position_m);
}

TEST(CameraPath, ASingleKeyIsAFixedCamera) {
  CameraPath path;
  path.keys = {CameraKey{1.0, {1, 2, 3}, {4, 5, 6}}};
  expect_near(sample_camera_path(path, 0.0).position_m, {1, 2, 3});
  expect_near(sample_camera_path(path, 7.0).look_at_m, {4, 5, 6});
}

TEST(CameraPath, KeysOnALineGiveMotionAlongTheLine) {
  CameraPath path;
  path.keys = {CameraKey{0.0, {0, 0, 0}, {0, 0, -1}}, CameraKey{1.0, {10, 0, 0}, {0, 0, -1}},
               CameraKey{2.0, {20, 0, 0}, {0, 0, -1}}};
  // Evenly spaced collinear keys: Catmull-Rom reduces to uniform motion.
  expect_near(sample_camera_path(path, 0.5).position_m, {5, 0, 0});
  expect_near(sample_camera_path(path, 1.25).position_m, {12.5, 0, 0});
}

TEST(CameraPath, IsContinuousAcrossKeys) {
  const CameraPath path = three_keys();
  const double eps = 1e-6;
  const glm::dvec3 before = sample_camera_path(path, 2.0 - eps).position_m;
  const glm::dvec3 after = sample_camera_path(path, 2.0 + eps).position_m;
  EXPECT_LT(glm::length(after - before), 1e-3);
}

TEST(CameraPath, ALoopWrapsAround) {
  CameraPath path;
  path.loop = true;
  path.keys = {CameraKey{0.0, {0, 5, 0}, {0, 0, 1}}, CameraKey{1.0, {10, 5, 0}, {0, 0, 1}},
               CameraKey{2.0, {0, 5, 0}, {0, 0, 1}}};
  expect_near(sample_camera_path(path, 2.5).position_m, sample_camera_path(path, 0.5).position_m);
  expect_near(sample_camera_path(path, -0.5).position_m, sample_camera_path(path, 1.5).position_m);
  EXPECT_DOUBLE_EQ(camera_path_duration_s(path), 2.0);
}

TEST(Camera, OrbitLooksAtItsTarget) {
  OrbitRig rig;
  rig.target_m = {100, 20, 50};
  rig.yaw_rad = 0.7f;
  rig.pitch_rad = 0.4f;
  rig.distance_m = 80.0f;
  const CameraState camera = rig.camera(50.0f, 1.5f, 1000.0f);
  EXPECT_NEAR(glm::length(camera.position_m - rig.target_m), 80.0f, 1e-3f);
  EXPECT_GT(camera.position_m.y, rig.target_m.y);  // positive pitch: looking down
  const glm::vec4 clip = camera.view_projection() * glm::vec4(rig.target_m, 1.0f);
  EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-4f);  // the target is in the middle of the screen
  EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-4f);
}

TEST(Camera, FlyMovesAlongItsView) {
  FlyRig rig;
  rig.yaw_rad = 0.0f;  // looking along -Z
  rig.move({0.0f, 0.0f, 10.0f});
  EXPECT_NEAR(rig.position_m.z, -10.0f, 1e-5f);
  rig.move({3.0f, 2.0f, 0.0f});
  EXPECT_NEAR(rig.position_m.x, 3.0f, 1e-5f);  // right of -Z is +X
  EXPECT_NEAR(rig.position_m.y, 2.0f, 1e-5f);
}

}  // namespace
}  // namespace tarn
