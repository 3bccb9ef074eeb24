#include <gtest/gtest.h>

#include <cmath>

#include "locale_vision/epi.h"

using namespace locale_vision;

namespace
{
const CameraModel kCamera = CameraModel::fromFieldOfView(256, 55.0 * M_PI / 180.0);

/// A row that is dark, with a bright block [start, start + length).
std::vector<float> block(int start, int length, float dark = 40.0f, float bright = 200.0f)
{
  std::vector<float> row(kCamera.width, dark);
  for (int u = std::max(0, start); u < std::min(kCamera.width, start + length); ++u)
    row[u] = bright;
  return row;
}
}  // namespace

TEST(CameraModel, FocalRatioOfTheThesisCamera)
{
  // "the field of view is approximately 55 degrees; if each row is 256 pixels wide, f is approximately 246"
  EXPECT_NEAR(kCamera.focal, 245.9, 0.1);
  EXPECT_DOUBLE_EQ(kCamera.offset(127.5), 0.0);
  EXPECT_THROW(CameraModel::fromFieldOfView(256, 0.0), std::invalid_argument);
}

TEST(Edges, PrewittThresholdAndThinningGiveOnePixelPerEdge)
{
  // A soft ramp over three pixels and a hard step back down.
  std::vector<float> row(40, 20.0f);
  row[10] = 60.0f;
  row[11] = 120.0f;
  row[12] = 180.0f;
  for (int u = 13; u < 30; ++u)
    row[u] = 200.0f;
  const auto edges = detectEdges(row, 10.0f);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].column, 11);
  EXPECT_EQ(edges[0].polarity, 1);
  EXPECT_EQ(edges[1].polarity, -1);
  EXPECT_TRUE(edges[1].column == 29 || edges[1].column == 30);
  // Below the threshold: nothing.
  EXPECT_TRUE(detectEdges(std::vector<float>(40, 90.0f), 10.0f).empty());
}

TEST(Lmv, TracesOfKnownSlopeGiveTheExactDepth)
{
  LmvOptions options;
  options.window_rows = 12;
  LateralMotionEpi epi(kCamera, options);
  const double v = 0.3, dt = 0.1;
  std::vector<LocatedPoint> points;
  for (int k = 0; k < 12; ++k)
  {
    // The block moves right by 2 pixels a row: dr/dt = 20 px/s.
    const auto located = epi.addRow(k * dt, block(60 + 2 * k, 30), v, 0.0);
    points.insert(points.end(), located.begin(), located.end());
  }
  ASSERT_EQ(points.size(), 2u) << "both edges of the block";
  const double depth = kCamera.focal * v / 20.0;
  for (const LocatedPoint& p : points)
  {
    EXPECT_NEAR(p.depth, depth, 1e-9);
    EXPECT_NEAR(p.time, 11 * dt, 1e-12);
  }
  // The rising edge is found at column 60 + 22 - 1 (thinning keeps the left pixel of a tie).
  EXPECT_NEAR(points[0].lateral, -depth * kCamera.offset(60 + 22 - 1) / kCamera.focal, 1e-9);
  EXPECT_EQ(epi.stats().points_located, 2);
  EXPECT_EQ(epi.lastWindowTraces().size(), 2u);
  EXPECT_TRUE(epi.lastWindowTraces()[0].used);
}

TEST(Lmv, SteeperTracesAreNearerAndTheSignFollowsTheMotion)
{
  LmvOptions options;
  options.window_rows = 10;
  LateralMotionEpi left_moving(kCamera, options), right_moving(kCamera, options);
  std::vector<LocatedPoint> near, opposite;
  for (int k = 0; k < 10; ++k)
  {
    auto a = left_moving.addRow(k * 0.1, block(40 + 3 * k, 20), 0.3, 0.0);  // 30 px/s
    auto b = right_moving.addRow(k * 0.1, block(200 - 3 * k, 20), -0.3, 0.0);
    near.insert(near.end(), a.begin(), a.end());
    opposite.insert(opposite.end(), b.begin(), b.end());
  }
  ASSERT_FALSE(near.empty());
  ASSERT_FALSE(opposite.empty());
  EXPECT_NEAR(near[0].depth, kCamera.focal * 0.3 / 30.0, 1e-9);
  EXPECT_NEAR(opposite[0].depth, kCamera.focal * 0.3 / 30.0, 1e-9) << "moving the other way, the trace slopes back";
  // Steeper than the 20 px/s of the exact-depth test: nearer.
  EXPECT_LT(near[0].depth, kCamera.focal * 0.3 / 20.0);
}

