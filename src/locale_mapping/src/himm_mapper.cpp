#include "locale_mapping/himm_mapper.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <cstdlib>
#include <stdexcept>

#include <locale_msgs/MapperStatus.h>
#include <nav_msgs/OccupancyGrid.h>

#include "locale_core/locale_map_io.h"
#include "locale_features/features.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/node_constants.h"
#include "locale_mapping/sensor_health.h"

namespace locale_mapping
{
namespace
{
std::string defaultSaveDirectory()
{
  if (const char* ros_home = std::getenv("ROS_HOME"))
    return std::string(ros_home) + "/locale_maps";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.ros/locale_maps";
}
}  // namespace

YAML::Node yamlOf(const XmlRpc::XmlRpcValue& value)
{
  XmlRpc::XmlRpcValue v = value;  // its accessors are not const
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeStruct:
    {
      YAML::Node out(YAML::NodeType::Map);
      for (auto& [key, member] : v)
        out[key] = yamlOf(member);
      return out;
    }
    case XmlRpc::XmlRpcValue::TypeArray:
    {
      YAML::Node out(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i)
        out.push_back(yamlOf(v[i]));
      return out;
    }
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
    {
      char text[32];
      std::snprintf(text, sizeof(text), "%.17g", static_cast<double>(v));
      return YAML::Node(std::string(text));
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    default:
      return YAML::Node();
  }
}

MapperParameters MapperParameters::read(const ros::NodeHandle& nh)
{
  XmlRpc::XmlRpcValue all;
  if (!nh.getParam(nh.getNamespace(), all))
    all = XmlRpc::XmlRpcValue();
  MapperParameters p;
  p.config = readMapperConfig(yamlOf(all), "parameter " + nh.getNamespace() + "/");
  MapperContext& c = p.context;
  c.locale_frame = p.config.locale_frame;
  c.geometry = p.config.geometry;
  c.max_reading_age = ros::Duration(p.config.max_reading_age);
  c.tf_wait = ros::Duration(p.config.tf_wait);
  p.save_directory = p.config.save_directory.empty() ? defaultSaveDirectory() : p.config.save_directory;
  return p;
}

HimmMapper::HimmMapper(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : nh_(nh)
  , private_nh_(private_nh)
  , params_(MapperParameters::read(private_nh))
  , tf_buffer_(ros::Duration(30.0))
  , tf_listener_(tf_buffer_, nh_)
  , loader_("locale_mapping", "locale_mapping::SensorPlugin")
  , scanning_(params_.config.start_scanning)
{
  params_.context.tf = &tf_buffer_;
  const auto& g = params_.context.geometry;
  ROS_INFO("[himm_mapper] locale_frame '%s', grid %d x %d of %.3f m from (%.2f, %.2f), +%d/-%d%s, "
           "max_reading_age %.2f s, tf_wait %.2f s, saving to %s",
           params_.context.locale_frame.c_str(), g.width, g.height, g.resolution, g.origin_x, g.origin_y,
           params_.config.rules.hit_increment, params_.config.rules.miss_decrement,
           params_.config.rules.growth_rate_operator ? ", growth-rate operator" : "",
           params_.context.max_reading_age.toSec(), params_.context.tf_wait.toSec(), params_.save_directory.c_str());

  for (const auto& spec : params_.config.plugins)
  {
    auto plugin = loader_.createUniqueInstance(spec.type);
    plugin->initialize(spec, private_nh_, params_.context);
    plugin->setScanning(scanning_);
    grid_publishers_.push_back(
        private_nh_.advertise<nav_msgs::OccupancyGrid>(spec.name + "/" + kGridTopicSuffix, 1, /*latch=*/true));
    plugins_.push_back(std::move(plugin));
    const size_t index = plugins_.size() - 1;
    last_diagnosed_.emplace_back(ros::Time::now(), plugins_[index]->status());
    diagnostics_.add(spec.name, [this, index](diagnostic_updater::DiagnosticStatusWrapper& stat) {
      diagnose(index, stat);
    });
  }
  diagnostics_.setHardwareID(ros::this_node::getName());
  // Started with the parameters read above (the servers take them from the parameter server).
  timing_server_ = std::make_unique<dynamic_reconfigure::Server<MapperTimingConfig>>(private_nh_);
  timing_server_->setCallback([this](MapperTimingConfig& c, uint32_t level) { onTiming(c, level); });
  for (size_t i = 0; i < plugins_.size(); ++i)
  {
    const std::string& type = params_.config.plugins[i].type;
    if (type != kSonarPlugin && type != kLaserPlugin)
      continue;
    range_servers_.push_back(std::make_unique<dynamic_reconfigure::Server<RangeLimitsConfig>>(
        ros::NodeHandle(private_nh_, params_.config.plugins[i].name)));
    range_servers_.back()->setCallback(
        [this, i](RangeLimitsConfig& c, uint32_t level) { onRangeLimits(i, c, level); });
  }
  status_publisher_ = private_nh_.advertise<locale_msgs::MapperStatus>(kStatusTopic, 1, /*latch=*/true);
  reset_service_ = private_nh_.advertiseService(kResetService, &HimmMapper::onReset, this);
  scanning_service_ = private_nh_.advertiseService(kSetScanningService, &HimmMapper::onSetScanning, this);
  save_service_ = private_nh_.advertiseService(kSaveLocaleMapsService, &HimmMapper::onSave, this);
  features_service_ = private_nh_.advertiseService(kLocaleFeaturesService, &HimmMapper::onFeatures, this);
  update_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.config.update_rate), &HimmMapper::onUpdateTimer, this);
  publish_timer_ =
      nh_.createTimer(ros::Duration(1.0 / params_.config.publish_rate), &HimmMapper::onPublishTimer, this);
  publish(true);
}

