// bag_to_maps BAG OUT_DIR NAME [--config MAPPER.yaml] [--namespace /]: a bag replayed offline, without a
// master, as himm_mapper would map it live with the same configuration file: each plugin's topics converted
// by the plugins' own conversions (laser scans beam by beam, sonar and IR ranges, bumper states, camera
// images, raw or compressed as the configuration's image_transport says, with their CameraInfo and the
// odometry's speed through motion vision), each reading placed with
// the bag's tf at its stamp and inserted through the core grid builder, into one locale map set NAME.
// A bag recorded without the odometry's tf (its nav_msgs/Odometry only) gets it from the Odometry
// messages: header.frame_id -> child_frame_id at each stamp.
#include <nav_msgs/Odometry.h>
#include <ros/package.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <locale_msgs/BumperState.h>

#include "locale_core/command_line.h"
#include "locale_core/grid_builder.h"
#include "locale_core/locale_map_io.h"
#include "locale_mapping/camera_stream.h"
#include "locale_mapping/mapper_config.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/sensor_plugin.h"
#include "locale_import/visits.h"

namespace
{
const char* kUsage =
    "usage: bag_to_maps BAG OUT_DIR (NAME | --locales LOCALES.yaml [--min-visit S] [--base-frame F])\n"
    "                   [--config MAPPER.yaml] [--namespace /]\n"
    "  the bag's readings mapped as himm_mapper maps them with the configuration MAPPER.yaml (default: the\n"
    "  package's config/rome_sensors.yaml): each plugin's topics, relative names resolved in --namespace,\n"
    "  placed with the bag's tf in the configuration's locale_frame\n"
    "  NAME       the grids that took a reading saved as map set NAME under OUT_DIR\n"
    "  --locales  a dataset instead: every stay of at least --min-visit s (default 20) of the robot\n"
    "             (--base-frame, default base_link) inside a locale of LOCALES.yaml (log_to_maps's\n"
    "             format, frames and polygons in locale_frame), mapped in that locale's frame;\n"
    "             OUT_DIR/index.csv lists them\n";

struct Counts
{
  std::size_t used = 0, bad = 0, no_transform = 0, refused = 0;
};

/// A configured topic name as the bag records it.
std::string resolved(const std::string& ns, const std::string& topic)
{
  if (!topic.empty() && topic[0] == '/')
    return topic;
  return (ns.empty() || ns.back() != '/' ? ns + "/" : ns) + topic;
}

/// Every transform of the bag, kept for its whole length, and its Odometry messages as transforms of a
/// child frame the bag's tf never places.
void readTransforms(rosbag::Bag& bag, tf2::BufferCore* tf)
{
  std::set<std::string> tf_children;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{ "/tf", "/tf_static" })))
    if (const auto msg = m.instantiate<tf2_msgs::TFMessage>())
      for (const auto& t : msg->transforms)
      {
        tf->setTransform(t, "bag", m.getTopic() == "/tf_static");
        tf_children.insert(t.child_frame_id);
      }
  std::map<std::string, std::size_t> used;  // topic -> messages taken as transforms
  std::size_t skipped = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag))
    if (const auto odom = m.instantiate<nav_msgs::Odometry>())
    {
      if (odom->header.frame_id.empty() || odom->child_frame_id.empty())
      {
        ++skipped;
        continue;
      }
      if (tf_children.count(odom->child_frame_id))
        continue;
      geometry_msgs::TransformStamped t;
      t.header = odom->header;
      t.child_frame_id = odom->child_frame_id;
      t.transform.translation.x = odom->pose.pose.position.x;
      t.transform.translation.y = odom->pose.pose.position.y;
      t.transform.translation.z = odom->pose.pose.position.z;
      t.transform.rotation = odom->pose.pose.orientation;
      if (tf->setTransform(t, "odometry"))  // refuses (and logs) a NaN or zero quaternion
        ++used[m.getTopic()];
      else
        ++skipped;
    }
  for (const auto& [topic, n] : used)
    std::cout << "  " << topic << ": " << n << " nav_msgs/Odometry messages as transforms (the bag's tf lacks "
              << "their child frame)\n";
  if (skipped > 0)
    std::cerr << "  skipped " << skipped << " nav_msgs/Odometry messages without frame_id or child_frame_id, or "
              << "with an invalid pose\n";
}