TEST(Lmv, DerotationRecoversDepthWhileTurningGently)
{
  // A still edge at depth 3 m, 0.5 m ahead of the camera's optical axis; the camera moves left at
  // 0.3 m/s while turning left at 0.1 rad/s (derotated) about its optical centre.
  LmvOptions options;
  options.window_rows = 20;
  options.max_fit_rms = 1.0;
  LateralMotionEpi epi(kCamera, options);
  std::vector<LocatedPoint> points;
  for (int k = 0; k < 20; ++k)
  {
    const double t = 0.1 * k, heading = 0.1 * t, s = 0.3 * t;
    // The point in the camera frame: world (3, 0.5) seen from (0, s) rotated by heading.
    const double dx = 3.0, dy = 0.5 - s;
    const double x = std::cos(heading) * dx + std::sin(heading) * dy, y = -std::sin(heading) * dx + std::cos(heading) * dy;
    const double column = -kCamera.focal * y / x + kCamera.width / 2.0 - 0.5;
    const int start = static_cast<int>(std::lround(column)) + 1;  // the rising edge lands one pixel left of start
    const auto located = epi.addRow(t, block(start, 40), 0.3, heading);
    points.insert(points.end(), located.begin(), located.end());
  }
  ASSERT_FALSE(points.empty());
  // The point's true position in the camera as it was at the row the point refers to.
  const double t = points[0].time, heading = 0.1 * t, dx = 3.0, dy = 0.5 - 0.3 * t;
  const double x = std::cos(heading) * dx + std::sin(heading) * dy, y = -std::sin(heading) * dx + std::cos(heading) * dy;
  EXPECT_NEAR(points[0].depth, x, 0.1 * x) << "within pixel quantisation";
  EXPECT_NEAR(points[0].lateral, y, 0.15);
}

TEST(Lmv, UniformWallGivesNoPoints)
{
  LateralMotionEpi epi(kCamera);
  long located = 0;
  for (int k = 0; k < 60; ++k)
  {
    std::vector<float> row(kCamera.width, 242.0f);
    for (int u = 0; u < kCamera.width; ++u)
      row[u] += static_cast<float>(((u * 7 + k * 13) % 5) - 2);  // +-2 grey levels of noise
    located += static_cast<long>(epi.addRow(k * 0.1, row, 0.3, 0.0).size());
  }
  EXPECT_EQ(located, 0);
  EXPECT_EQ(epi.stats().traces_fitted, 0);
}

TEST(Lmv, TurningStoppingAndSpeedChangesRestartTheEpi)
{
  LmvOptions options;
  options.window_rows = 10;
  options.max_speed_change = 0.5;
  LateralMotionEpi epi(kCamera, options);
  long located = 0;
  auto add = [&](int k, double v, double heading) {
    located += static_cast<long>(epi.addRow(k * 0.1, block(60 + 2 * k, 30), v, heading).size());
  };
  for (int k = 0; k < 6; ++k)
    add(k, 0.3, 0.0);
  add(6, 0.3, 0.05);  // 0.05 rad in 0.1 s: a 0.5 rad/s turn
  EXPECT_EQ(epi.stats().resets_turning, 1);
  EXPECT_TRUE(epi.rows().empty());
  for (int k = 7; k < 12; ++k)
    add(k, 0.3, 0.05);
  add(12, 0.0, 0.05);  // a stop
  EXPECT_EQ(epi.stats().resets_slow, 1);
  for (int k = 13; k < 18; ++k)
    add(k, 0.3, 0.05);
  add(18, 0.5, 0.05);  // 67% faster
  EXPECT_EQ(epi.stats().resets_speed_change, 1);
  EXPECT_EQ(epi.rows().size(), 1u);
  EXPECT_EQ(located, 0) << "no window was ever complete";
}

TEST(Lmv, FarShortCrookedAndBackwardTracesAreRejectedAndCounted)
{
  LmvOptions options;
  options.window_rows = 10;
  LateralMotionEpi epi(kCamera, options);
  for (int k = 0; k < 10; ++k)
  {
    std::vector<float> row(kCamera.width, 40.0f);
    for (int u = 20; u < 30; ++u)  // still: a point at infinity (dr/dt = 0)
      row[u] = 200.0f;
    for (int u = 100 - 3 * k; u < 110 - 3 * k; ++u)  // backwards for this motion
      row[u] = 200.0f;
    if (k >= 7)
      for (int u = 180; u < 190; ++u)  // appears late: a short trace
        row[u] = 200.0f;
    epi.addRow(k * 0.1, row, 0.3, 0.0);
  }
  const MotionVisionStats& s = epi.stats();
  EXPECT_EQ(s.points_located, 0);
  EXPECT_EQ(s.rejected_far, 2) << "the still block's two edges: infinitely far";
  EXPECT_EQ(s.rejected_direction, 2) << "the backward block's two edges";
  EXPECT_EQ(s.rejected_short, 2) << "the late block's two edges";
}

TEST(Lmv, RejectsRowsOfTheWrongWidthAndBadOptions)
{
  LateralMotionEpi epi(kCamera);
  EXPECT_THROW(epi.addRow(0.0, std::vector<float>(100, 0.0f), 0.3, 0.0), std::invalid_argument);
  LmvOptions bad;
  bad.min_trace_rows = 50;
  EXPECT_THROW(LateralMotionEpi(kCamera, bad), std::invalid_argument);
}

TEST(Scanlines, AverageOfTheMiddleRows)
{
  std::vector<uint8_t> image(4 * 6, 0);
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 4; ++u)
      image[v * 4 + u] = static_cast<uint8_t>(10 * v + u);
  const auto row = averageScanlines(image.data(), 4, 6, 4, 2);  // rows 2 and 3
  EXPECT_FLOAT_EQ(row[0], 25.0f);
  EXPECT_FLOAT_EQ(row[3], 28.0f);
  EXPECT_THROW(averageScanlines(image.data(), 4, 6, 3, 2), std::invalid_argument);
}
