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
    model_ = locale_core::SonarModel(context_.rules);
    for (const std::string& topic : topicsParameter())
      subscribers_.push_back(
          nh_.subscribe(topic, 200, &SonarPlugin::enqueueRange, static_cast<SensorPlugin*>(this)));
    ROS_INFO("[%s] sonar plugin on %zu topics", name().c_str(), subscribers_.size());
  }

  void insert(const PendingReading& r, const locale_core::Pose2D& sensor, locale_core::HimmGrid* grid) override
  {
    model_.insert(rayReading(r, sensor), grid);
  }

private:
  locale_core::SonarModel model_;
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::SonarPlugin, locale_mapping::SensorPlugin)
