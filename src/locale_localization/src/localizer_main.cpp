#include <ros/ros.h>

#include <memory>

#include "locale_localization/localizer_node.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "locale_localizer");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<locale_localization::LocaleLocalizer> node;
  try
  {
    node = std::make_unique<locale_localization::LocaleLocalizer>(nh, pnh);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("locale_localizer: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
