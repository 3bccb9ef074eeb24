#include "locale_mapping/himm_mapper.h"

#include <cstdlib>
#include <stdexcept>

#include <locale_msgs/MapperStatus.h>
#include <nav_msgs/OccupancyGrid.h>

#include "locale_core/locale_map_io.h"
#include "locale_features/features.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/node_constants.h"

namespace locale_mapping
{
namespace
{
double positiveParameter(const ros::NodeHandle& nh, const std::string& key, double default_value)
{
  double value;
  nh.param(key, value, default_value);
  if (!(value > 0.0))
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be > 0, got " + std::to_string(value));
  return value;
}

/// Runs a core validation and prefixes its message with the ROS parameter names it is about.
template <class Validate>
void validateNamed(Validate validate, const std::string& prefix)
{
  try
  {
    validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(prefix + e.what());
  }
}

std::string defaultSaveDirectory()
{
  if (const char* ros_home = std::getenv("ROS_HOME"))
    return std::string(ros_home) + "/locale_maps";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.ros/locale_maps";
}

std::vector<MapperParameters::Plugin> readPlugins(const ros::NodeHandle& nh)
{
  XmlRpc::XmlRpcValue list;
  const std::string key = nh.resolveName("plugins");
  if (!nh.getParam("plugins", list))
    throw std::invalid_argument("parameter " + key + " is missing: give a list of {name, type}");
  if (list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() == 0)
    throw std::invalid_argument("parameter " + key + " must be a non-empty list of {name, type}");
  std::vector<MapperParameters::Plugin> plugins;
  for (int i = 0; i < list.size(); ++i)
  {
    XmlRpc::XmlRpcValue& entry = list[i];
    if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct || !entry.hasMember("name") || !entry.hasMember("type") ||
        entry["name"].getType() != XmlRpc::XmlRpcValue::TypeString ||
        entry["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::invalid_argument("parameter " + key + "[" + std::to_string(i) +
                                  "] must be {name: <string>, type: <string>}");
    MapperParameters::Plugin plugin{ static_cast<std::string>(entry["name"]), static_cast<std::string>(entry["type"]) };
    locale_core::validateMapName(plugin.name, "plugin name");  // it names topics and saved frames
    for (const auto& other : plugins)
      if (other.name == plugin.name)
        throw std::invalid_argument("parameter " + key + " names plugin '" + plugin.name + "' twice");
    plugins.push_back(plugin);
  }
  return plugins;
}
}  // namespace

MapperParameters MapperParameters::read(const ros::NodeHandle& nh)
{
  MapperParameters p;
  MapperContext& c = p.context;
  nh.param<std::string>("locale_frame", c.locale_frame, c.locale_frame);
  if (c.locale_frame.empty())
    throw std::invalid_argument("parameter " + nh.resolveName("locale_frame") + " must not be empty");
  nh.param("grid_width", c.geometry.width, c.geometry.width);
  nh.param("grid_height", c.geometry.height, c.geometry.height);
  nh.param("resolution", c.geometry.resolution, c.geometry.resolution);
  nh.param("origin_x", c.geometry.origin_x, c.geometry.origin_x);
  nh.param("origin_y", c.geometry.origin_y, c.geometry.origin_y);
  validateNamed([&] { c.geometry.validate(); }, "parameters grid_width/grid_height/resolution/origin_*: ");
  nh.param("hit_increment", c.rules.hit_increment, c.rules.hit_increment);
  nh.param("miss_decrement", c.rules.miss_decrement, c.rules.miss_decrement);
  nh.param("growth_rate_operator", c.rules.growth_rate_operator, c.rules.growth_rate_operator);
  validateNamed([&] { c.rules.validate(); }, "parameter " + nh.resolveName("") + "/");
  c.max_reading_age = ros::Duration(positiveParameter(nh, "max_reading_age", c.max_reading_age.toSec()));
  c.tf_wait = ros::Duration(positiveParameter(nh, "tf_wait", c.tf_wait.toSec()));
  p.update_rate = positiveParameter(nh, "update_rate", p.update_rate);
  p.publish_rate = positiveParameter(nh, "publish_rate", p.publish_rate);
  nh.param<std::string>("save_directory", p.save_directory, defaultSaveDirectory());
  nh.param("start_scanning", p.start_scanning, p.start_scanning);
  p.plugins = readPlugins(nh);
  return p;
}

HimmMapper::HimmMapper(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : nh_(nh)
  , private_nh_(private_nh)
  , params_(MapperParameters::read(private_nh))
  , tf_buffer_(ros::Duration(30.0))
  , tf_listener_(tf_buffer_, nh_)
  , loader_("locale_mapping", "locale_mapping::SensorPlugin")
  , scanning_(params_.start_scanning)
{
  params_.context.tf = &tf_buffer_;
  const auto& g = params_.context.geometry;
  ROS_INFO("[himm_mapper] locale_frame '%s', grid %d x %d of %.3f m from (%.2f, %.2f), +%d/-%d%s, "
           "max_reading_age %.2f s, tf_wait %.2f s, saving to %s",
           params_.context.locale_frame.c_str(), g.width, g.height, g.resolution, g.origin_x, g.origin_y,
           params_.context.rules.hit_increment, params_.context.rules.miss_decrement,
           params_.context.rules.growth_rate_operator ? ", growth-rate operator" : "",
           params_.context.max_reading_age.toSec(), params_.context.tf_wait.toSec(), params_.save_directory.c_str());

  for (const auto& spec : params_.plugins)
  {
    auto plugin = loader_.createUniqueInstance(spec.type);
    plugin->initialize(spec.name, spec.type, private_nh_, params_.context);
    plugin->setScanning(scanning_);
    grid_publishers_.push_back(
        private_nh_.advertise<nav_msgs::OccupancyGrid>(spec.name + "/" + kGridTopicSuffix, 1, /*latch=*/true));
    plugins_.push_back(std::move(plugin));
  }
  status_publisher_ = private_nh_.advertise<locale_msgs::MapperStatus>(kStatusTopic, 1, /*latch=*/true);
  reset_service_ = private_nh_.advertiseService(kResetService, &HimmMapper::onReset, this);
  scanning_service_ = private_nh_.advertiseService(kSetScanningService, &HimmMapper::onSetScanning, this);
  save_service_ = private_nh_.advertiseService(kSaveLocaleMapsService, &HimmMapper::onSave, this);
  features_service_ = private_nh_.advertiseService(kLocaleFeaturesService, &HimmMapper::onFeatures, this);
  update_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.update_rate), &HimmMapper::onUpdateTimer, this);
  publish_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.publish_rate), &HimmMapper::onPublishTimer, this);
  publish(true);
}

