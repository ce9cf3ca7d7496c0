// Near-level sharing (reflect/capture_sharing): which group's capture each visible group shows.
// The error bound of a capture mirrored in another plane, parallel planes only, the nearest
// group hosting, determinism whatever the input order. No GL.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "reflect/capture_sharing.h"

namespace tarn::reflect {
namespace {

glm::vec4 level_plane(double level_m) {
  return {0.0f, 1.0f, 0.0f, static_cast<float>(-level_m)};
}

constexpr double kFocalPx = 600.0;
constexpr float kParallelDeg = 1.0f;

std::map<int, int> sources_by_id(const std::vector<SharingCandidate>& c, double share_px) {
  const std::vector<size_t> source = choose_capture_sources(c, share_px, kFocalPx, kParallelDeg);
  std::map<int, int> out;
  for (size_t k = 0; k < c.size(); ++k)
    out[c[k].id] = c[source[k]].id;
  return out;
}

TEST(CaptureSharing, ErrorIsTwiceTheHeightDifferenceSeenAtTheDistance) {
  // 0.1 m apart, seen from 120 m: 2 * 0.1 / 120 rad * 600 px/rad = 1 px.
  EXPECT_NEAR(sharing_error_px(0.1, 120.0, kFocalPx), 1.0, 1e-12);
  EXPECT_NEAR(sharing_error_px(-0.1, 60.0, kFocalPx), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(sharing_error_px(0.1, 0.0, kFocalPx)));
  // A 90-degree field of view 720 px tall: cot(45 deg) * 360 = 360 px per radian.
  const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 16.0f / 9.0f, 0.1f, 100.0f);
  EXPECT_NEAR(focal_length_px(projection, 720), 360.0, 1e-3);
}

TEST(CaptureSharing, AFarGroupWithinTheBoundShowsTheNearerGroupsCapture) {
  // Group 2 is 0.1 m above group 1 and 150 m away: 0.8 px, within 1 px.
  const std::vector<SharingCandidate> c{{1, level_plane(10.0), 30.0, true},
                                        {2, level_plane(10.1), 150.0, true}};
  EXPECT_EQ(sources_by_id(c, 1.0), (std::map<int, int>{{1, 1}, {2, 1}}));
}

TEST(CaptureSharing, BeyondTheBoundEachShowsItsOwn) {
  // 100 m away: 1.2 px, over 1 px; at a 2 px bound it shares.
  const std::vector<SharingCandidate> c{{1, level_plane(10.0), 30.0, true},
                                        {2, level_plane(10.1), 100.0, true}};
  EXPECT_EQ(sources_by_id(c, 1.0), (std::map<int, int>{{1, 1}, {2, 2}}));
  EXPECT_EQ(sources_by_id(c, 2.0), (std::map<int, int>{{1, 1}, {2, 1}}));
  EXPECT_EQ(sources_by_id(c, 0.0), (std::map<int, int>{{1, 1}, {2, 2}})) << "0 px: no sharing";
}

TEST(CaptureSharing, PlanesThatAreNotParallelNeverShare) {
  // Tilted 5 degrees, at the same height: not parallel within 1 degree, whatever the bound.
  const float tilt = glm::radians(5.0f);
  const glm::vec4 tilted{std::sin(tilt), std::cos(tilt), 0.0f, -10.0f};
  const std::vector<SharingCandidate> c{{1, level_plane(10.0), 30.0, true},
                                        {2, tilted, 500.0, true}};
  EXPECT_EQ(sources_by_id(c, 1000.0), (std::map<int, int>{{1, 1}, {2, 2}}));
  // Facing down (a ceiling's plane) is never parallel to a water plane either.
  const std::vector<SharingCandidate> flipped{{1, level_plane(10.0), 30.0, true},
                                              {2, -level_plane(10.0), 500.0, true}};
  EXPECT_EQ(sources_by_id(flipped, 1000.0), (std::map<int, int>{{1, 1}, {2, 2}}));
}

TEST(CaptureSharing, OnlyAHostWithACaptureIsShared) {
  const std::vector<SharingCandidate> c{{1, level_plane(10.0), 30.0, false},
                                        {2, level_plane(10.1), 150.0, true}};
  EXPECT_EQ(sources_by_id(c, 1.0), (std::map<int, int>{{1, 1}, {2, 2}}));
}

TEST(CaptureSharing, TheNearestHostsAndSharingDoesNotChain) {
  // 1 (nearest) hosts; 2, 0.1 m above it at 150 m (0.8 px), shows 1's capture; 3, 0.2 m above 1
  // (1.6 px) but within 0.8 px of 2, shows its own: 2 is no host, sharing does not chain.
  // 4, 1 m below 1 at 200 m (6 px), its own. Whatever the input order, the same choice.
  std::vector<SharingCandidate> c{{4, level_plane(9.0), 200.0, true},
                                  {2, level_plane(10.1), 150.0, true},
                                  {1, level_plane(10.0), 20.0, true},
                                  {3, level_plane(10.2), 150.0, true}};
  const std::map<int, int> expected{{1, 1}, {2, 1}, {3, 3}, {4, 4}};
  EXPECT_EQ(sources_by_id(c, 1.0), expected);
  std::sort(c.begin(), c.end(), [](const auto& x, const auto& y) { return x.id < y.id; });
  EXPECT_EQ(sources_by_id(c, 1.0), expected);
  std::reverse(c.begin(), c.end());
  EXPECT_EQ(sources_by_id(c, 1.0), expected);
  // A tie in distance goes to the smaller id as host.
  const std::vector<SharingCandidate> tie{{5, level_plane(10.0), 300.0, true},
                                          {4, level_plane(10.01), 300.0, true}};
  EXPECT_EQ(sources_by_id(tie, 1.0), (std::map<int, int>{{4, 4}, {5, 4}}));
}

}  // namespace
}  // namespace tarn::reflect
