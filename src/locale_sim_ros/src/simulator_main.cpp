#include <ros/ros.h>

#include "locale_sim_ros/simulator_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "rome_simulator");
  ros::NodeHandle nh, private_nh("~");  // held here so a FATAL message is still printed
  try
  {
    locale_sim_ros::SimulatorNode node(nh, private_nh);
    node.spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("[rome_simulator] %s", e.what());
    return 1;
  }
  return 0;
}