void HimmMapper::onUpdateTimer(const ros::TimerEvent&)
{
  for (auto& plugin : plugins_)
    plugin->update();
}

void HimmMapper::onPublishTimer(const ros::TimerEvent& e)
{
  publish(false);
  if (!(e.current_real < e.last_real))
  {
    diagnostics_.update();  // at its own ~diagnostic_period
    return;
  }
  // ROS time went back: the updater would wait for the time it set ahead, maybe never (a bag looping
  // faster than that). Rates are measured from now on.
  for (auto& [then, status] : last_diagnosed_)
    then = e.current_real;
  diagnostics_.force_update();
}

void HimmMapper::onTiming(MapperTimingConfig& config, uint32_t)
{
  params_.config.max_reading_age = config.max_reading_age;
  params_.config.tf_wait = config.tf_wait;
  params_.context.max_reading_age = ros::Duration(config.max_reading_age);
  params_.context.tf_wait = ros::Duration(config.tf_wait);
  for (auto& plugin : plugins_)
    plugin->setTiming(params_.context.max_reading_age, params_.context.tf_wait);
  ROS_INFO("[himm_mapper] max_reading_age %.2f s, tf_wait %.2f s", config.max_reading_age, config.tf_wait);
}

void HimmMapper::onRangeLimits(size_t plugin, RangeLimitsConfig& config, uint32_t)
{
  PluginConfig& spec = params_.config.plugins[plugin];
  locale_core::RangeLimits limits = spec.grid.limits;
  limits.range_limit = config.range_limit;
  limits.no_return_clear = config.no_return_clear < 0.0 ? std::numeric_limits<double>::infinity() : config.no_return_clear;
  try
  {
    plugins_[plugin]->setRangeLimits(limits);
    spec.grid.limits = limits;
    ROS_INFO("[himm_mapper] %s: range_limit %.2f m, no_return_clear %.2f m", spec.name.c_str(), limits.range_limit,
             limits.no_return_clear);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_ERROR("[himm_mapper] %s: range limits refused (%s); keeping the ones in use", spec.name.c_str(), e.what());
    config.range_limit = spec.grid.limits.range_limit;
    config.no_return_clear = std::isinf(spec.grid.limits.no_return_clear) ? -1.0 : spec.grid.limits.no_return_clear;
  }
}

void HimmMapper::diagnose(size_t plugin, diagnostic_updater::DiagnosticStatusWrapper& stat)
{
  const ros::Time now = ros::Time::now();
  const locale_msgs::SensorStatus status = plugins_[plugin]->status();
  auto& [then, before] = last_diagnosed_[plugin];
  const SensorHealth h = assessSensor(before, status, (now - then).toSec());
  then = now;
  before = status;
  using diagnostic_msgs::DiagnosticStatus;
  const unsigned char level = h.level == SensorHealth::Level::kOk   ? DiagnosticStatus::OK :
                              h.level == SensorHealth::Level::kWarn ? DiagnosticStatus::WARN :
                                                                      DiagnosticStatus::ERROR;
  stat.summary(level, h.summary);
  stat.add("type", status.type);
  stat.add("scanning", scanning_ ? "true" : "false");
  for (const auto& [key, value] : h.values)
    stat.add(key, value);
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
