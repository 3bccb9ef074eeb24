// Laser scanners as range sensors: sensor_msgs/LaserScan topics; every beam_step-th beam is one narrow
// range reading on its own axis, inserted with the sonar's HIMM rule, so laser-only logs build
// sonar-like maps the thesis's features and classifiers take unchanged.
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/LaserScan.h>

#include <algorithm>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class LaserPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    for (const std::string& topic : config().topics)
      subscribers_.push_back(nh_.subscribe(topic, 20, &LaserPlugin::enqueueScan, this));
    ROS_INFO("[%s] laser plugin on %zu topics, every %d%s beam", name().c_str(), subscribers_.size(),
             config().beam_step, config().beam_step == 1 ? "" : "th");
  }

private:
  void enqueueScan(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    const size_t step = static_cast<size_t>(std::max(1, config().beam_step));
    if (!admit(msg->header, (msg->ranges.size() + step - 1) / step))
      return;
    std::string problem;
    const std::vector<PendingReading> beams = scanReadings(*msg, config().beam_step, &problem);
    if (!problem.empty())
      rejectBadInput(problem);
    for (const PendingReading& r : beams)
      enqueue(r);
  }
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::LaserPlugin, locale_mapping::SensorPlugin)
