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
    locale_core::BumperModelOptions options;
    options.contact_increment = incrementParameter("contact_increment", options.contact_increment);
    model_ = locale_core::BumperModel(options);
    for (const std::string& topic : topicsParameter())
      subscribers_.push_back(nh_.subscribe(topic, 200, &BumperPlugin::onBumper, this));
    ROS_INFO("[%s] bumper plugin on %zu topics", name().c_str(), subscribers_.size());
  }

  void insert(const PendingReading& r, const locale_core::Pose2D& contact_point, locale_core::HimmGrid* grid) override
  {
    model_.insert(locale_core::ContactReading{ contact_point, r.contact }, grid);
  }

private:
  void onBumper(const locale_msgs::BumperState::ConstPtr& msg)
  {
    PendingReading r;
    r.header = msg->header;
    r.contact = msg->contact;
    enqueue(r);
  }

  locale_core::BumperModel model_;
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::BumperPlugin, locale_mapping::SensorPlugin)
