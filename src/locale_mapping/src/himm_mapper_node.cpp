#include <ros/ros.h>

#include "locale_mapping/himm_mapper.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "himm_mapper");
  try
  {
    locale_mapping::HimmMapper mapper(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("[himm_mapper] bad configuration: %s", e.what());
    return 1;
  }
  return 0;
}
