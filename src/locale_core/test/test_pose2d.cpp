#include <gtest/gtest.h>

#include <cmath>

#include "locale_core/pose2d.h"

using locale_core::Pose2D;

TEST(Pose2D, ComposeAndInverse)
{
  const Pose2D a{ 1.0, 2.0, M_PI / 2 }, b{ 0.5, 0.0, M_PI / 4 };
  const Pose2D ab = a.compose(b);
  EXPECT_NEAR(ab.x, 1.0, 1e-12);
  EXPECT_NEAR(ab.y, 2.5, 1e-12);
  EXPECT_NEAR(ab.theta, 3 * M_PI / 4, 1e-12);
  const Pose2D identity = a.inverse().compose(a);
  EXPECT_NEAR(identity.x, 0.0, 1e-12);
  EXPECT_NEAR(identity.y, 0.0, 1e-12);
  EXPECT_NEAR(identity.theta, 0.0, 1e-12);
  const Pose2D back = a.relative(ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
  EXPECT_NEAR((Pose2D{ 0, 0, 3 * M_PI }.compose(Pose2D{}).theta), M_PI, 1e-12) << "headings wrap to (-pi, pi]";
  EXPECT_FALSE((Pose2D{ NAN, 0, 0 }.isFinite()));
}
