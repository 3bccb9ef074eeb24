#include <gtest/gtest.h>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include "locale_core/himm_metric_map.h"

using locale_core::CHimmGridMap;

namespace
{
const char* kIni = R"ini(
[map]
himmGrid_count=1
occupancyGrid_count=1

[map_himmGrid_00_creationOpts]
width=50
height=40
resolution=0.1
origin_x=-2.5
origin_y=-2.0

[map_himmGrid_00_insertOpts]
sensor_model=sonar
hit_increment=3
miss_decrement=1

[map_occupancyGrid_00_creationOpts]
min_x=-5
max_x=5
min_y=-5
max_y=5
resolution=0.1
)ini";

mrpt::obs::CObservationRange oneSonar(float range)
{
  mrpt::obs::CObservationRange obs;
  obs.minSensorDistance = 0.1f;
  obs.maxSensorDistance = 5.0f;
  mrpt::obs::CObservationRange::TMeasurement m;
  m.sensorPose = mrpt::math::TPose3D(0.3, 0.0, 0.0, 0.0, 0.0, 0.0);  // 0.3 m ahead of the base
  m.sensedDistance = range;
  obs.sensedData.push_back(m);
  return obs;
}
}  // namespace

TEST(HimmMetricMap, MultiMetricMapFromIniHoldsHimmGridBesideOccupancyGrid)
{
  mrpt::config::CConfigFileMemory ini(std::string{ kIni });
  mrpt::maps::TSetOfMetricMapInitializers inits;
  inits.loadFromConfigFile(ini, "map");
  mrpt::maps::CMultiMetricMap multi;
  multi.setListOfMaps(inits);
  ASSERT_EQ(multi.maps.size(), 2u);
  auto himm = multi.mapByClass<CHimmGridMap>();
  ASSERT_TRUE(himm);
  EXPECT_EQ(himm->grid().width(), 50);
  EXPECT_EQ(himm->grid().height(), 40);
  EXPECT_DOUBLE_EQ(himm->grid().geometry().resolution, 0.1);
  EXPECT_TRUE(himm->isEmpty());

  // Robot at (0.05, 0.05): the sensor at (0.35, 0.05), cell (floor(28.5), floor(20.5)) = (28, 20).
  // Range 1.0 ends at (1.35, 0.05): cell 38. Cells 28..37 cleared, 38 hit.
  multi.insertObservation(oneSonar(1.0f), mrpt::poses::CPose3D(0.05, 0.05, 0, 0, 0, 0));
  EXPECT_EQ(himm->grid().at(38, 20), 3);
  EXPECT_EQ(himm->grid().at(28, 20), 1);
  EXPECT_EQ(himm->grid().at(27, 20), 0) << "the robot centre's cell is not on the ray";
  EXPECT_EQ(himm->grid().countSensed(), 11);
}

TEST(HimmMetricMap, NoEchoOnlyClears)
{
  CHimmGridMap map;
  map.insertObservation(oneSonar(0.0f), mrpt::poses::CPose3D(0.1, 0.1, 0, 0, 0, 0));
  // MRPT says "no echo" with range 0: the 5 m ray is cleared and no cell is hit.
  for (int x = 0; x < 100; ++x)
    EXPECT_LE(map.grid().at(x, 50), 1);
  EXPECT_GT(map.grid().countSensed(), 20);
}

TEST(HimmMetricMap, SerializationRoundTrip)
{
  CHimmGridMap map;
  map.insertionOptions.rules.growth_rate_operator = true;
  map.insertObservation(oneSonar(2.0f), mrpt::poses::CPose3D(0.1, 0.1, 0, 0, 0, 0));
  mrpt::io::CMemoryStream buffer;
  auto archive = mrpt::serialization::archiveFrom(buffer);
  archive << map;
  buffer.Seek(0);
  CHimmGridMap copy;
  archive >> copy;
  EXPECT_TRUE(copy.grid() == map.grid());
  EXPECT_TRUE(copy.insertionOptions.rules.growth_rate_operator);
}

TEST(HimmMetricMap, BadIniKeyIsNamed)
{
  mrpt::config::CConfigFileMemory ini(std::string{ "[map]\nhimmGrid_count=1\n[map_himmGrid_00_insertOpts]\n"
                                                   "sensor_model=lidar\n" });
  mrpt::maps::TSetOfMetricMapInitializers inits;
  try
  {
    inits.loadFromConfigFile(ini, "map");
    FAIL() << "an unknown sensor_model must be refused";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find("sensor_model"), std::string::npos) << e.what();
  }
}
