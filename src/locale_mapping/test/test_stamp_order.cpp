#include <gtest/gtest.h>

#include "locale_mapping/stamp_order.h"

using locale_mapping::StampOrder;

TEST(StampOrder, DuplicatesAndMessagesOutOfOrderPerSource)
{
  StampOrder order(4);
  EXPECT_EQ(order.admit("sonar_0", 100), StampOrder::Verdict::kNew);
  EXPECT_EQ(order.admit("sonar_0", 200), StampOrder::Verdict::kNew);
  EXPECT_EQ(order.admit("sonar_0", 200), StampOrder::Verdict::kDuplicate);
  EXPECT_EQ(order.admit("sonar_0", 100), StampOrder::Verdict::kDuplicate) << "not only the latest";
  EXPECT_EQ(order.admit("sonar_1", 150), StampOrder::Verdict::kNew) << "each frame its own order";
  EXPECT_EQ(order.admit("sonar_0", 150), StampOrder::Verdict::kOutOfOrder);
  EXPECT_EQ(order.admit("sonar_0", 150), StampOrder::Verdict::kDuplicate) << "a late message delivered twice";
  EXPECT_EQ(order.admit("sonar_0", 300), StampOrder::Verdict::kNew);
  // Four stamps remembered: 100 has gone; older than the newest, it is out of order, not a duplicate.
  EXPECT_EQ(order.admit("sonar_0", 400), StampOrder::Verdict::kNew);
  EXPECT_EQ(order.admit("sonar_0", 100), StampOrder::Verdict::kOutOfOrder);
}

TEST(StampOrder, TheClockGoingBackForgetsEveryStamp)
{
  StampOrder order;
  EXPECT_FALSE(order.clockJumpedBack(1000));
  EXPECT_FALSE(order.clockJumpedBack(1000)) << "a clock standing still has not gone back";
  EXPECT_EQ(order.admit("laser", 900), StampOrder::Verdict::kNew);
  EXPECT_EQ(order.admit("laser", 950), StampOrder::Verdict::kNew);
  EXPECT_FALSE(order.clockJumpedBack(2000));
  // A bag played again: time starts over, and its first stamps are neither duplicates nor late.
  EXPECT_TRUE(order.clockJumpedBack(10));
  EXPECT_EQ(order.admit("laser", 900), StampOrder::Verdict::kNew);
  EXPECT_EQ(order.admit("laser", 950), StampOrder::Verdict::kNew);
  EXPECT_FALSE(order.clockJumpedBack(20));
  order.clear();
  EXPECT_FALSE(order.clockJumpedBack(5)) << "cleared: no clock read yet";
}
