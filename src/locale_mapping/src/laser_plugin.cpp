// Laser scanners as range sensors: sensor_msgs/LaserScan topics; every beam_step-th beam is one narrow
// range reading on its own axis, inserted with the sonar's HIMM rule, so laser-only logs build
// sonar-like maps the thesis's features and classifiers take unchanged.
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/LaserScan.h>

#include <stdexcept>

#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class LaserPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    model_ = locale_core::SonarModel(context_.rules);
    private_nh_.param("beam_step", beam_step_, 1);
    if (beam_step_ < 1)
      throw std::invalid_argument("parameter " + private_nh_.resolveName("beam_step") +
                                  " must be >= 1 (1: every beam), got " + std::to_string(beam_step_));
    for (const std::string& topic : topicsParameter())
      subscribers_.push_back(nh_.subscribe(topic, 20, &LaserPlugin::enqueueScan, this));
    ROS_INFO("[%s] laser plugin on %zu topics, every %d%s beam", name().c_str(), subscribers_.size(), beam_step_,
             beam_step_ == 1 ? "" : "th");
  }

  void insert(const PendingReading& r, const locale_core::Pose2D& sensor, locale_core::HimmGrid* grid) override
  {
    model_.insert(rayReading(r, sensor), grid);  // along the beam, r.bearing from the scanner's axis
  }

private:
  void enqueueScan(const sensor_msgs::LaserScan::ConstPtr& msg)
  {
    std::string problem;
    const std::vector<PendingReading> beams = scanReadings(*msg, beam_step_, &problem);
    if (!problem.empty())
      rejectBadInput(problem);
    for (const PendingReading& r : beams)
      enqueue(r);
  }

  locale_core::SonarModel model_;
  int beam_step_ = 1;
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::LaserPlugin, locale_mapping::SensorPlugin)
