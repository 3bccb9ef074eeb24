#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "locale_core/grid_builder.h"

using namespace locale_core;

namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SensorGridSpec spec(const std::string& name, SensorModelKind model)
{
  SensorGridSpec s;
  s.name = name;
  s.model = model;
  return s;
}

LocaleGridBuilder ringBuilder()
{
  return LocaleGridBuilder({ spec("sonar", SensorModelKind::kRange), spec("infrared", SensorModelKind::kProximity),
                             spec("bumper", SensorModelKind::kContact) },
                           GridGeometry());
}
}  // namespace

TEST(GridBuilder, RangeReadingsGoThroughTheSonarRule)
{
  LocaleGridBuilder builder = ringBuilder();
  HimmGrid expected;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.3 }, 2.0, 5.0 }, &expected);
  EXPECT_EQ(builder.insert("sonar", Pose2D{ 0.1, 0.1, 0.3 }, rangeReading(2.0, 0.15, 5.0)), InsertOutcome::kInserted);
  EXPECT_EQ(builder.sensor(0).grid(), expected);
  EXPECT_EQ(builder.sensor(1).grid().countSensed(), 0);
}

TEST(GridBuilder, BearingTurnsTheRayAndInfinityOnlyClears)
{
  LocaleGridBuilder builder = ringBuilder();
  HimmGrid expected;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.5 }, kInf, 4.0 }, &expected);
  builder.insert(0, Pose2D{ 0.1, 0.1, 0.2 }, rangeReading(kInf, 0.1, 4.0, 0.3));
  EXPECT_EQ(builder.sensor(0).grid(), expected);
  // -Inf: something closer than the sensor can time, taken at its min range.
  HimmGrid close;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.0 }, 0.4, 4.0 }, &close);
  LocaleGridBuilder other = ringBuilder();
  other.insert(0, Pose2D{ 0.1, 0.1, 0.0 }, rangeReading(-kInf, 0.4, 4.0));
  EXPECT_EQ(other.sensor(0).grid(), close);
}

TEST(GridBuilder, LogRangesAtMaxRangeHaveNoEcho)
{
  EXPECT_EQ(logRangeReading(8.0, 8.0).range_class, RangeClass::kNoDetection);
  EXPECT_EQ(logRangeReading(9.0, 8.0).range_class, RangeClass::kNoDetection);
  EXPECT_EQ(logRangeReading(3.0, 8.0).range_class, RangeClass::kInRange);
  EXPECT_EQ(logRangeReading(-1.0, 8.0).range_class, RangeClass::kNaN);
  EXPECT_EQ(logRangeReading(kNaN, 8.0).range_class, RangeClass::kNaN);
}

TEST(GridBuilder, ARangeAtItsMaximumIsNoReturn)
{
  EXPECT_EQ(rangeReading(8.0, 0.1, 8.0).range_class, RangeClass::kNoDetection);
  EXPECT_EQ(rangeReading(7.9, 0.1, 8.0).range_class, RangeClass::kInRange);
  EXPECT_EQ(rangeReading(8.1, 0.1, 8.0).range_class, RangeClass::kOutOfLimits);
}

TEST(GridBuilder, AnEchoBeyondTheRangeLimitOnlyClearsUpToIt)
{
  SensorGridSpec laser = spec("laser", SensorModelKind::kRange);
  laser.limits.range_limit = 3.0;
  SensorGridBuilder builder(laser, GridGeometry());
  builder.insert(Pose2D{ 0.1, 0.1, 0.0 }, rangeReading(6.0, 0.1, 30.0));
  HimmGrid expected;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.0 }, kInf, 3.0 }, &expected);
  EXPECT_EQ(builder.grid(), expected);
  // Within the limit: the hit as without one.
  builder.clear();
  builder.insert(Pose2D{ 0.1, 0.1, 0.0 }, rangeReading(2.0, 0.1, 30.0));
  expected.clear();
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.0 }, 2.0, 3.0 }, &expected);
  EXPECT_EQ(builder.grid(), expected);
  EXPECT_EQ(builder.grid().at(builder.grid().cellOf(2.1, 0.1)), 3);
}

