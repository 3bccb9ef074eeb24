// IR proximity detectors: sensor_msgs/Range (INFRARED), binary per REP-117 (+Inf nothing, -Inf or a
// finite in-range value a detection); the cells of a short line in front of each detector.
#include <pluginlib/class_list_macros.hpp>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class InfraredPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    subscribeRanges();
    ROS_INFO("[%s] infrared plugin on %zu topics", name().c_str(), subscribers_.size());
  }
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::InfraredPlugin, locale_mapping::SensorPlugin)
