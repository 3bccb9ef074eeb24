#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

#include "locale_features/moments.h"

using namespace locale_features;
using locale_core::CellIndex;
using locale_core::HimmGrid;

namespace
{
/// A map-like random grid: a sensed blob of free cells (CV 1..3) with occupied walls (CV 8..15).
HimmGrid randomMap(unsigned seed, int x0 = 20, int y0 = 25, int w = 40, int h = 30)
{
  HimmGrid grid;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> free_cv(1, 3), wall_cv(8, 15), coin(0, 9);
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
    {
      const bool wall = x == x0 || y == y0 || x == x0 + w - 1 || y == y0 + h - 1 || coin(rng) == 0;
      if (coin(rng) < 8)
        grid.set(CellIndex{ x, y }, static_cast<uint8_t>(wall ? wall_cv(rng) : free_cv(rng)));
    }
  return grid;
}

HimmGrid transformed(const HimmGrid& g, int kind)
{
  HimmGrid out(g.geometry());
  const int n = g.width();
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < n; ++x)
    {
      const uint8_t v = g.at(x, y);
      if (v == 0)
        continue;
      CellIndex c;
      switch (kind)
      {
        case 90:
          c = { n - 1 - y, x };
          break;
        case 180:
          c = { n - 1 - x, n - 1 - y };
          break;
        default:  // mirror
          c = { n - 1 - x, y };
      }
      out.set(c, v);
    }
  return out;
}

void expectRelative(double ours, double theirs, double tolerance, const std::string& what)
{
  EXPECT_LE(std::abs(ours - theirs), tolerance * std::max(1e-30, std::abs(theirs)))
      << what << ": ours " << ours << ", reference " << theirs;
}
}  // namespace

TEST(Moments, AgreeWithOpenCvOnRandomMaps)
{
  for (unsigned seed = 1; seed <= 20; ++seed)
  {
    const HimmGrid grid = randomMap(seed, 5 + seed, 10 + 2 * seed, 30 + seed, 20 + seed);
    const Moments ours = computeMoments(grid, Centroid::kWeighted);
    // The grid's row-major cells as an image: x = column, y = row, as ours.
    const cv::Mat image(grid.height(), grid.width(), CV_8UC1, const_cast<uint8_t*>(grid.cells().data()));
    const cv::Moments cv = cv::moments(image, false);
    expectRelative(ours.mu[0][0], cv.m00, 1e-12, "m00");
    expectRelative(ours.m[1][0], cv.m10, 1e-12, "m10");
    expectRelative(ours.m[2][1], cv.m21, 1e-12, "m21");
    expectRelative(ours.mu[2][0], cv.mu20, 1e-9, "mu20");
    expectRelative(ours.mu[1][1], cv.mu11, 1e-9, "mu11");
    expectRelative(ours.mu[0][2], cv.mu02, 1e-9, "mu02");
    expectRelative(ours.mu[3][0], cv.mu30, 1e-9, "mu30");
    expectRelative(ours.mu[1][2], cv.mu12, 1e-9, "mu12");
    double hu[7];
    cv::HuMoments(cv, hu);
    const auto phi = huInvariants(ours);
    for (int k = 0; k < 7; ++k)
      expectRelative(phi[k], hu[k], 1e-9, "phi" + std::to_string(k + 1) + " seed " + std::to_string(seed));
  }
}

TEST(Moments, CentroidOfTheSensedMaskAsTheThesisDefinesIt)
{
  HimmGrid grid;
  grid.set(CellIndex{ 10, 10 }, 15);  // heavy
  grid.set(CellIndex{ 12, 10 }, 1);   // light
  const Moments thesis = computeMoments(grid, Centroid::kSensedMask);
  const Moments weighted = computeMoments(grid, Centroid::kWeighted);
  EXPECT_DOUBLE_EQ(thesis.centroid_x, 11.0) << "B(i,j): both cells count 1";
  EXPECT_DOUBLE_EQ(weighted.centroid_x, 10.0 + 2.0 / 16.0);
  EXPECT_DOUBLE_EQ(thesis.sensed_cells, 2.0);
  EXPECT_DOUBLE_EQ(thesis.mu[0][0], 16.0) << "mu00: the certainty-weighted mass";
  // About the mask centroid: mu20 = 15 * 1 + 1 * 1 = 16, mu10 = 15 * (-1) + 1 * 1 = -14.
  EXPECT_DOUBLE_EQ(thesis.mu[2][0], 16.0);
  EXPECT_DOUBLE_EQ(thesis.mu[1][0], -14.0);
}

