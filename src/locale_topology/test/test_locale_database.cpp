#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "corridor.h"

using namespace locale_topology;

TEST(LocaleDatabase, RelationsGetDirectionsAndRoomsTheirDoorsFrame)
{
  const LocaleDatabase db = corridorDatabase();
  ASSERT_EQ(db.locales().size(), 8u);
  const auto& r = db.relations();
  const auto corridor = std::find_if(r.begin(), r.end(), [](const Relation& x) {
    return x.from == "door_0" && x.to == "door_1";
  });
  ASSERT_NE(corridor, r.end());
  EXPECT_EQ(corridor->direction, "east");
  EXPECT_DOUBLE_EQ(corridor->distance, 5.0);
  EXPECT_EQ(db.locale("room_2").entered_through, "door_2");
  EXPECT_DOUBLE_EQ(db.locale("room_2").frame.x, 10.0) << "a room uses its door's frame";
  EXPECT_EQ(db.roomOf("door_3"), "room_3");
  EXPECT_EQ(db.neighbours("door_1").size(), 3u) << "door_0, door_2 and room_1";
  EXPECT_EQ(compassDirection(-1, 0.5), "west");
  EXPECT_EQ(compassDirection(0.2, -3), "south");
}

TEST(LocaleDatabase, EditsAndBadRequestsNameTheLocale)
{
  LocaleDatabase db = corridorDatabase();
  db.renameLocale("room_1", "Seminar room");
  EXPECT_EQ(db.locale("room_1").name, "Seminar room");
  db.retrainLocale("door_1", { "door_1/run00", "door_1/run01" }, 0.3);
  EXPECT_EQ(db.locale("door_1").patterns.size(), 2u);
  db.removeLocale("door_1");
  EXPECT_FALSE(db.contains("door_1"));
  EXPECT_EQ(db.locale("room_1").entered_through, "") << "its door is gone";
  EXPECT_EQ(db.neighbours("door_0").size(), 1u) << "only room_0 left";
  try
  {
    db.locale("door_9");
    FAIL();
  }
  catch (const UnknownLocale& e)
  {
    EXPECT_NE(std::string(e.what()).find("door_9"), std::string::npos);
  }
  EXPECT_THROW(db.addLocale(Locale{ "door_0", "", LocaleType::kDoor, {}, "", {}, 0.0, {} }), std::invalid_argument);
  EXPECT_THROW(db.relate("door_0", "room_0", RelationKind::kCorridor), std::invalid_argument);
  EXPECT_THROW(db.relate("door_0", "door_0", RelationKind::kCorridor), std::invalid_argument);
  EXPECT_THROW(db.renameLocale("door_0", ""), std::invalid_argument);
  EXPECT_THROW(db.retrainLocale("door_0", {}, -1.0), std::invalid_argument);
  EXPECT_THROW(db.addLocale(Locale{ "room_9", "", LocaleType::kRoom, {}, "door_9", {}, 0.0, {} }),
               std::invalid_argument);
  EXPECT_FALSE(db.contains("room_9")) << "all or nothing";
}

TEST(NearestDoorTree, JoinsAStraightCorridorsDoorsInOrderAndABranchAlongIt)
{
  // Doors on both sides of a corridor along x, given out of order.
  const std::vector<std::pair<double, double>> corridor = { { 7.5, 2.4 }, { 1.8, 2.4 }, { 12.8, 0.0 }, { 4.0, 0.0 } };
  const auto edges = nearestDoorTree(corridor);
  ASSERT_EQ(edges.size(), 3u);
  using Edges = std::set<std::pair<int, int>>;
  const Edges expected = { { 1, 3 }, { 0, 3 }, { 0, 2 } };  // 1.8 - 4.0 - 7.5 - 12.8
  EXPECT_EQ(Edges(edges.begin(), edges.end()), expected);
  // A T: a branch going north from the corridor's middle door.
  const std::vector<std::pair<double, double>> tee = { { 0, 0 }, { 5, 0 }, { 10, 0 }, { 5, 5 }, { 5, 10 } };
  const auto t = nearestDoorTree(tee);
  const Edges branch = { { 0, 1 }, { 1, 2 }, { 1, 3 }, { 3, 4 } };
  EXPECT_EQ(Edges(t.begin(), t.end()), branch);
  EXPECT_TRUE(nearestDoorTree({ { 1.0, 1.0 } }).empty());
  EXPECT_TRUE(nearestDoorTree({}).empty());
}
