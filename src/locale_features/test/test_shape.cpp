#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "locale_features/shape.h"

using namespace locale_features;
using locale_core::CellIndex;
using locale_core::HimmGrid;

namespace
{
/// A room: free cells (CV 1) inside a wall ring (CV 12), and a separate small free patch (an anomaly).
HimmGrid room()
{
  HimmGrid g;
  for (int y = 20; y <= 60; ++y)
    for (int x = 30; x <= 80; ++x)
      g.set(CellIndex{ x, y }, (x == 30 || x == 80 || y == 20 || y == 60) ? 12 : 1);
  for (int y = 5; y < 8; ++y)
    for (int x = 5; x < 8; ++x)
      g.set(CellIndex{ x, y }, 2);
  g.set(CellIndex{ 50, 40 }, 14);  // furniture inside
  return g;
}
}  // namespace

TEST(Preprocess, Figure41Steps)
{
  const Preprocessed p = preprocess(room());
  EXPECT_EQ(cv::countNonZero(p.sensed), 51 * 41 + 9);
  EXPECT_EQ(cv::countNonZero(p.occupied), 2 * 51 + 2 * 39 + 1);
  EXPECT_EQ(cv::countNonZero(p.free_and_anomalies), 49 * 39 - 1 + 9);
  EXPECT_EQ(cv::countNonZero(p.free_space), 49 * 39 - 1) << "the largest region: the room, not the patch";
  EXPECT_EQ(p.free_space.at<uint8_t>(6, 6), 0);
  EXPECT_EQ(p.smoothed.at<uint8_t>(40, 50), 255) << "closing fills the one-cell hole of the furniture";
  const std::string path = (std::filesystem::temp_directory_path() / "locale_features_fig41.png").string();
  writeFigure41(p, path);
  const cv::Mat figure = cv::imread(path, cv::IMREAD_GRAYSCALE);
  EXPECT_EQ(figure.cols, 6 * (3 * 100 + 8));
  std::filesystem::remove(path);
}

TEST(StandardMoments, QuarterTurnsKeepTheSecondOrder)
{
  const HimmGrid g = room();
  const auto n = standardMoments(g);
  HimmGrid turned;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
      if (g.at(x, y))
        turned.set(CellIndex{ 99 - y, x }, g.at(x, y));
  const auto t = standardMoments(turned);
  EXPECT_NEAR(t[0], n[0], 1e-12 * std::abs(n[0]));  // N20
  EXPECT_NEAR(t[2], n[2], 1e-12 * std::abs(n[2]));  // N02
  EXPECT_GT(n[0], n[2]) << "the major axis is x after rotating to it";
  for (double v : standardMoments(HimmGrid()))
    EXPECT_EQ(v, 0.0);
}

TEST(FourierDescriptors, InvariantToTheStartingPoint)
{
  // An L-shaped closed boundary sampled at 48 equally spaced points.
  std::vector<cv::Point2d> samples;
  const std::vector<cv::Point2d> corners{ { 0, 0 }, { 8, 0 }, { 8, 4 }, { 4, 4 }, { 4, 8 }, { 0, 8 } };
  for (size_t i = 0; i < corners.size(); ++i)
  {
    const cv::Point2d a = corners[i], b = corners[(i + 1) % corners.size()];
    const int steps = static_cast<int>(std::lround(cv::norm(b - a)));
    for (int k = 0; k < steps; ++k)
      samples.push_back(a + (b - a) * (double(k) / steps));
  }
  ASSERT_EQ(samples.size(), 32u);
  const auto base = fourierDescriptorsOfSamples(samples, 8);
  for (int shift : { 1, 5, 17 })
  {
    std::vector<cv::Point2d> rotated(samples.begin() + shift, samples.end());
    rotated.insert(rotated.end(), samples.begin(), samples.begin() + shift);
    const auto d = fourierDescriptorsOfSamples(rotated, 8);
    for (int n = 0; n < 8; ++n)
      EXPECT_NEAR(d[n], base[n], 1e-9) << "n = " << n + 1 << ", start shifted by " << shift;
  }
  EXPECT_GT(base[0] + base[1] + base[2], 0.1) << "an L is not a circle";
}

