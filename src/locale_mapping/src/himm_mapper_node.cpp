#include <ros/ros.h>

#include "locale_mapping/himm_mapper.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "himm_mapper");
  // Held here, not as temporaries: when the last NodeHandle dies roscpp shuts down, and the
  // ROS_FATAL below would print nothing.
  ros::NodeHandle nh, private_nh("~");
  try
  {
    locale_mapping::HimmMapper mapper(nh, private_nh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("[himm_mapper] bad configuration: %s", e.what());
    return 1;
  }
  return 0;
}