TEST(Moments, TranslationGivesExactlyTheSameInvariants)
{
  const HimmGrid a = randomMap(7, 10, 12);
  const HimmGrid b = randomMap(7, 37, 41);  // the same map 27 and 29 cells further
  const auto pa = huInvariants(computeMoments(a)), pb = huInvariants(computeMoments(b));
  for (int k = 0; k < 7; ++k)
    EXPECT_EQ(pa[k], pb[k]) << "phi" << k + 1;
  EXPECT_EQ(computeMoments(a).mu[0][0], computeMoments(b).mu[0][0]);
}

TEST(Moments, QuarterAndHalfTurnsKeepTheInvariants)
{
  const HimmGrid grid = randomMap(11);
  const auto base = huInvariants(computeMoments(grid));
  for (int turn : { 90, 180 })
  {
    const auto turned = huInvariants(computeMoments(transformed(grid, turn)));
    for (int k = 0; k < 7; ++k)
      expectRelative(turned[k], base[k], 1e-12, "phi" + std::to_string(k + 1) + " at " + std::to_string(turn));
  }
}

TEST(Moments, MirrorKeepsPhi1ToPhi6AndFlipsPhi7)
{
  const HimmGrid grid = randomMap(5);
  const auto base = huInvariants(computeMoments(grid));
  const auto mirrored = huInvariants(computeMoments(transformed(grid, -1)));
  for (int k = 0; k < 6; ++k)
    expectRelative(mirrored[k], base[k], 1e-12, "phi" + std::to_string(k + 1));
  ASSERT_NE(base[6], 0.0);
  expectRelative(mirrored[6], -base[6], 1e-12, "phi7 changes sign");
}

TEST(Moments, ArbitraryRotationResampledWithinADocumentedTolerance)
{
  // Nearest-neighbour resampling of a map turned by 30 degrees moves cells by up to half a cell:
  // phi1 stays within 3% and phi2 within 10%; the third-order invariants are dominated by sampling noise.
  const HimmGrid grid = randomMap(3, 30, 30, 36, 26);
  HimmGrid turned;
  const double a = 30.0 * M_PI / 180.0, c = 50.0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 100; ++x)
    {
      // The source cell of each target cell, rounded.
      const double sx = std::cos(a) * (x - c) + std::sin(a) * (y - c) + c;
      const double sy = -std::sin(a) * (x - c) + std::cos(a) * (y - c) + c;
      const int ix = static_cast<int>(std::lround(sx)), iy = static_cast<int>(std::lround(sy));
      if (ix >= 0 && iy >= 0 && ix < 100 && iy < 100 && grid.at(ix, iy) != 0)
        turned.set(CellIndex{ x, y }, grid.at(ix, iy));
    }
  const auto base = huInvariants(computeMoments(grid)), rot = huInvariants(computeMoments(turned));
  expectRelative(rot[0], base[0], 0.03, "phi1");
  expectRelative(rot[1], base[1], 0.10, "phi2");
}

TEST(Moments, EmptyMapGivesZeros)
{
  const Moments m = computeMoments(HimmGrid());
  EXPECT_TRUE(m.empty());
  for (double v : huInvariants(m))
    EXPECT_EQ(v, 0.0);
}

TEST(Moments, WideMapsTakeTheExactPathAndStillAgree)
{
  // A sensed region wider than 128 columns: the 64-bit path.
  locale_core::GridGeometry g;
  g.width = 220;
  g.height = 40;
  HimmGrid grid(g);
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> cv(0, 15);
  for (int y = 5; y < 35; ++y)
    for (int x = 3; x < 215; ++x)
      grid.set(CellIndex{ x, y }, static_cast<uint8_t>(cv(rng)));
  const Moments ours = computeMoments(grid, Centroid::kWeighted);
  const cv::Mat image(grid.height(), grid.width(), CV_8UC1, const_cast<uint8_t*>(grid.cells().data()));
  const cv::Moments theirs = cv::moments(image, false);
  double hu[7];
  cv::HuMoments(theirs, hu);
  const auto phi = huInvariants(ours);
  expectRelative(ours.mu[2][0], theirs.mu20, 1e-9, "mu20");
  expectRelative(ours.mu[0][3], theirs.mu03, 1e-9, "mu03");
  for (int k = 0; k < 7; ++k)
    expectRelative(phi[k], hu[k], 1e-9, "phi" + std::to_string(k + 1));
}