TEST(FourierDescriptors, OfTheFreeSpaceBoundary)
{
  const auto d = fourierDescriptors(preprocess(room()));
  ASSERT_EQ(d.size(), 8u);
  EXPECT_GT(d[0] + d[1] + d[2] + d[3], 0.0);
  const auto none = fourierDescriptors(preprocess(HimmGrid()));
  for (double v : none)
    EXPECT_EQ(v, 0.0);
}

// A room's map confined to the room: what was seen through its doorway (a long corridor, larger than the
// room) falls away; the room's free space and its walls stay.
TEST(ConfineToRoom, CutsAwayWhatWasSeenThroughTheDoorway)
{
  locale_core::GridGeometry geometry;  // the locale frame's origin at the doorway, y into the room
  geometry.origin_x = -10.0;
  geometry.origin_y = -2.0;
  HimmGrid sonar(geometry);
  const auto cell = [&](double x, double y) {
    return CellIndex{ static_cast<int>((x - geometry.origin_x) / 0.2), static_cast<int>((y - geometry.origin_y) / 0.2) };
  };
  // The room: 5 m x 4 m, its wall at y = 0 with a 1 m doorway at x = -0.5 .. 0.5.
  for (int y = cell(0, 0).y; y <= cell(0, 4).y; ++y)
    for (int x = cell(-2.5, 0).x; x <= cell(2.5, 0).x; ++x)
    {
      const bool wall = x == cell(-2.5, 0).x || x == cell(2.5, 0).x || y == cell(0, 4).y ||
                        (y == cell(0, 0).y && (x < cell(-0.5, 0).x || x > cell(0.5, 0).x));
      sonar.set(CellIndex{ x, y }, wall ? 12 : 1);
    }
  // A 1.6 m window in its back wall, and what the laser saw through it: a fan of free cells beyond.
  for (int x = cell(-1.0, 0).x; x <= cell(0.6, 0).x; ++x)
    sonar.set(CellIndex{ x, cell(0, 4).y }, 1);
  for (int y = cell(0, 4.2).y; y < cell(0, 9).y; ++y)
    for (int x = cell(-3, 0).x; x <= cell(3, 0).x; ++x)
      sonar.set(CellIndex{ x, y }, 1);
  // The corridor below it, 1.6 m wide and 20 m long, free, with its far wall.
  for (int y = cell(0, -1.8).y; y < cell(0, 0).y; ++y)
    for (int x = 0; x < 100; ++x)
      sonar.set(CellIndex{ x, y }, y == cell(0, -1.8).y ? 12 : 1);
  HimmGrid vision(geometry);
  vision.set(cell(1.0, 3.9), 6);   // a poster on the room's back wall
  vision.set(cell(-8.0, -1.7), 6);  // one on the corridor's far wall
  const auto confined = confineToRoom({ { "sonar", sonar }, { "vision", vision } }, "sonar");
  const HimmGrid& room = confined.at("sonar");
  EXPECT_EQ(room.at(cell(0, 2)), 1) << "the room's floor";
  EXPECT_EQ(room.at(cell(2.5, 2)), 12) << "its side wall";
  EXPECT_EQ(room.at(cell(2.0, 4)), 12) << "its back wall";
  EXPECT_EQ(room.at(cell(0, 7)), 0) << "what was seen through its window";
  EXPECT_EQ(room.at(cell(-1.5, 0)), 12) << "the wall of its doorway";
  EXPECT_EQ(room.at(cell(-8, -1)), 0) << "the corridor, seen through the doorway";
  EXPECT_EQ(room.at(cell(-8, -1.8)), 0) << "the corridor's far wall";
  EXPECT_EQ(confined.at("vision").at(cell(1.0, 3.9)), 6) << "the room's poster stays";
  EXPECT_EQ(confined.at("vision").at(cell(-8.0, -1.7)), 0) << "the corridor's goes";
  // Without free space there is nothing to confine by; a missing map or a bad option is refused.
  EXPECT_EQ(confineToRoom({ { "sonar", HimmGrid(geometry) } }, "sonar").at("sonar").cells(), HimmGrid(geometry).cells());
  EXPECT_THROW(confineToRoom({ { "vision", vision } }, "sonar"), std::invalid_argument);
  ConfineOptions bad;
  bad.seal_m = -1.0;
  EXPECT_THROW(roomRegion(sonar, bad), std::invalid_argument);
}
