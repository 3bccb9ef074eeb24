// IR proximity detectors: sensor_msgs/Range (INFRARED), binary per REP-117 (+Inf nothing, -Inf or a
// finite in-range value a detection); the cells of a short line in front of each detector.
#include <pluginlib/class_list_macros.hpp>

#include <stdexcept>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class InfraredPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    locale_core::InfraredModelOptions options;
    options.detection_increment = incrementParameter("detection_increment", options.detection_increment);
    options.no_detection_decrement = incrementParameter("no_detection_decrement", options.no_detection_decrement);
    model_ = locale_core::InfraredModel(options);
    private_nh_.param("line_length", line_length_, 0.0);
    if (line_length_ < 0.0)
      throw std::invalid_argument("parameter " + private_nh_.resolveName("line_length") +
                                  " must be >= 0 m (0: each reading's max_range)");
    for (const std::string& topic : topicsParameter())
      subscribers_.push_back(
          nh_.subscribe(topic, 200, &InfraredPlugin::enqueueRange, static_cast<SensorPlugin*>(this)));
    ROS_INFO("[%s] infrared plugin on %zu topics", name().c_str(), subscribers_.size());
  }

  void insert(const PendingReading& r, const locale_core::Pose2D& sensor, locale_core::HimmGrid* grid) override
  {
    model_.insert(proximityReading(r, sensor, line_length_ > 0.0 ? line_length_ : r.max_range), grid);
  }

private:
  locale_core::InfraredModel model_;
  double line_length_ = 0.0;
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::InfraredPlugin, locale_mapping::SensorPlugin)
