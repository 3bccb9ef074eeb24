// bag_to_maps BAG OUT_DIR NAME [--locale-frame odom] [--beam-step N] [--base-frame base_link]
// [--odom-topic /odom] [--forward-topics T,...]: a bag replayed offline through the mapper plugins' own
// conversions and sensor models (laser scans beam by beam as LaserPlugin, sonar and IR Range messages as
// SonarPlugin and InfraredPlugin, camera images with their CameraInfo and the odometry's speed through
// motion vision as VisionPlugin), each reading placed with the bag's tf at its stamp, into one locale
// map set NAME. Without a master: the offline twin of
// `rosbag play --clock` into himm_mapper. A bag recorded without the odometry's tf (its nav_msgs/Odometry
// only) gets it from the Odometry messages: header.frame_id -> child_frame_id at each stamp.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/locale_map_io.h"
#include "locale_mapping/camera_stream.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/sensor_plugin.h"

namespace
{
struct Counts
{
  std::size_t used = 0, bad = 0, no_transform = 0;
};
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 4 || argc % 2)
  {
    std::cerr << "usage: bag_to_maps BAG OUT_DIR NAME [--locale-frame odom] [--beam-step N] [--base-frame base_link]\n"
                 "                   [--odom-topic /odom] [--forward-topics T,...]\n"
                 "  the grids (laser, sonar, infrared, vision: those the bag has readings for) in the locale\n"
                 "  frame, 100 x 100 cells of 0.2 m from (-10, -10), saved as map set NAME under OUT_DIR;\n"
                 "  vision: every image topic with a camera_info beside it, lateral-motion vision (forward-\n"
                 "  motion for --forward-topics), the speed from --odom-topic's nav_msgs/Odometry\n";
    return 2;
  }
  const std::string bag_path = argv[1], out_dir = argv[2], name = argv[3];
  std::string locale_frame = "odom", base_frame = "base_link", odom_topic = "/odom";
  std::set<std::string> forward_topics;
  int beam_step = 1;
  try
  {
    for (int i = 4; i + 1 < argc; i += 2)
    {
      const std::string option = argv[i], value = argv[i + 1];
      if (option == "--locale-frame")
        locale_frame = value;
      else if (option == "--beam-step")
        beam_step = std::atoi(value.c_str());
      else if (option == "--base-frame")
        base_frame = value;
      else if (option == "--odom-topic")
        odom_topic = value;
      else if (option == "--forward-topics")
      {
        std::istringstream topics(value);
        for (std::string t; std::getline(topics, t, ',');)
          forward_topics.insert(t);
      }
      else
        throw std::invalid_argument("unknown option " + option);
    }
    if (beam_step < 1)
      throw std::invalid_argument("--beam-step must be >= 1");
    locale_core::validateMapName(name, "map set name");

    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    // Pass 1: every transform of the bag, kept for its whole length.
    rosbag::View all(bag);
    tf2::BufferCore tf((all.getEndTime() - all.getBeginTime()) + ros::Duration(10.0));
    std::set<std::string> tf_children;  // frames the bag's tf places: its Odometry messages do not
    for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{ "/tf", "/tf_static" })))
      if (const auto msg = m.instantiate<tf2_msgs::TFMessage>())
        for (const auto& t : msg->transforms)
        {
          tf.setTransform(t, "bag", m.getTopic() == "/tf_static");
          tf_children.insert(t.child_frame_id);
        }
    std::map<std::string, std::size_t> odometry_used;  // topic -> messages taken as transforms
    std::size_t odometry_skipped = 0;
    std::set<std::string> camera_namespaces;  // <ns>/ of every CameraInfo topic
    for (const rosbag::MessageInstance& m : all)
      if (m.getDataType() == "sensor_msgs/CameraInfo")
        camera_namespaces.insert(locale_mapping::cameraNamespace(m.getTopic()));
      else if (const auto odom = m.instantiate<nav_msgs::Odometry>())
      {
        if (odom->header.frame_id.empty() || odom->child_frame_id.empty())
        {
          ++odometry_skipped;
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
        if (tf.setTransform(t, "odometry"))  // refuses (and logs) a NaN or zero quaternion
          ++odometry_used[m.getTopic()];
        else
          ++odometry_skipped;
      }

    // Pass 2: the readings, in the order they were recorded.
    const locale_core::HimmUpdateRules rules;
    const locale_core::SonarModel sonar_model(rules);
    const locale_core::InfraredModel infrared_model{ locale_core::InfraredModelOptions() };
    std::map<std::string, locale_core::HimmGrid> grids;
    std::map<std::string, Counts> counts;
    std::size_t bad_scans = 0;
    const auto place = [&](const locale_mapping::PendingReading& r, const std::string& sensor) {
      Counts& c = counts[sensor];
      if (!locale_mapping::insertable(r.range_class))
      {
        ++c.bad;
        return;
      }
      locale_core::Pose2D pose;
      try
      {
        const auto t = tf.lookupTransform(locale_frame, r.header.frame_id, r.header.stamp).transform;
        // A camera's point lies in its optical frame: z along the optical axis.
        pose = r.optical_frame ? locale_mapping::toOpticalPose2D(t) : locale_mapping::toPose2D(t);
      }
      catch (const tf2::TransformException&)
      {
        ++c.no_transform;
        return;
      }
      locale_core::HimmGrid& grid = grids.try_emplace(sensor, locale_core::GridGeometry()).first->second;
      if (sensor == "infrared")  // the IR plugin's default line: to each reading's max range
        infrared_model.insert(locale_mapping::proximityReading(r, pose, r.max_range), &grid);
      else
        sonar_model.insert(locale_mapping::rayReading(r, pose), &grid);
      ++c.used;
    };
    // Vision: per image topic its camera (the CameraInfo beside it: <ns>/camera_info) and its optical
    // axis in the base frame; the robot's speed and heading from the latest odometry, as the plugin.
    struct Camera
    {
      std::unique_ptr<locale_mapping::CameraStream> stream;
      std::optional<double> axis_yaw;
    };
    std::map<std::string, Camera> cameras;  // by image topic
    std::map<std::string, sensor_msgs::CameraInfo::ConstPtr> infos;  // by namespace
    std::optional<locale_mapping::OdometryMotion> odometry;
    std::size_t images_refused = 0;
    for (const rosbag::MessageInstance& m : all)
    {
      if (const auto info = m.instantiate<sensor_msgs::CameraInfo>())
      {
        infos[locale_mapping::cameraNamespace(m.getTopic())] = info;
        continue;
      }
      if (m.getTopic() == odom_topic)
        if (const auto odom = m.instantiate<nav_msgs::Odometry>())
        {
          odometry = locale_mapping::motionOf(*odom);
          continue;
        }
      if (const auto image = m.instantiate<sensor_msgs::Image>())
      {
        if (!camera_namespaces.count(locale_mapping::cameraNamespace(m.getTopic())))
          continue;  // no camera_info beside it in the whole bag: not a camera the vision plugin reads
        const auto info = infos.find(locale_mapping::cameraNamespace(m.getTopic()));
        if (info == infos.end())
        {
          if (++images_refused <= 5)
            std::cerr << "  skipped an image on " << m.getTopic() << ": no camera_info yet\n";
          continue;
        }
        Camera& camera = cameras[m.getTopic()];
        if (!camera.stream)
          camera.stream = std::make_unique<locale_mapping::CameraStream>(forward_topics.count(m.getTopic()) > 0,
                                                                         locale_vision::LmvOptions());
        std::string problem = camera.stream->setInfo(*info->second);
        if (!problem.empty())
          problem = "its camera_info " + problem;
        if (problem.empty() && !odometry)
          problem = "no odometry on " + odom_topic + " yet";
        if (problem.empty() && !camera.axis_yaw)
          try
          {
            camera.axis_yaw = locale_mapping::toOpticalPose2D(
                tf.lookupTransform(base_frame, image->header.frame_id, ros::Time(0)).transform).theta;
          }
          catch (const tf2::TransformException&)
          {
            problem = "no transform " + base_frame + " -> " + image->header.frame_id;
          }
        std::vector<locale_mapping::PendingReading> readings;
        if (problem.empty())
          readings = camera.stream->addImage(*image, *camera.axis_yaw, odometry->speed, odometry->heading, &problem);
        if (!problem.empty() && ++images_refused <= 5)
          std::cerr << "  skipped an image on " << m.getTopic() << ": " << problem << "\n";
        for (const auto& r : readings)
          place(r, "vision");
        continue;
      }
      if (const auto scan = m.instantiate<sensor_msgs::LaserScan>())
      {
        std::string problem;
        const auto beams = locale_mapping::scanReadings(*scan, beam_step, &problem);
        if (!problem.empty() && ++bad_scans <= 5)
          std::cerr << "  skipped a " << problem << "\n";
        for (const auto& r : beams)
          place(r, "laser");
      }
      else if (const auto range = m.instantiate<sensor_msgs::Range>())
        place(locale_mapping::rangeReading(*range),
              range->radiation_type == sensor_msgs::Range::INFRARED ? "infrared" : "sonar");
    }
    std::cout << bag_path << ": " << all.size() << " messages over " << (all.getEndTime() - all.getBeginTime()).toSec()
              << " s; " << bad_scans << " scans without finite angles skipped\n";
    if (images_refused > 0)
      std::cerr << "  " << images_refused << " images skipped\n";
    for (const auto& [topic, n] : odometry_used)
      std::cout << "  " << topic << ": " << n << " nav_msgs/Odometry messages as transforms (the bag's tf lacks "
                << "their child frame)\n";
    if (odometry_skipped > 0)
      std::cerr << "  skipped " << odometry_skipped << " nav_msgs/Odometry messages without frame_id or "
                << "child_frame_id, or with an invalid pose\n";
    std::vector<locale_core::SensorGrid> out;
    for (const auto& [sensor, c] : counts)
    {
      std::cout << "  " << sensor << ": " << c.used << " readings used, " << c.bad << " bad (NaN, negative, out of "
                << "limits), " << c.no_transform << " without a transform to '" << locale_frame << "'\n";
      if (grids.count(sensor))
        out.push_back({ sensor, grids.at(sensor) });
    }
    if (out.empty())
      throw std::runtime_error("no reading could be placed: nothing written");
    for (const std::string& path : locale_core::saveLocaleMaps(out_dir, name, out))
      std::cout << "wrote " << path << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "bag_to_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
