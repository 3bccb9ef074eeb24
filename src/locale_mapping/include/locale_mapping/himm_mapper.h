/**
 * @file himm_mapper.h
 * @brief The HIMM mapper node: one grid per sensor plugin, placed with tf2, published and saved.
 */
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>
#include <vector>

#include <locale_msgs/GetLocaleFeatures.h>
#include <locale_msgs/SaveLocaleMaps.h>

#include "locale_mapping/MapperTimingConfig.h"
#include "locale_mapping/RangeLimitsConfig.h"
#include "locale_mapping/mapper_config.h"
#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
/// Every parameter of the node, with its default; read and checked in one place (readMapperConfig).
struct MapperParameters
{
  MapperConfig config;
  MapperContext context;       ///< for the plugins, from config
  std::string save_directory;  ///< where save_locale_maps writes; default $ROS_HOME/locale_maps

  /// @throws std::invalid_argument naming the bad parameter.
  static MapperParameters read(const ros::NodeHandle& private_nh);
};

/// A parameter tree (what getParam gives for a namespace) as YAML, for readMapperConfig.
YAML::Node yamlOf(const XmlRpc::XmlRpcValue& value);

class HimmMapper
{
public:
  /// @throws std::invalid_argument or pluginlib::PluginlibException on a bad configuration.
  HimmMapper(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

private:
  void onUpdateTimer(const ros::TimerEvent&);
  void onPublishTimer(const ros::TimerEvent&);
  void publish(bool force);
  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onSetScanning(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  bool onSave(locale_msgs::SaveLocaleMaps::Request& req, locale_msgs::SaveLocaleMaps::Response& res);
  bool onFeatures(locale_msgs::GetLocaleFeatures::Request& req, locale_msgs::GetLocaleFeatures::Response& res);
  /// dynamic_reconfigure: the staleness rules for every plugin; a range plugin's limits under ~<plugin>.
  void onTiming(MapperTimingConfig& config, uint32_t level);
  void onRangeLimits(size_t plugin, RangeLimitsConfig& config, uint32_t level);
  /// One /diagnostics status per plugin: its readings' rate and rejections since the last look.
  void diagnose(size_t plugin, diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, private_nh_;
  MapperParameters params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  pluginlib::ClassLoader<SensorPlugin> loader_;
  std::vector<pluginlib::UniquePtr<SensorPlugin>> plugins_;
  std::vector<ros::Publisher> grid_publishers_;
  ros::Publisher status_publisher_;
  ros::ServiceServer reset_service_, scanning_service_, save_service_, features_service_;
  ros::Timer update_timer_, publish_timer_;
  bool scanning_;
  diagnostic_updater::Updater diagnostics_;
  std::vector<std::pair<ros::Time, locale_msgs::SensorStatus>> last_diagnosed_;  ///< per plugin
  std::unique_ptr<dynamic_reconfigure::Server<MapperTimingConfig>> timing_server_;
  std::vector<std::unique_ptr<dynamic_reconfigure::Server<RangeLimitsConfig>>> range_servers_;
};

}  // namespace locale_mapping
