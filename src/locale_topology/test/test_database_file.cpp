#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "corridor.h"
#include "locale_topology/database_file.h"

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
