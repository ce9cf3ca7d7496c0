// The reflection camera: where a capture sees a point must be where the main camera sees that
// point's mirror image, and the oblique near plane must cut exactly at the (lowered) plane.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "reflect/mirror.h"

namespace tarn::reflect {
namespace {

glm::vec3 ndc(const glm::mat4& view_projection, glm::vec3 p) {
  const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}

CameraState test_camera() {
  return look_at({12.0f, 9.0f, 30.0f}, {-4.0f, 2.0f, -6.0f}, 50.0f, 16.0f / 9.0f);
}

TEST(Mirror, MatrixReflectsPointsThroughAPlaneAndIsItsOwnInverse) {
  const glm::vec4 plane(0.0f, 1.0f, 0.0f, -4.0f);  // y = 4
  const glm::mat4 m = mirror_matrix(plane);
  const glm::vec3 p = glm::vec3(m * glm::vec4(3.0f, 10.0f, -2.0f, 1.0f));
  EXPECT_NEAR(p.x, 3.0f, 1e-5f);
  EXPECT_NEAR(p.y, -2.0f, 1e-5f);  // 6 m above → 6 m below
  EXPECT_NEAR(p.z, -2.0f, 1e-5f);
  const glm::mat4 identity = m * m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(identity[c][r], c == r ? 1.0f : 0.0f, 1e-5f);
  EXPECT_NEAR(glm::determinant(m), -1.0f, 1e-5f);
}

TEST(Mirror, TiltedPlaneKeepsPointsOnItFixed) {
  const glm::vec3 n = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
  const glm::vec3 on_plane(2.0f, 5.0f, 1.0f);
  const glm::vec4 plane(n, -glm::dot(n, on_plane));
  const glm::vec3 q = glm::vec3(mirror_matrix(plane) * glm::vec4(on_plane, 1.0f));
  EXPECT_NEAR(glm::distance(q, on_plane), 0.0f, 1e-5f);
  const glm::vec3 above = on_plane + 2.0f * n;
  const glm::vec3 below = glm::vec3(mirror_matrix(plane) * glm::vec4(above, 1.0f));
  EXPECT_NEAR(glm::distance(below, on_plane - 2.0f * n), 0.0f, 1e-4f);
}

TEST(Mirror, CaptureSeesAPointWhereTheMainViewSeesItsMirrorImage) {
  const CameraState camera = test_camera();
  const glm::vec4 plane(0.0f, 1.0f, 0.0f, -1.5f);
  const ReflectionView rv = reflection_view(camera, plane, {.fov_margin = 0.0f});
  for (const glm::vec3 p : {glm::vec3(-4.0f, 6.0f, -10.0f), glm::vec3(5.0f, 2.0f, -3.0f),
                            glm::vec3(0.0f, 12.0f, -20.0f)}) {
    const glm::vec3 image = glm::vec3(mirror_matrix(plane) * glm::vec4(p, 1.0f));
    const glm::vec3 seen_by_capture = ndc(rv.view_projection, p);
    const glm::vec3 seen_by_main = ndc(camera.view_projection(), image);
    EXPECT_NEAR(seen_by_capture.x, seen_by_main.x, 1e-4f);
    EXPECT_NEAR(seen_by_capture.y, seen_by_main.y, 1e-4f);
  }
  EXPECT_NEAR(rv.eye_m.y, 1.5f - (9.0f - 1.5f), 1e-5f);
}

TEST(Mirror, FovMarginShrinksTheImageTowardsTheCentre) {
  const CameraState camera = test_camera();
  const glm::vec4 plane(0.0f, 1.0f, 0.0f, 0.0f);
  const ReflectionView tight = reflection_view(camera, plane, {.fov_margin = 0.0f});
  const ReflectionView wide = reflection_view(camera, plane, {.fov_margin = 0.25f});
  const glm::vec3 p(-3.0f, 4.0f, -9.0f);
  EXPECT_NEAR(ndc(wide.view_projection, p).x, ndc(tight.view_projection, p).x / 1.25f, 1e-4f);
  EXPECT_NEAR(ndc(wide.view_projection, p).y, ndc(tight.view_projection, p).y / 1.25f, 1e-4f);
  EXPECT_GT(wide.fov_y_deg, camera.fov_y_deg);
}

TEST(Mirror, ObliqueNearPlaneCutsAtTheLoweredWaterPlane) {
  const CameraState camera = test_camera();
  const float level = 1.5f, offset = 0.05f;
  const ReflectionView rv =
      reflection_view(camera, {0.0f, 1.0f, 0.0f, -level}, {.clip_offset_m = offset});
  // On the clip plane: depth −1 (the near plane). Above: inside [−1, 1]. Below: clipped.
  for (const glm::vec2 xz : {glm::vec2(-4.0f, -6.0f), glm::vec2(3.0f, -12.0f)}) {
    EXPECT_NEAR(ndc(rv.view_projection, {xz.x, level - offset, xz.y}).z, -1.0f, 1e-3f);
    const float above = ndc(rv.view_projection, {xz.x, level + 3.0f, xz.y}).z;
    EXPECT_GT(above, -1.0f);
    EXPECT_LT(above, 1.0f);
    EXPECT_LT(ndc(rv.view_projection, {xz.x, level - 1.0f, xz.y}).z, -1.0f);
  }
}

TEST(Mirror, SkyDirectionsAreTheMainViewsDirectionsReflected) {
  const CameraState camera = test_camera();
  const ReflectionView rv = reflection_view(camera, {0.0f, 1.0f, 0.0f, -1.5f});
  const glm::vec4 far_point = rv.sky_inverse_view_projection * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
  const glm::vec3 dir = glm::normalize(glm::vec3(far_point) / far_point.w - rv.eye_m);
  const glm::vec3 expected = camera.forward * glm::vec3(1.0f, -1.0f, 1.0f);
  EXPECT_NEAR(glm::distance(dir, glm::normalize(expected)), 0.0f, 1e-3f);
}

}  // namespace
}  // namespace tarn::reflect
