#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "locale_core/reading_checks.h"

using namespace locale_core;

TEST(ReadingChecks, Rep117Classes)
{
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(classifyRange(1.0, 0.1, 10.0), RangeClass::kInRange);
  EXPECT_EQ(classifyRange(10.0, 0.1, 10.0), RangeClass::kInRange);
  EXPECT_EQ(classifyRange(inf, 0.1, 10.0), RangeClass::kNoDetection);
  EXPECT_EQ(classifyRange(-inf, 0.1, 10.0), RangeClass::kDetectionTooClose);
  EXPECT_EQ(classifyRange(std::nan(""), 0.1, 10.0), RangeClass::kNaN);
  EXPECT_EQ(classifyRange(-0.5, 0.1, 10.0), RangeClass::kNegative);
  EXPECT_EQ(classifyRange(0.05, 0.1, 10.0), RangeClass::kOutOfLimits);
  EXPECT_EQ(classifyRange(10.5, 0.1, 10.0), RangeClass::kOutOfLimits);
  EXPECT_TRUE(isUsable(RangeClass::kNoDetection));
  EXPECT_FALSE(isUsable(RangeClass::kNaN));
  EXPECT_EQ(std::string(rangeClassName(RangeClass::kNegative)), "negative");
}
