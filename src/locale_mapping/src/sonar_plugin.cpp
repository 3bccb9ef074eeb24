// Sonar ring: a list of sensor_msgs/Range (ULTRASOUND) topics, one grid, the HIMM axis update.
#include <pluginlib/class_list_macros.hpp>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class SonarPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    subscribeRanges();
    ROS_INFO("[%s] sonar plugin on %zu topics", name().c_str(), subscribers_.size());
  }
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::SonarPlugin, locale_mapping::SensorPlugin)
