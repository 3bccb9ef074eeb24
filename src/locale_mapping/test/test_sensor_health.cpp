#include <gtest/gtest.h>

#include <string>

#include "locale_mapping/sensor_health.h"

using namespace locale_mapping;

namespace
{
std::string value(const SensorHealth& h, const std::string& key)
{
  for (const auto& [k, v] : h.values)
    if (k == key)
      return v;
  return "";
}
}  // namespace

TEST(SensorHealth, RatesAndLevelsFromTheCountersIncrease)
{
  locale_msgs::SensorStatus before, now;
  before.readings_used = 100;
  now.readings_used = 300;
  now.rejected_nan = 10;
  SensorHealth h = assessSensor(before, now, 2.0);
  EXPECT_EQ(h.level, SensorHealth::Level::kOk);
  EXPECT_DOUBLE_EQ(h.arrival_rate, 105.0);
  EXPECT_DOUBLE_EQ(h.used_rate, 100.0);
  EXPECT_NEAR(h.rejected_share, 10.0 / 210.0, 1e-12);
  EXPECT_EQ(value(h, "rejected: NaN ranges"), "10");
  EXPECT_EQ(value(h, "readings used since reset"), "300");

  // A silent sensor, then one whose readings are mostly refused, then all.
  EXPECT_EQ(assessSensor(now, now, 1.0).level, SensorHealth::Level::kWarn);
  EXPECT_EQ(assessSensor(now, now, 1.0).summary, "no readings");
  locale_msgs::SensorStatus later = now;
  later.readings_used += 10;
  later.rejected_no_transform += 30;
  h = assessSensor(now, later, 1.0);
  EXPECT_EQ(h.level, SensorHealth::Level::kWarn);
  EXPECT_EQ(h.summary, "75 % of readings rejected (mostly no transform)");
  later = now;
  later.rejected_stale += 5;
  h = assessSensor(now, later, 1.0);
  EXPECT_EQ(h.level, SensorHealth::Level::kError);
  EXPECT_EQ(h.summary, "every reading rejected (mostly stale stamps)");
  // Messages delivered twice are rejected readings too; late ones and time going back are told apart.
  later = now;
  later.readings_used += 10;
  later.rejected_duplicate += 30;
  later.out_of_order += 2;
  later.clock_jumps = 1;
  h = assessSensor(now, later, 1.0);
  EXPECT_EQ(h.summary, "75 % of readings rejected (mostly duplicated stamps)");
  EXPECT_EQ(value(h, "rejected: duplicated stamps"), "30");
  EXPECT_EQ(value(h, "out of order since reset"), "2");
  EXPECT_EQ(value(h, "ROS time went back, since reset"), "1");

  // Readings while not scanning are fine; a reset (counters back to small values) counts from 0.
  later = now;
  later.ignored_not_scanning += 40;
  EXPECT_EQ(assessSensor(now, later, 1.0).summary, "readings arriving, not scanning");
  locale_msgs::SensorStatus after_reset;
  after_reset.readings_used = 7;
  h = assessSensor(now, after_reset, 1.0);
  EXPECT_DOUBLE_EQ(h.used_rate, 7.0);
  EXPECT_EQ(h.level, SensorHealth::Level::kOk);
}
