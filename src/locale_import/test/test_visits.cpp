#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "locale_import/visits.h"

using locale_core::Pose2D;
using namespace locale_import;

namespace
{
const char* kLocales = R"(
locales:
  - {id: room_a, name: Room A, type: room, frame: [0, 2, 1.5707963], polygon: [[-2, 2], [2, 2], [2, 6], [-2, 6]]}
  - {id: door_a, type: door, frame: [0, 2, 1.5707963], polygon: [[-1, 0], [1, 0], [1, 2], [-1, 2]]}
)";

std::vector<LocaleRegion> regions()
{
  std::istringstream in(kLocales);
  return readLocaleRegions(in, "locales.yaml");
}
}  // namespace

TEST(Visits, LocalesAreReadWithTheirFrames)
{
  const auto r = regions();
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].name, "Room A");
  EXPECT_EQ(r[1].name, "door_a") << "the id when no name is given";
  EXPECT_EQ(r[1].type, "door");
  EXPECT_DOUBLE_EQ(r[0].frame.y, 2.0);
  EXPECT_EQ(r[0].polygon.size(), 4u);
  EXPECT_TRUE(r[0].contains(0.5, 3.0));
  EXPECT_FALSE(r[0].contains(0.5, 1.0));
}

TEST(Visits, AlignedMovesPolygonsAndFramesIntoTheLogsFrame)
{
  // The locales' frame lies at (10, 0) of the log's, turned a quarter left: its (2, 10) is the log's (0, 2).
  const auto r = aligned(regions(), Pose2D{ 10.0, 0.0, M_PI / 2 });
  const Pose2D f = r[0].frame;
  EXPECT_NEAR(f.x, 10.0 - 2.0, 1e-9);  // (0, 2) of the locales' frame: (10 - 2, 0)
  EXPECT_NEAR(f.y, 0.0, 1e-9);
  EXPECT_NEAR(f.theta, 1.5707963 + M_PI / 2, 1e-9);
  EXPECT_NEAR(r[0].polygon[0].x, 10.0 - 2.0, 1e-9);  // (-2, 2) -> (10 - 2, -2)
  EXPECT_NEAR(r[0].polygon[0].y, -2.0, 1e-9);
  EXPECT_TRUE(r[0].contains(10.0 - 4.0, 0.0));   // (0, 4) of the locales' frame: inside room A
  EXPECT_FALSE(r[0].contains(0.0, 4.0));
}

TEST(Visits, ABadEntryIsNamed)
{
  for (const char* bad : { "locales: []", "locales:\n  - {id: x, type: hall, frame: [0, 0, 0], polygon: [[0,0],[1,0],[1,1]]}",
                           "locales:\n  - {id: x, type: room, polygon: [[0,0],[1,0],[1,1]]}",
                           "locales:\n  - {id: x, type: room, frame: [0, 0], polygon: [[0,0],[1,0],[1,1]]}" })
  {
    std::istringstream in(bad);
    try
    {
      readLocaleRegions(in, "bad.yaml");
      ADD_FAILURE() << "accepted: " << bad;
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  }
  std::istringstream in("locales:\n  - {id: x, type: hall, frame: [0, 0, 0], polygon: [[0,0],[1,0],[1,1]]}");
  EXPECT_THROW(
      {
        try
        {
          readLocaleRegions(in, "bad.yaml");
        }
        catch (const std::runtime_error& e)
        {
          EXPECT_NE(std::string(e.what()).find("locales[0]: type must be room or door"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
}

TEST(Visits, EveryStayLongEnoughIsOneVisit)
{
  // Along the corridor (y < 0), into the door region, the room for 30 s, out through the door (5 s: too
  // short), back in the room for 25 s, and out again.
  Trajectory t;
  double time = 0.0;
  const auto stay = [&](double x, double y, double seconds) {
    for (double s = 0; s < seconds; s += 1.0)
      t.emplace_back(time++, Pose2D{ x + 0.01 * s, y, 0.0 });
  };
  stay(0, -1, 10);
  stay(0, 1, 5);
  stay(0, 4, 31);
  stay(0, 1, 5);
  stay(0, 4, 26);
  stay(0, -1, 3);
  const auto visits = findVisits(t, regions(), 20.0);
  ASSERT_EQ(visits.size(), 2u);
  EXPECT_EQ(visits[0].locale, 0u);
  EXPECT_DOUBLE_EQ(visits[0].start, 15.0);
  EXPECT_DOUBLE_EQ(visits[0].end, 45.0);
  EXPECT_NEAR(visits[0].path_length, 0.30, 1e-9);
  EXPECT_DOUBLE_EQ(visits[1].start, 51.0);
  EXPECT_EQ(findVisits(t, regions(), 4.0).size(), 4u) << "the door's 5 s stays too";
}

TEST(Visits, AWorldsLocalesAreRoomsByPolygonAndDoorsByDisc)
{
  const auto r = regionsOfWorld(LOCALE_IMPORT_TEST_WORLD);
  ASSERT_EQ(r.size(), 20u);  // EB floor 3: 10 rooms, 10 doors
  const auto find = [&](const std::string& id) {
    return *std::find_if(r.begin(), r.end(), [&](const LocaleRegion& x) { return x.id == id; });
  };
  const LocaleRegion door = find("door_d312"), room = find("room_eb312");
  EXPECT_EQ(door.type, "door");
  EXPECT_DOUBLE_EQ(door.radius, 3.0);
  EXPECT_NEAR(door.frame.x, 1.85, 1e-9);  // the doorway's midpoint, y into the room (north)
  EXPECT_NEAR(door.frame.y, 2.4, 1e-9);
  EXPECT_NEAR(door.frame.theta, 0.0, 1e-9);
  EXPECT_TRUE(door.contains(1.85, 0.0));
  EXPECT_EQ(room.type, "room");
  EXPECT_NEAR(room.frame.x, door.frame.x, 1e-9);
  EXPECT_TRUE(room.contains(2.5, 4.0));
  EXPECT_FALSE(room.contains(2.5, 1.0));
  // A drive from the corridor into EB 312: the door's visit and the room's overlap in time; it starts
  // within 3 m of EB 315's doorway across the corridor too.
  Trajectory t;
  for (int k = 0; k <= 40; ++k)
    t.emplace_back(k, Pose2D{ 1.85, 0.5 + 0.1 * k, M_PI / 2 });
  const auto visits = findVisits(t, r, 5.0);
  ASSERT_EQ(visits.size(), 3u);
  EXPECT_EQ(r[visits[0].locale].id, "door_d312");
  EXPECT_EQ(r[visits[1].locale].id, "door_d315");
  EXPECT_EQ(r[visits[2].locale].id, "room_eb312");
  EXPECT_LT(visits[2].start, visits[0].end);
}