void HimmMapper::onUpdateTimer(const ros::TimerEvent&)
{
  for (auto& plugin : plugins_)
    plugin->update();
}

void HimmMapper::onPublishTimer(const ros::TimerEvent&)
{
  publish(false);
}

void HimmMapper::publish(bool force)
{
  const ros::Time now = ros::Time::now();
  locale_msgs::MapperStatus status;
  status.header.stamp = now;
  status.header.frame_id = params_.context.locale_frame;
  status.scanning = scanning_;
  status.locale_frame = params_.context.locale_frame;
  for (size_t i = 0; i < plugins_.size(); ++i)
  {
    if (plugins_[i]->takeChanged() || force)
      grid_publishers_[i].publish(toOccupancyGrid(plugins_[i]->grid(), params_.context.locale_frame, now));
    status.sensors.push_back(plugins_[i]->status());
  }
  status_publisher_.publish(status);
}

bool HimmMapper::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  for (auto& plugin : plugins_)
    plugin->reset();
  publish(true);
  res.success = true;
  res.message = "cleared " + std::to_string(plugins_.size()) + " grids and their counters";
  ROS_INFO("[himm_mapper] %s", res.message.c_str());
  return true;
}

bool HimmMapper::onSetScanning(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res)
{
  for (auto& plugin : plugins_)  // what arrived while the old state held is handled under it
    plugin->update();
  scanning_ = req.data;
  for (auto& plugin : plugins_)
    plugin->setScanning(scanning_);
  publish(true);
  res.success = true;
  res.message = scanning_ ? "scanning" : "not scanning";
  ROS_INFO("[himm_mapper] %s", res.message.c_str());
  return true;
}

bool HimmMapper::onSave(locale_msgs::SaveLocaleMaps::Request& req, locale_msgs::SaveLocaleMaps::Response& res)
{
  // Land what has arrived so far, so a save right after the last reading includes it.
  for (auto& plugin : plugins_)
    plugin->update();
  std::vector<locale_core::SensorGrid> grids;
  for (const auto& plugin : plugins_)
    grids.push_back(locale_core::SensorGrid{ plugin->name(), plugin->grid() });
  try
  {
    for (const std::string& path : locale_core::saveLocaleMaps(params_.save_directory, req.name, grids))
      res.files.push_back(path);
    res.success = true;
    res.message = "saved " + std::to_string(grids.size()) + " sensor maps of '" + req.name + "' to " +
                  params_.save_directory;
    ROS_INFO("[himm_mapper] %s", res.message.c_str());
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
    ROS_ERROR("[himm_mapper] save of '%s' failed: %s", req.name.c_str(), e.what());
  }
  return true;
}

bool HimmMapper::onFeatures(locale_msgs::GetLocaleFeatures::Request& req,
                            locale_msgs::GetLocaleFeatures::Response& res)
{
  std::map<std::string, locale_core::HimmGrid> maps;
  try
  {
    if (req.name.empty())
    {
      for (auto& plugin : plugins_)
        plugin->update();
      for (const auto& plugin : plugins_)
        maps.emplace(plugin->name(), plugin->grid());
    }
    else
      for (const auto& g :
           locale_core::loadLocaleMaps(req.directory.empty() ? params_.save_directory : req.directory, req.name))
        maps.emplace(g.sensor, g.grid);
    locale_features::FeatureOptions options;
    if (!req.sensors.empty())
      options.sensors = req.sensors;
    options.log_scale = req.log_scale;
    const auto features = locale_features::computeFeatures(maps, options);
    res.names = features.names;
    res.values = features.values;
    res.empty_sensors = features.empty_sensors;
    res.success = true;
    res.message = std::to_string(res.values.size()) + " features of " +
                  (req.name.empty() ? std::string("the current grids") : "'" + req.name + "'");
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
    ROS_WARN("[himm_mapper] locale_features of '%s' failed: %s", req.name.c_str(), e.what());
  }
  return true;
}

}  // namespace locale_mapping
