#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "locale_core/csv.h"
#include "locale_core/dataset_index.h"

using namespace locale_core;

TEST(Csv, FieldsWithCommasQuotesAndLineBreaksRoundTrip)
{
  const std::vector<std::string> fields{ "room_a", "EB \"3,12\"", "two\nlines", "", "plain" };
  std::istringstream in(csvRecord(fields) + "\nnext,1\r\n");
  std::vector<std::string> read;
  ASSERT_TRUE(readCsvRecord(in, &read));
  EXPECT_EQ(read, fields);
  ASSERT_TRUE(readCsvRecord(in, &read));
  EXPECT_EQ(read, (std::vector<std::string>{ "next", "1" })) << "a Windows line end is not part of the last field";
  EXPECT_FALSE(readCsvRecord(in, &read));
  EXPECT_EQ(csvField("EB 312"), "EB 312");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
}

TEST(DatasetIndex, RowsRoundTripWithNamesThatNeedQuoting)
{
  const std::string path = testing::TempDir() + "/index_roundtrip.csv";
  DatasetIndexRow sim;
  sim.locale_id = "room_a";
  sim.locale_name = "Lab \"A, east\"";
  sim.locale_type = "room";
  sim.run = 3;
  sim.seed = 1234567890123ull;
  sim.path_length = 12.3456;
  sim.duration = 61.0;
  sim.map_error = Pose2D{ 0.1234, -0.05, 0.1 };
  sim.map_name = "room_a/room_a_run03";
  sim.cells = { { "sonar", 812 }, { "vision", 40 } };
  sim.route = { { 0.0, 0.75 }, { 1.5, 2.25 } };
  DatasetIndexRow log = sim;
  log.locale_type = "door";
  log.seed.reset();
  log.map_error.reset();
  log.route.clear();
  writeDatasetIndex(path, { sim, log });
  const DatasetIndex index = readDatasetIndex(path);
  EXPECT_TRUE(index.problems.empty());
  EXPECT_EQ(index.sensors, (std::vector<std::string>{ "sonar", "vision" }));
  ASSERT_EQ(index.rows.size(), 2u);
  const DatasetIndexRow& a = index.rows[0];
  EXPECT_EQ(a.locale_name, sim.locale_name);
  EXPECT_EQ(a.run, 3);
  EXPECT_EQ(*a.seed, sim.seed);
  EXPECT_NEAR(a.path_length, 12.346, 1e-9);
  EXPECT_NEAR(a.map_error->theta, 0.1, 1e-4);
  EXPECT_EQ(a.cells, sim.cells);
  ASSERT_EQ(a.route.size(), 2u);
  EXPECT_DOUBLE_EQ(a.route[1].y, 2.25);
  EXPECT_FALSE(index.rows[1].seed);
  EXPECT_FALSE(index.rows[1].map_error);
  EXPECT_TRUE(index.rows[1].route.empty());
  std::remove(path.c_str());
}

TEST(DatasetIndex, BadRowsAreNamedAndLeftOut)
{
  const std::string path = testing::TempDir() + "/index_bad.csv";
  std::ofstream(path) << "locale_id,locale_name,locale_type,run,map_name,route\n"
                         "door_a,A door,door,0,door_a/run0,0 0;1 1\n"
                         "door_b,B door,door\n"
                         "room_c,C,hall,0,room_c/run0,\n"
                         "room_d,D,room,x,room_d/run0,\n"
                         "room_e,E,room,1,room_e/run1,not a route\n";
  const DatasetIndex index = readDatasetIndex(path);
  ASSERT_EQ(index.rows.size(), 2u) << "an index without seed or map error columns (older ones) reads";
  EXPECT_EQ(index.rows[1].locale_id, "room_e");
  EXPECT_TRUE(index.rows[1].route.empty());
  ASSERT_EQ(index.problems.size(), 4u);
  EXPECT_EQ(index.problems[0].rfind("line 3:", 0), 0u) << index.problems[0];
  std::ofstream(path) << "locale_id,run\n";
  EXPECT_THROW(readDatasetIndex(path), std::runtime_error);
  std::remove(path.c_str());
  EXPECT_THROW(readDatasetIndex(path), std::runtime_error);
}
