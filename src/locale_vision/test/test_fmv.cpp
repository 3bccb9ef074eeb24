#include <gtest/gtest.h>

#include <cmath>

#include "locale_vision/epi.h"

using namespace locale_vision;

namespace
{
const CameraModel kCamera = CameraModel::fromFieldOfView(256, 55.0 * M_PI / 180.0);

struct Feature
{
  double x, y;  // camera frame at s = 0: x to the right, y along the optical axis
};

/// Drives a camera misaligned by `misalignment` (rad, motion to the right of the optical axis) past
/// features, one row per 0.05 m; each feature a narrow bright stripe at its (rounded) column.
std::vector<LocatedPoint> drive(ForwardMotionEpi* epi, double misalignment, const std::vector<Feature>& features,
                                int rows)
{
  std::vector<LocatedPoint> points;
  for (int k = 0; k < rows; ++k)
  {
    const double s = 0.05 * k;
    std::vector<float> row(kCamera.width, 40.0f);
    for (const Feature& f : features)
    {
      const double x = f.x - s * std::sin(misalignment), y = f.y - s * std::cos(misalignment);
      const int column = static_cast<int>(std::lround(kCamera.width / 2.0 - 0.5 + kCamera.focal * x / y));
      for (int u = column; u < column + 3 && u >= 0 && u < kCamera.width; ++u)
        row[u] = 220.0f;
    }
    const auto located = epi->addRow(0.1 * k, row, 0.5, 0.0);
    points.insert(points.end(), located.begin(), located.end());
  }
  return points;
}
}  // namespace

TEST(Fmv, RecoversAKnownCentreOfExpansion)
{
  for (double degrees : { 0.0, 3.0, -4.0 })
  {
    const double misalignment = degrees * M_PI / 180.0;
    FmvOptions options;
    options.tracking.window_rows = 20;
    options.tracking.min_trace_rows = 12;
    options.tracking.first_link_radius = 10;
    ForwardMotionEpi epi(kCamera, options);
    // Features far enough apart in the image that their stripes never merge.
    drive(&epi, misalignment, { { -1.2, 3.0 }, { 1.0, 3.5 }, { -0.8, 2.5 }, { 1.5, 4.0 }, { 0.3, 1.8 } }, 20);
    const double truth = kCamera.width / 2.0 + kCamera.focal * std::tan(misalignment);
    ASSERT_FALSE(std::isnan(epi.centreOfExpansion())) << degrees;
    // Within 4 pixels (under 1 degree): integer edge columns, and a stripe's two edges sit 1 and 2
    // pixels either side of its projection.
    EXPECT_NEAR(epi.centreOfExpansion(), truth, 4.0) << degrees << " degrees";
  }
}

TEST(Fmv, LocatesFeaturesAhead)
{
  FmvOptions options;
  options.tracking.window_rows = 20;
  options.tracking.min_trace_rows = 12;
  options.tracking.first_link_radius = 10;
  options.max_hyperbola_rms = 1.5;
  ForwardMotionEpi epi(kCamera, options);
  const std::vector<Feature> features{ { -1.2, 3.0 }, { 1.0, 3.5 }, { -0.8, 2.5 }, { 1.5, 4.0 } };
  const auto points = drive(&epi, 0.0, features, 20);
  ASSERT_GE(points.size(), 3u);
  for (const LocatedPoint& p : points)
  {
    // Where are the features at the row the point refers to? The nearest one must match.
    const double s = 0.05 * p.row;
    double best = 1e9;
    for (const Feature& f : features)
      best = std::min(best, std::hypot(p.depth - (f.y - s), p.lateral + f.x));
    EXPECT_LT(best, 0.35) << "depth " << p.depth << " lateral " << p.lateral;
  }
}

TEST(Fmv, TurnsAndStopsRestart)
{
  ForwardMotionEpi epi(kCamera);
  std::vector<float> row(kCamera.width, 40.0f);
  epi.addRow(0.0, row, 0.5, 0.0);
  epi.addRow(0.1, row, 0.5, 0.2);  // 2 rad/s
  EXPECT_EQ(epi.stats().resets_turning, 1);
  epi.addRow(0.2, row, 0.0, 0.2);
  EXPECT_EQ(epi.stats().resets_slow, 1);
  EXPECT_TRUE(epi.rows().empty());
}
