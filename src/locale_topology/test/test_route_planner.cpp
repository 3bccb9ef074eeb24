#include <gtest/gtest.h>

#include "corridor.h"
#include "locale_topology/route_planner.h"

using namespace locale_topology;

TEST(RoutePlanner, AlongTheCorridorThenIntoTheRoom)
{
  const LocaleDatabase db = corridorDatabase();
  const auto route = planRoute(db, "door_3", "room_1");
  ASSERT_EQ(route.size(), 4u);
  EXPECT_EQ(route[0].locale, "door_3");
  EXPECT_EQ(route[0].direction, "");
  EXPECT_EQ(route[1].locale, "door_2");
  EXPECT_EQ(route[1].direction, "west");
  EXPECT_DOUBLE_EQ(route[1].distance, 5.0);
  EXPECT_EQ(route[2].locale, "door_1");
  EXPECT_EQ(route[3].locale, "room_1");
  EXPECT_EQ(route[3].direction, "enter");

  const auto out = planRoute(db, "room_0", "door_1");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].locale, "door_0");
  EXPECT_EQ(out[1].direction, "leave");
  EXPECT_EQ(out[2].direction, "east");
  EXPECT_EQ(planRoute(db, "door_2", "door_2").size(), 1u);
}

TEST(RoutePlanner, UnknownOrUnreachableLocalesAreNamed)
{
  LocaleDatabase db = corridorDatabase();
  EXPECT_THROW(planRoute(db, "door_0", "room_9"), UnknownLocale);
  db.addLocale(Locale{ "door_far", "", LocaleType::kDoor, Pose2D{ 100, 0, 0 }, "", {}, 0.0, {} });
  try
  {
    planRoute(db, "door_0", "door_far");
    FAIL();
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("door_far"), std::string::npos);
  }
  EXPECT_EQ(oppositeDirection("north"), "south");
}
