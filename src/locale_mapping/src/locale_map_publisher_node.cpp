// Publishes the saved sensor maps of one locale, latched, one nav_msgs/OccupancyGrid per frame on
// ~<sensor>/grid: the same topics as the live mapper when run under the name himm_mapper.
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <vector>

#include "locale_core/locale_map_io.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/node_constants.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "locale_map_publisher");
  ros::NodeHandle pnh("~");
  std::string directory, name, frame;
  pnh.param<std::string>("directory", directory, ".");
  pnh.param<std::string>("frame_id", frame, "odom");
  if (!pnh.getParam("name", name))
  {
    ROS_FATAL("[locale_map_publisher] parameter %s (the locale map to publish) is missing",
              pnh.resolveName("name").c_str());
    return 1;
  }
  std::vector<locale_core::SensorGrid> grids;
  try
  {
    grids = locale_core::loadLocaleMaps(directory, name);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("[locale_map_publisher] cannot load locale map '%s' from %s: %s", name.c_str(), directory.c_str(),
              e.what());
    return 1;
  }
  std::vector<ros::Publisher> publishers;
  for (const auto& g : grids)
  {
    publishers.push_back(
        pnh.advertise<nav_msgs::OccupancyGrid>(g.sensor + "/" + locale_mapping::kGridTopicSuffix, 1, true));
    publishers.back().publish(locale_mapping::toOccupancyGrid(g.grid, frame, ros::Time::now()));
    ROS_INFO("[locale_map_publisher] %s/%s: %d cells sensed", name.c_str(), g.sensor.c_str(), g.grid.countSensed());
  }
  ros::spin();
  return 0;
}