TEST(GridBuilder, NoReturnClearsAsFarAsItsRuleSays)
{
  SensorGridSpec laser = spec("laser", SensorModelKind::kRange);
  laser.limits.no_return_clear = 1.5;
  SensorGridBuilder some(laser, GridGeometry());
  some.insert(Pose2D{ 0.1, 0.1, 0.0 }, logRangeReading(81.91, 50.0));
  HimmGrid expected;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.0 }, kInf, 1.5 }, &expected);
  EXPECT_EQ(some.grid(), expected);
  // An echo is not a no-return: it still clears all the way to its hit.
  some.clear();
  some.insert(Pose2D{ 0.1, 0.1, 0.0 }, logRangeReading(4.0, 50.0));
  EXPECT_EQ(some.grid().at(some.grid().cellOf(4.1, 0.1)), 3);
  EXPECT_GT(some.grid().countSensed(), 15);

  laser.limits.no_return_clear = 0.0;
  SensorGridBuilder none(laser, GridGeometry());
  EXPECT_EQ(none.insert(Pose2D{ 0.1, 0.1, 0.0 }, rangeReading(kInf, 0.1, 8.0)), InsertOutcome::kInserted);
  EXPECT_EQ(none.grid().countSensed(), 0);

  // By default a no-return clears up to the range limit, which caps the reading's own maximum.
  SensorGridSpec capped = spec("laser", SensorModelKind::kRange);
  capped.limits.range_limit = 2.0;
  SensorGridBuilder to_limit(capped, GridGeometry());
  to_limit.insert(Pose2D{ 0.1, 0.1, 0.0 }, rangeReading(kInf, 0.1, 8.0));
  expected.clear();
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, 0.0 }, kInf, 2.0 }, &expected);
  EXPECT_EQ(to_limit.grid(), expected);
}

TEST(GridBuilder, ProximityAndContact)
{
  LocaleGridBuilder builder = ringBuilder();
  HimmGrid ir, bump;
  InfraredModel().insert(ProximityReading{ Pose2D{ 0.1, 0.1, 0.0 }, true, 0.1, 0.8 }, &ir);
  BumperModel().insert(ContactReading{ Pose2D{ 0.5, 0.1, 0.0 }, true }, &bump);
  builder.insert("infrared", Pose2D{ 0.1, 0.1, 0.0 }, proximityReading(true, 0.1, 0.8));
  builder.insert("bumper", Pose2D{ 0.5, 0.1, 0.0 }, contactReading(true));
  builder.insert("bumper", Pose2D{ 1.5, 0.1, 0.0 }, contactReading(false));  // a release changes nothing
  EXPECT_EQ(builder.sensor(1).grid(), ir);
  EXPECT_EQ(builder.sensor(2).grid(), bump);
  // A line length in the spec replaces each reading's max range.
  SensorGridSpec fixed = spec("ir", SensorModelKind::kProximity);
  fixed.line_length = 0.4;
  SensorGridBuilder short_line(fixed, GridGeometry());
  short_line.insert(Pose2D{ 0.1, 0.1, 0.0 }, proximityReading(false, 0.0, 0.8));
  HimmGrid expected;
  InfraredModel().insert(ProximityReading{ Pose2D{ 0.1, 0.1, 0.0 }, false, 0.0, 0.4 }, &expected);
  EXPECT_EQ(short_line.grid(), expected);
}

TEST(GridBuilder, LineOfSightIsTheEdgesBearingAndDistance)
{
  const SensorReading r = lineOfSight(3.0, 4.0, 0.3);
  EXPECT_DOUBLE_EQ(r.range, 5.0);
  EXPECT_DOUBLE_EQ(r.bearing, std::atan2(4.0, 3.0));
  EXPECT_TRUE(std::isinf(r.max_range));
  SensorGridBuilder vision(spec("vision", SensorModelKind::kRange), GridGeometry());
  EXPECT_EQ(vision.insert(Pose2D{ 0.1, 0.1, -0.2 }, r), InsertOutcome::kInserted);
  HimmGrid expected;
  SonarModel().insert(RangeReading{ Pose2D{ 0.1, 0.1, -0.2 + std::atan2(4.0, 3.0) }, 5.0, kInf }, &expected);
  EXPECT_EQ(vision.grid(), expected);
}

