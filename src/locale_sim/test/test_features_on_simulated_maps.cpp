// Issue 5's agreement check on maps from the simulator: our moments and Hu invariants against OpenCV's.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "locale_features/features.h"
#include "locale_sim/dataset.h"
#include "locale_world/world_io.h"

using namespace locale_sim;
using locale_world::loadWorld;

TEST(FeaturesOnSimulatedMaps, AgreeWithOpenCv)
{
  const World world = loadWorld(std::string(LOCALE_SIM_MAPS) + "/eb_floor3.world.yaml");
  const DatasetOptions options;
  int compared = 0;
  for (const char* id : { "room_eb330", "door_d325", "room_eb360" })
  {
    locale_core::DatasetIndexRow record;
    for (const auto& map : mapLocaleRun(world, RobotDescription(), world.locale(id), 0, options, &record))
    {
      if (map.grid.countSensed() == 0)
        continue;  // the bumper map of a run that touched nothing
      const auto ours = locale_features::computeMoments(map.grid, locale_features::Centroid::kWeighted);
      const cv::Mat image(map.grid.height(), map.grid.width(), CV_8UC1, const_cast<uint8_t*>(map.grid.cells().data()));
      const cv::Moments theirs = cv::moments(image, false);
      double hu[7];
      cv::HuMoments(theirs, hu);
      const auto phi = locale_features::huInvariants(ours);
      EXPECT_NEAR(ours.mu[0][0], theirs.m00, 1e-12 * theirs.m00) << id << " " << map.sensor;
      EXPECT_NEAR(ours.mu[2][0], theirs.mu20, 1e-9 * std::abs(theirs.mu20)) << id << " " << map.sensor;
      for (int k = 0; k < 7; ++k)
        EXPECT_NEAR(phi[k], hu[k], 1e-9 * std::abs(hu[k]) + 1e-300) << id << " " << map.sensor << " phi" << k + 1;
      ++compared;
    }
  }
  EXPECT_GE(compared, 9) << "sonar, infrared and vision maps of three locales";
}
