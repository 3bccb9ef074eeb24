#include <gtest/gtest.h>

#include <cmath>

#include "locale_features/features.h"

using namespace locale_features;
using locale_core::CellIndex;
using locale_core::HimmGrid;

namespace
{
HimmGrid square(int x0, int size, uint8_t value)
{
  HimmGrid g;
  for (int y = x0; y < x0 + size; ++y)
    for (int x = x0; x < x0 + size + 3; ++x)  // a rectangle, so phi2 is not 0
      g.set(CellIndex{ x, y }, value);
  return g;
}
}  // namespace

TEST(Features, Table41OrderAndNames)
{
  const auto names = featureNames();
  ASSERT_EQ(names.size(), 24u);
  EXPECT_EQ(names[0], "mu00_S");
  EXPECT_EQ(names[1], "phi1_S");
  EXPECT_EQ(names[7], "phi7_S");
  EXPECT_EQ(names[8], "mu00_V");
  EXPECT_EQ(names[12], "phi4_V");
  EXPECT_EQ(names[16], "mu00_I");
  EXPECT_EQ(names[23], "phi7_I");
  FeatureOptions rooms;
  rooms.sensors = { "sonar", "vision" };  // the thesis's rooms: no IR
  EXPECT_EQ(featureNames(rooms).size(), 16u);
}

TEST(Features, ValuesFollowTheMaps)
{
  const std::map<std::string, HimmGrid> maps{ { "sonar", square(10, 20, 5) },
                                              { "vision", square(30, 6, 9) },
                                              { "infrared", square(40, 4, 2) } };
  const FeatureVector f = computeFeatures(maps);
  ASSERT_EQ(f.values.size(), 24u);
  EXPECT_TRUE(f.empty_sensors.empty());
  EXPECT_DOUBLE_EQ(f.values[0], 20.0 * 23.0 * 5.0) << "mu00_S: the weighted mass";
  EXPECT_DOUBLE_EQ(f.values[8], 6.0 * 9.0 * 9.0);
  EXPECT_GT(f.values[1], 0.0);
  FeatureOptions logged;
  logged.log_scale = true;
  const FeatureVector g = computeFeatures(maps, logged);
  for (size_t k = 0; k < f.values.size(); ++k)
  {
    if (f.values[k] != 0.0)
    {
      EXPECT_NEAR(g.values[k], std::copysign(std::log10(std::abs(f.values[k])), f.values[k]), 1e-12) << f.names[k];
    }
  }
}

TEST(Features, EmptyOrMissingMapsGiveZerosAndAFlagNeverNaN)
{
  const std::map<std::string, HimmGrid> maps{ { "sonar", square(10, 20, 5) }, { "vision", HimmGrid() } };
  FeatureOptions options;
  options.log_scale = true;
  const FeatureVector f = computeFeatures(maps, options);
  ASSERT_EQ(f.values.size(), 24u);
  EXPECT_EQ(f.empty_sensors, (std::vector<std::string>{ "vision", "infrared" }));
  for (size_t k = 8; k < 24; ++k)
  {
    EXPECT_EQ(f.values[k], 0.0) << f.names[k];
    EXPECT_FALSE(std::isnan(f.values[k]));
  }
}

TEST(Features, Phi7SignCanBeDropped)
{
  HimmGrid g;
  g.set(CellIndex{ 10, 10 }, 15);
  g.set(CellIndex{ 11, 12 }, 3);
  g.set(CellIndex{ 14, 11 }, 7);
  g.set(CellIndex{ 12, 15 }, 1);
  const std::map<std::string, HimmGrid> maps{ { "sonar", g } };
  FeatureOptions keep, drop;
  drop.keep_phi7_sign = false;
  const double with_sign = computeFeatures(maps, keep).values[7];
  ASSERT_NE(with_sign, 0.0);
  EXPECT_EQ(computeFeatures(maps, drop).values[7], std::abs(with_sign));
}

TEST(Features, ExtraDescriptorsFollowTheTable41Block)
{
  FeatureOptions options;
  options.standard_moments = true;
  options.fourier_descriptors = 4;
  const auto names = featureNames(options);
  ASSERT_EQ(names.size(), 24u + 3u * (7u + 4u));
  EXPECT_EQ(names[24], "N20_S");
  EXPECT_EQ(names[31], "fd1_S");
  EXPECT_EQ(names.back(), "fd4_I");
  const std::map<std::string, HimmGrid> maps{ { "sonar", square(10, 20, 5) } };
  const FeatureVector f = computeFeatures(maps, options);
  ASSERT_EQ(f.values.size(), names.size());
  EXPECT_GT(f.values[24], 0.0) << "N20_S of a wide rectangle";
  for (double v : f.values)
    EXPECT_FALSE(std::isnan(v));
}