TEST(GridBuilder, NonFiniteOrFarReadingsNeverReachAGrid)
{
  LocaleGridBuilder builder = ringBuilder();
  EXPECT_EQ(builder.insert(0, Pose2D{ kNaN, 0.0, 0.0 }, rangeReading(2.0, 0.1, 5.0)), InsertOutcome::kRejectedPose);
  EXPECT_EQ(builder.insert(0, Pose2D{ 0.0, 0.0, kInf }, rangeReading(2.0, 0.1, 5.0)), InsertOutcome::kRejectedPose);
  EXPECT_EQ(builder.insert(0, Pose2D{ 0.0, 0.0, 0.0 }, rangeReading(2.0, 0.1, 5.0, kNaN)),
            InsertOutcome::kRejectedPose);
  EXPECT_EQ(builder.insert(0, Pose2D{ 3e9, 0.0, 0.0 }, rangeReading(2.0, 0.1, 5.0)), InsertOutcome::kRejectedPose);
  EXPECT_EQ(builder.insert(0, Pose2D{}, rangeReading(kNaN, 0.1, 5.0)), InsertOutcome::kRejectedReading);
  EXPECT_EQ(builder.insert(0, Pose2D{}, rangeReading(9.0, 0.1, 5.0)), InsertOutcome::kRejectedReading);
  // No echo along an endless or absurd maximum range: the ray is refused, not traced for ever.
  EXPECT_EQ(builder.insert(0, Pose2D{}, logRangeReading(kInf, kInf)), InsertOutcome::kRejectedRay);
  EXPECT_EQ(builder.insert(0, Pose2D{}, logRangeReading(2e9, 4e9)), InsertOutcome::kRejectedRay);
  EXPECT_EQ(builder.insert(0, Pose2D{}, logRangeReading(1.0, kNaN)), InsertOutcome::kRejectedRay);
  EXPECT_EQ(builder.insert(1, Pose2D{}, proximityReading(true, kNaN, 0.8)), InsertOutcome::kRejectedRay);
  for (int k = 0; k < builder.size(); ++k)
    EXPECT_EQ(builder.sensor(k).grid().countSensed(), 0) << builder.sensor(k).name();
  EXPECT_EQ(builder.grids(true).size(), 0u);
}

TEST(GridBuilder, GridsInSensorOrderAndOnlyTheUsedOnes)
{
  LocaleGridBuilder builder = ringBuilder();
  builder.insert("bumper", Pose2D{}, contactReading(true));
  const auto all = builder.grids();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].sensor, "sonar");
  EXPECT_EQ(all[2].sensor, "bumper");
  const auto used = builder.grids(true);
  ASSERT_EQ(used.size(), 1u);
  EXPECT_EQ(used[0].sensor, "bumper");
}

TEST(GridBuilder, BadSpecsAreNamed)
{
  SensorGridSpec bad = spec("sonar", SensorModelKind::kRange);
  bad.rules.hit_increment = 0;
  try
  {
    SensorGridBuilder b(bad, GridGeometry());
    FAIL() << "a zero hit increment was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("sonar"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LocaleGridBuilder({ spec("a", SensorModelKind::kRange), spec("a", SensorModelKind::kContact) },
                                 GridGeometry()),
               std::invalid_argument);
  EXPECT_THROW(ringBuilder().insert("laser", Pose2D{}, rangeReading(1.0, 0.1, 5.0)), std::out_of_range);
  SensorGridSpec limits = spec("laser", SensorModelKind::kRange);
  limits.limits.range_limit = -1.0;
  EXPECT_THROW(SensorGridBuilder(limits, GridGeometry()), std::invalid_argument);
  limits.limits.range_limit = 0.0;
  limits.limits.no_return_clear = kNaN;
  EXPECT_THROW(SensorGridBuilder(limits, GridGeometry()), std::invalid_argument);
}