/// One vision plugin's cameras, as the plugin runs them: per image topic its CameraStream and optical axis.
class Cameras
{
public:
  Cameras(const locale_mapping::PluginConfig& config, const std::string& ns) : config_(config)
  {
    for (const std::string& t : config.forward_topics)
      forward_.insert(resolved(ns, t));
    odom_topic_ = resolved(ns, config.odom_topic);
  }

  const std::string& odomTopic() const { return odom_topic_; }
  void setOdometry(const nav_msgs::Odometry& odom) { odometry_ = locale_mapping::motionOf(odom); }
  void setInfo(const std::string& image_topic, const sensor_msgs::CameraInfo::ConstPtr& info)
  {
    infos_[locale_mapping::cameraNamespace(image_topic)] = info;
  }

  /// The readings the image gives; "" or why it was refused in `problem`.
  std::vector<locale_mapping::PendingReading> add(const std::string& topic, const sensor_msgs::Image& image,
                                                  const tf2::BufferCore& tf, std::string* problem)
  {
    const auto info = infos_.find(locale_mapping::cameraNamespace(topic));
    if (info == infos_.end())
    {
      *problem = "no camera_info yet";
      return {};
    }
    auto& camera = cameras_[topic];
    if (!camera)
      camera = std::make_unique<locale_mapping::CameraStream>(forward_.count(topic) > 0, config_.lmv);
    *problem = camera->setInfo(*info->second);
    if (!problem->empty())
      *problem = "its camera_info " + *problem;
    else if (!odometry_)
      *problem = "no odometry on " + odom_topic_ + " yet";
    else
      *problem = camera->lookUpAxis(tf, config_.base_frame, image.header.frame_id);
    if (!problem->empty())
      return {};
    return camera->addImage(image, *odometry_, problem);
  }

private:
  const locale_mapping::PluginConfig& config_;
  std::set<std::string> forward_;
  std::string odom_topic_;
  std::map<std::string, std::unique_ptr<locale_mapping::CameraStream>> cameras_;  // by image topic
  std::map<std::string, sensor_msgs::CameraInfo::ConstPtr> infos_;         // by namespace
  std::optional<locale_mapping::OdometryMotion> odometry_;                 // the latest
};

/// The bag's readings through the configuration's plugins, as the mapper would take them live.
class Replay
{
public:
  Replay(rosbag::Bag& bag, const locale_mapping::MapperConfig& config, const std::string& ns, tf2::BufferCore& tf)
    : bag_(bag), config_(config), ns_(ns), tf_(tf)
  {
    for (std::size_t k = 0; k < config.plugins.size(); ++k)
    {
      const locale_mapping::PluginConfig& p = config.plugins[k];
      specs_.push_back(p.grid);
      std::vector<std::string> topics = p.topics;
      topics.insert(topics.end(), p.forward_topics.begin(), p.forward_topics.end());
      for (const std::string& t : topics)
      {
        const bool camera = p.type == locale_mapping::kVisionPlugin;
        const std::string recorded =
            camera ? locale_mapping::transportTopic(resolved(ns, t), p.image_transport) : resolved(ns, t);
        plugin_of_[recorded] = static_cast<int>(k);
        image_topic_of_[recorded] = resolved(ns, t);
      }
      if (p.type != locale_mapping::kVisionPlugin && p.type != locale_mapping::kSonarPlugin &&
          p.type != locale_mapping::kInfraredPlugin && p.type != locale_mapping::kLaserPlugin &&
          p.type != locale_mapping::kBumperPlugin)
        std::cerr << "  plugin '" << p.name << "' of type " << p.type << " is not one bag_to_maps replays: left out\n";
    }
  }

