#include <ros/ros.h>

#include <memory>

#include "locale_manager/manager_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "locale_manager");
  ros::NodeHandle pnh("~");
  std::unique_ptr<locale_manager::LocaleManager> manager;
  try
  {
    manager = std::make_unique<locale_manager::LocaleManager>(pnh);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("locale_manager: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
