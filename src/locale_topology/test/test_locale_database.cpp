#include <gtest/gtest.h>

#include <cmath>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "corridor.h"

using namespace locale_topology;

namespace
{
std::string tempPath(const std::string& name)
{
  return "/tmp/locale_topology_test_" + std::to_string(::getpid()) + "_" + name;
}
void writeText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}
std::string readText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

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

TEST(DatabaseFile, RoundTripKeepsThePreviousAndRefusesBadFiles)
{
  const std::string path = tempPath("db.yaml");
  std::remove(path.c_str());
  std::remove((path + ".previous").c_str());
  std::remove((path + ".refused").c_str());
  LocaleDatabase db = corridorDatabase();
  db.retrainLocale("door_2", { "door_2/run00" }, 0.25);
  db.setRoute("room_2", { { 0.1, 0.75 }, { -1.25, 2.5 }, { 0.0, 0.8 } });
  EXPECT_THROW(db.setRoute("room_2", { { 0.0, std::nan("") } }), std::invalid_argument);
  EXPECT_THROW(db.setRoute("room_9", {}), std::invalid_argument);
  saveDatabase(db, path);
  const LocaleDatabase back = loadDatabase(path);
  EXPECT_EQ(databaseToYaml(back), databaseToYaml(db)) << "bit-identical round trip";
  ASSERT_EQ(back.locale("room_2").route.size(), 3u);
  EXPECT_DOUBLE_EQ(back.locale("room_2").route[1].first, -1.25);
  EXPECT_TRUE(back.locale("room_1").route.empty());
  EXPECT_EQ(back.locale("room_3").entered_through, "door_3");
  EXPECT_DOUBLE_EQ(back.locale("door_2").rejection_distance, 0.25);

  db.renameLocale("room_0", "Office");
  saveDatabase(db, path);
  EXPECT_EQ(loadDatabase(path + ".previous").locale("room_0").name, "Room 0") << "one step back";

  // A corrupt file: refused with its line, the previous database used instead.
  writeText(path, "format_version: 1\nlocales: [ {id: x\n");
  try
  {
    loadDatabase(path);
    FAIL();
  }
  catch (const DatabaseError& e)
  {
    EXPECT_NE(std::string(e.what()).find("not valid YAML at line"), std::string::npos) << e.what();
  }
  std::string problem;
  bool from_previous = false;
  const LocaleDatabase fallback = loadDatabaseOrPrevious(path, &problem, &from_previous);
  EXPECT_TRUE(from_previous);
  EXPECT_FALSE(problem.empty());
  EXPECT_EQ(fallback.locale("room_0").name, "Room 0");
  // Saving over the refused file sets it aside and keeps the good previous one.
  saveDatabase(fallback, path);
  EXPECT_EQ(readText(path + ".refused"), "format_version: 1\nlocales: [ {id: x\n");
  EXPECT_EQ(loadDatabase(path + ".previous").locale("room_0").name, "Room 0");

  // A newer format is refused by name; so is a relation to an unknown locale.
  writeText(path, "format_version: 2\nlocales: []\n");
  EXPECT_THROW(
      {
        try
        {
          loadDatabase(path);
        }
        catch (const DatabaseError& e)
        {
          EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos);
          throw;
        }
      },
      DatabaseError);
  writeText(path, "format_version: 1\nlocales:\n  - {id: a, type: door, frame: [0, 0, 0]}\nrelations:\n"
                  "  - {from: a, to: b, kind: corridor}\n");
  EXPECT_THROW(loadDatabase(path), DatabaseError);
  writeText(path, "format_version: 1\nlocales:\n  - {id: a, type: hall, frame: [0, 0, 0]}\n");
  EXPECT_THROW(loadDatabase(path), DatabaseError);
  writeText(path, "format_version: 1\nlocales:\n  - {id: a, type: door, frame: [0, 0]}\n");
  EXPECT_THROW(loadDatabase(path), DatabaseError);
  writeText(path, "format_version: 1\nlocales:\n  - {id: a, type: door, frame: [0, 0, 0], route: [[1, 2], [3]]}\n");
  EXPECT_THROW(loadDatabase(path), DatabaseError);
  EXPECT_THROW(loadDatabase(tempPath("missing.yaml")), DatabaseError);
  for (const char* suffix : { "", ".previous", ".refused" })
    std::remove((path + suffix).c_str());
}