  /**
   * @brief The grids that took a reading, of the messages stamped within [start, end] (the whole bag without
   * them), each reading placed in the configuration's locale_frame, or, given `frame` (a pose of that frame),
   * in `frame`; printed per plugin: readings used and why others were not.
   */
  std::vector<locale_core::SensorGrid> grids(const std::optional<ros::Time>& start, const std::optional<ros::Time>& end,
                                             const std::optional<locale_core::Pose2D>& frame,
                                             const locale_core::GridGeometry& geometry)
  {
    std::vector<std::unique_ptr<Cameras>> cameras(config_.plugins.size());  // fresh motion vision per replay
    std::map<std::string, int> vision_odometry;                             // odometry topic -> vision plugin
    for (std::size_t k = 0; k < config_.plugins.size(); ++k)
      if (config_.plugins[k].type == locale_mapping::kVisionPlugin)
      {
        cameras[k] = std::make_unique<Cameras>(config_.plugins[k], ns_);
        vision_odometry[cameras[k]->odomTopic()] = static_cast<int>(k);
      }
    locale_core::LocaleGridBuilder builder(specs_, geometry);
    std::vector<Counts> counts(config_.plugins.size());
    const auto place = [&](const locale_mapping::PendingReading& r, int k) {
      Counts& c = counts[k];
      if (!locale_core::isUsable(r.reading.range_class))
      {
        ++c.bad;
        return;
      }
      locale_core::Pose2D pose;
      try
      {
        pose = locale_mapping::sensorPose(tf_, config_.locale_frame, r);
      }
      catch (const tf2::TransformException&)
      {
        ++c.no_transform;
        return;
      }
      if (frame)
        pose = frame->relative(pose);
      if (builder.insert(k, pose, r.reading) == locale_core::InsertOutcome::kInserted)
        ++c.used;
      else
        ++c.refused;
    };
    std::size_t bad_scans = 0, images_refused = 0;
    rosbag::View view;
    if (start && end)
      view.addQuery(bag_, *start, *end);
    else
      view.addQuery(bag_);
    for (const rosbag::MessageInstance& m : view)  // in the order they were recorded
    {
      const std::string& topic = m.getTopic();
      if (m.getDataType() == "sensor_msgs/CameraInfo")
      {
        for (auto& c : cameras)
          if (c)
            c->setInfo(topic, m.instantiate<sensor_msgs::CameraInfo>());
        continue;
      }
      if (const auto odom = vision_odometry.find(topic); odom != vision_odometry.end())
        if (const auto msg = m.instantiate<nav_msgs::Odometry>())
          cameras[odom->second]->setOdometry(*msg);
      const auto plugin = plugin_of_.find(topic);
      if (plugin == plugin_of_.end())
        continue;
      const int k = plugin->second;
      const locale_mapping::PluginConfig& p = config_.plugins[k];
      if (p.type == locale_mapping::kLaserPlugin)
      {
        if (const auto scan = m.instantiate<sensor_msgs::LaserScan>())
        {
          std::string problem;
          const auto beams = locale_mapping::scanReadings(*scan, p.beam_step, &problem);
          if (!problem.empty() && ++bad_scans <= 5)
            std::cerr << "  skipped a " << problem << "\n";
          for (const auto& r : beams)
            place(r, k);
        }
      }
      else if (p.type == locale_mapping::kSonarPlugin || p.type == locale_mapping::kInfraredPlugin)
      {
        if (const auto range = m.instantiate<sensor_msgs::Range>())
          place(locale_mapping::rangeReading(*range), k);
      }
      else if (p.type == locale_mapping::kBumperPlugin)
      {
        if (const auto bumper = m.instantiate<locale_msgs::BumperState>())
        {
          locale_mapping::PendingReading r;
          r.header = bumper->header;
          r.reading = locale_core::contactReading(bumper->contact);
          place(r, k);
        }
      }
      else if (p.type == locale_mapping::kVisionPlugin)
      {
        sensor_msgs::Image::ConstPtr image = m.instantiate<sensor_msgs::Image>();
        std::string problem;
        if (const auto compressed = m.instantiate<sensor_msgs::CompressedImage>())
        {
          auto decoded = boost::make_shared<sensor_msgs::Image>();
          if (locale_mapping::decompress(*compressed, decoded.get(), &problem))
            image = decoded;
        }
        std::vector<locale_mapping::PendingReading> readings;
        if (image)
          readings = cameras[k]->add(image_topic_of_.at(topic), *image, tf_, &problem);
        else if (problem.empty())
          problem = "a " + m.getDataType() + ", not an image of transport '" + p.image_transport + "'";
        if (!problem.empty() && ++images_refused <= 5)
          std::cerr << "  skipped an image on " << topic << ": " << problem << "\n";
        for (const auto& r : readings)
          place(r, k);
      }
    }
    if (bad_scans > 0)
      std::cout << "  " << bad_scans << " scans without finite angles skipped\n";
    if (images_refused > 0)
      std::cerr << "  " << images_refused << " images skipped\n";
    for (std::size_t k = 0; k < config_.plugins.size(); ++k)
    {
      const Counts& c = counts[k];
      if (c.used + c.bad + c.no_transform + c.refused == 0)
        continue;
      std::cout << "  " << config_.plugins[k].name << ": " << c.used << " readings used, " << c.bad
                << " bad (NaN, negative, out of limits), " << c.no_transform << " without a transform to '"
                << config_.locale_frame << "'";
      if (c.refused > 0)
        std::cout << ", " << c.refused << " refused (a pose or range not finite)";
      std::cout << "\n";
    }
    return builder.grids(/*only_used=*/true);
  }

