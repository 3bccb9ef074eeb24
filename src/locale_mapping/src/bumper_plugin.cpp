// Bumpers: locale_msgs/BumperState topics; a contact increments the cell at the bumper frame's origin.
#include <pluginlib/class_list_macros.hpp>

#include <locale_msgs/BumperState.h>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class BumperPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    for (const std::string& topic : config().topics)
      subscribers_.push_back(nh_.subscribe(topic, 200, &BumperPlugin::onBumper, this));
    ROS_INFO("[%s] bumper plugin on %zu topics", name().c_str(), subscribers_.size());
  }

private:
  void onBumper(const locale_msgs::BumperState::ConstPtr& msg)
  {
    if (!admit(msg->header, 1))
      return;
    PendingReading r;
    r.header = msg->header;
    r.reading = locale_core::contactReading(msg->contact);
    enqueue(r);
  }
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::BumperPlugin, locale_mapping::SensorPlugin)
