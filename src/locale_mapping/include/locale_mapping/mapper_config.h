#pragma once
/**
 * @file mapper_config.h
 * @brief The mapper's sensor configuration (config/rome_sensors.yaml), read in one place for the
 * himm_mapper node (its private parameters) and for bag_to_maps (the same file): the grid, the HIMM rules
 * and per plugin its topics and how its grid is built (locale_core::SensorGridSpec). Free of roscpp.
 */
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "locale_core/grid_builder.h"
#include "locale_vision/epi.h"

namespace locale_mapping
{
/// The plugin types of this package, by the name pluginlib loads them under.
constexpr char kSonarPlugin[] = "locale_mapping::SonarPlugin";
constexpr char kInfraredPlugin[] = "locale_mapping::InfraredPlugin";
constexpr char kBumperPlugin[] = "locale_mapping::BumperPlugin";
constexpr char kLaserPlugin[] = "locale_mapping::LaserPlugin";
constexpr char kVisionPlugin[] = "locale_mapping::VisionPlugin";

/// One entry of `plugins` with its parameters under `<name>/`.
struct PluginConfig
{
  std::string name, type;
  /// `<name>/topics`: required, not empty; renamed by `<name>/topic_pattern` when given (`{k}` the index,
  /// `{name}` the last part of the listed name: a robot's driver names its transducers its own way).
  std::vector<std::string> topics;
  /// How its readings build its grid: the model the type implies, the HIMM rules, and `range_limit`,
  /// `no_return_clear` (sonar, laser), `line_length`, `detection_increment`, `no_detection_decrement` (IR)
  /// or `contact_increment` (bumpers).
  locale_core::SensorGridSpec grid;
  int beam_step = 1;  ///< LaserPlugin: every beam_step-th beam
  // VisionPlugin
  std::vector<std::string> forward_topics;  ///< forward-looking cameras (forward-motion vision)
  std::string odom_topic = "odom";
  std::string base_frame = "base_link";
  bool debug_images = true;
  /// How images arrive: "raw" (`<topic>`, sensor_msgs/Image) or "compressed" (`<topic>/compressed`,
  /// sensor_msgs/CompressedImage, as image_transport's compressed plugin publishes and bags record it).
  std::string image_transport = "raw";
  locale_vision::LmvOptions lmv;
};

struct MapperConfig
{
  std::string locale_frame = "odom";
  locale_core::GridGeometry geometry;  ///< grid_width, grid_height, resolution, origin_x, origin_y
  locale_core::HimmUpdateRules rules;  ///< hit_increment, miss_decrement, growth_rate_operator
  double max_reading_age = 1.0;        ///< s
  double tf_wait = 0.5;                ///< s
  double update_rate = 20.0;           ///< Hz
  double publish_rate = 2.0;           ///< Hz
  std::string save_directory;          ///< empty: the node's default ($ROS_HOME/locale_maps)
  bool start_scanning = true;
  std::vector<PluginConfig> plugins;

  /// The plugin that reads `topic` (a name as in the configuration), or nullptr.
  const PluginConfig* pluginOf(const std::string& topic) const;
};

/**
 * @brief Reads and checks a configuration. A problem throws std::invalid_argument whose message is
 * `where` + the key (`infrared/line_length`, `plugins[1]`) + what is wrong with it.
 */
MapperConfig readMapperConfig(const YAML::Node& root, const std::string& where);

/// The configuration file at `path`. @throws std::invalid_argument naming the file and the key.
MapperConfig loadMapperConfig(const std::string& path);

}  // namespace locale_mapping