  /// The robot's path: base_frame in the configuration's locale_frame, every `step` s of the bag.
  locale_import::Trajectory trajectory(const std::string& base_frame, double step)
  {
    rosbag::View all(bag_);
    locale_import::Trajectory out;
    for (ros::Time t = all.getBeginTime(); t <= all.getEndTime(); t += ros::Duration(step))
    {
      try
      {
        const auto transform = tf_.lookupTransform(config_.locale_frame, base_frame, t).transform;
        out.emplace_back(t.toSec(), locale_mapping::toPose2D(transform));
      }
      catch (const tf2::TransformException&)
      {
      }
    }
    return out;
  }

private:
  rosbag::Bag& bag_;
  const locale_mapping::MapperConfig& config_;
  std::string ns_;
  tf2::BufferCore& tf_;
  std::vector<locale_core::SensorGridSpec> specs_;
  std::map<std::string, int> plugin_of_;                 // resolved topic as recorded -> plugin index
  std::map<std::string, std::string> image_topic_of_;    // e.g. <ns>/image_raw/compressed -> <ns>/image_raw
};
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc < 4)
  {
    std::cerr << kUsage;
    return 2;
  }
  const std::string bag_path = argv[1], out_dir = argv[2];
  std::string config_path = ros::package::getPath("locale_mapping") + "/config/rome_sensors.yaml", ns = "/";
  std::string name, locales_path, base_frame = "base_link";
  double min_visit = 20.0;
  try
  {
    const locale_core::NameAndOptions line = locale_core::nameAndOptions(argc, argv, 3);
    name = line.name;
    for (const auto& [option, value] : line.options)
    {
      if (option == "--config")
        config_path = value;
      else if (option == "--namespace")
        ns = value;
      else if (option == "--locales")
        locales_path = value;
      else if (option == "--base-frame")
        base_frame = value;
      else if (option == "--min-visit")
        min_visit = locale_core::optionNumber(option, value);
      else
        throw std::invalid_argument("unknown option " + option + "\n" + kUsage);
    }
    if (name.empty() == locales_path.empty())
      throw std::invalid_argument(std::string("give a map set NAME or --locales, not ") +
                                  (name.empty() ? "neither" : "both") + "\n" + kUsage);
    if (!(min_visit > 0.0))
      throw std::invalid_argument("--min-visit must be > 0 s");
    if (!name.empty())
      locale_core::validateMapName(name, "map set name");
    const locale_mapping::MapperConfig config = locale_mapping::loadMapperConfig(config_path);
    const std::vector<locale_import::LocaleRegion> regions =
        locales_path.empty() ? std::vector<locale_import::LocaleRegion>() : locale_import::loadLocaleRegions(locales_path);

    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View all(bag);
    tf2::BufferCore tf((all.getEndTime() - all.getBeginTime()) + ros::Duration(10.0));
    readTransforms(bag, &tf);
    std::cout << bag_path << ": " << all.size() << " messages over " << (all.getEndTime() - all.getBeginTime()).toSec()
              << " s\n";
    Replay replay(bag, config, ns, tf);

    if (!name.empty())
    {
      const std::vector<locale_core::SensorGrid> out = replay.grids(std::nullopt, std::nullopt, std::nullopt,
                                                                    config.geometry);
      if (out.empty())
        throw std::runtime_error("no reading could be placed: nothing written");
      for (const std::string& path : locale_core::saveLocaleMaps(out_dir, name, out))
        std::cout << "wrote " << path << "\n";
      return 0;
    }
    // A dataset: the robot's path through the locales (base_frame in locale_frame), each visit replayed
    // in its locale's frame.
    const locale_import::Trajectory path = replay.trajectory(base_frame, 0.1);
    if (path.empty())
      throw std::runtime_error("no transform " + config.locale_frame + " -> " + base_frame +
                               " in the bag: the robot's path is not known (--base-frame?)");
    std::vector<std::string> sensors;
    for (const auto& p : config.plugins)
      sensors.push_back(p.name);
    locale_import::writeVisitDataset(path, regions, min_visit, out_dir, sensors,
                                     [&replay](double start, double end, const locale_core::Pose2D& frame,
                                               const locale_core::GridGeometry& geometry) {
                                       return replay.grids(ros::Time(start), ros::Time(end), frame, geometry);
                                     });
  }
  catch (const std::exception& e)
  {
    std::cerr << "bag_to_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
