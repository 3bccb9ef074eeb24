// Lateral-motion vision: side-looking cameras (sensor_msgs/Image + CameraInfo) and odometry into one
// vision HIMM grid. The EPI work is locale_vision's, per camera in CameraStream (bag_to_maps runs it
// offline); this plugin subscribes (image_transport), looks up tf and publishes the debug images.
#include <image_transport/exception.h>
#include <image_transport/image_transport.h>
#include <pluginlib/class_list_macros.hpp>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <optional>
#include <stdexcept>

#include "locale_mapping/camera_stream.h"
#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/sensor_plugin.h"

namespace locale_mapping
{
class VisionPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    options_ = config().lmv;
    image_transport_ = std::make_unique<image_transport::ImageTransport>(nh_);
    base_frame_ = config().base_frame;
    debug_images_ = config().debug_images;
    odom_sub_ = nh_.subscribe(config().odom_topic, 200, &VisionPlugin::onOdometry, this);
    // Side-looking cameras use lateral-motion vision; forward-looking ones, if listed, forward-motion
    // vision (off by default: measured less accurate, see the README).
    std::vector<std::pair<std::string, bool>> topics;
    for (const std::string& t : config().topics)
      topics.emplace_back(t, false);
    for (const std::string& t : config().forward_topics)
      topics.emplace_back(t, true);
    for (const auto& [topic, is_forward] : topics)
    {
      auto camera = std::make_shared<Camera>(is_forward, options_);
      camera->topic = topic;
      const std::string ns = cameraNamespace(topic);
      camera->info_topic = ns + "camera_info";
      const std::string label = ns.empty() ? std::to_string(cameras_.size()) : ns.substr(0, ns.size() - 1);
      const std::string short_name = label.substr(label.find_last_of('/') + 1);
      camera->info_sub = nh_.subscribe<sensor_msgs::CameraInfo>(
          camera->info_topic, 1, [this, camera](const sensor_msgs::CameraInfo::ConstPtr& m) { onInfo(*camera, m); });
      subscribeImages(camera);
      if (debug_images_)
      {
        camera->epi_pub = private_nh_.advertise<sensor_msgs::Image>(short_name + "/epi", 1);
        camera->traces_pub = private_nh_.advertise<sensor_msgs::Image>(short_name + "/traces", 1);
      }
      cameras_.push_back(camera);
    }
    ROS_INFO("[%s] lateral-motion vision on %zu cameras, forward-motion vision on %zu, odometry from %s",
             name().c_str(), config().topics.size(), config().forward_topics.size(),
             nh_.resolveName(config().odom_topic).c_str());
  }

private:
  struct Camera
  {
    Camera(bool forward, const locale_vision::LmvOptions& options) : stream(forward, options) {}
    std::string topic, info_topic;
    image_transport::Subscriber image_sub;
    ros::Subscriber compressed_sub, info_sub;
    ros::Publisher epi_pub, traces_pub;
    CameraStream stream;
  };

  /// Through image_transport with the configured transport. Where its plugin for "compressed" is not
  /// installed (Debian ships none), the compressed topic is subscribed to directly and decoded by cv_bridge.
  void subscribeImages(const std::shared_ptr<Camera>& camera)
  {
    // Deep queues: faster than real time the frames come in bursts, and a dropped frame breaks the EPI.
    const uint32_t queue = 50;
    const std::string& transport = config().image_transport;
    const auto on_image = [this, camera](const sensor_msgs::ImageConstPtr& m) { onImage(*camera, m); };
    try
    {
      camera->image_sub = image_transport_->subscribe(camera->topic, queue, on_image, ros::VoidPtr(),
                                                     image_transport::TransportHints(transport));
      return;
    }
    catch (const image_transport::TransportLoadException& e)
    {
      if (transport != "compressed")
        throw std::invalid_argument("image_transport cannot load transport '" + transport + "': " + e.what());
    }
    const std::string topic = transportTopic(nh_.resolveName(camera->topic), transport);
    ROS_INFO("[%s] no image_transport plugin for 'compressed': %s decoded with cv_bridge", name().c_str(),
             topic.c_str());
    camera->compressed_sub = nh_.subscribe<sensor_msgs::CompressedImage>(
        topic, queue, [this, camera, topic](const sensor_msgs::CompressedImage::ConstPtr& m) {
          auto image = boost::make_shared<sensor_msgs::Image>();
          std::string problem;
          if (!decompress(*m, image.get(), &problem))
            return rejectBadInput(topic + ": " + problem);
          onImage(*camera, image);
        });
  }

  void onClockJump() override
  {
    for (const auto& camera : cameras_)
      camera->stream.restart();
    odometry_.reset();  // the speed of before the jump
  }

  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg)
  {
    odometry_ = motionOf(*msg);
  }

  void onInfo(Camera& camera, const sensor_msgs::CameraInfo::ConstPtr& info)
  {
    const std::string problem = camera.stream.setInfo(*info);
    if (!problem.empty())
      rejectBadInput("camera_info on " + camera.info_topic + " " + problem);
  }

  void onImage(Camera& camera, const sensor_msgs::Image::ConstPtr& image)
  {
    if (!camera.stream.model())
      return rejectBadInput("no camera_info on " + camera.info_topic + " yet for " + camera.topic);
    const std::string bad = camera.stream.check(*image);
    if (!bad.empty())
      return rejectBadInput(camera.topic + ": " + bad);
    if (!odometry_)
      return rejectBadInput("no odometry yet: LMV needs the robot's speed");
    if (!admit(image->header, 1))
      return;
    std::string problem = camera.stream.lookUpAxis(*context_.tf, base_frame_, image->header.frame_id);
    if (!problem.empty())
    {
      ROS_WARN_THROTTLE(5.0, "[%s] %s", name().c_str(), problem.c_str());
      return;
    }
    const auto readings = camera.stream.addImage(*image, *odometry_, &problem);
    if (!problem.empty())
      return rejectBadInput(camera.topic + ": " + problem);
    for (const auto& r : readings)
      enqueue(r);
    if (debug_images_)
      publishDebug(camera, image->header);
  }

  /// The EPI as it is built (mono8) and the last window's traces: used ones green, abandoned red.
  void publishDebug(Camera& camera, const std_msgs::Header& header)
  {
    const auto& rows = camera.stream.rows();
    const int w = camera.stream.model()->width, h = options_.window_rows;
    if (camera.epi_pub.getNumSubscribers() > 0)
    {
      sensor_msgs::Image epi;
      epi.header = header;
      epi.width = w;
      epi.height = h;
      epi.encoding = "mono8";
      epi.step = w;
      epi.data.assign(static_cast<size_t>(w) * h, 0);
      for (size_t k = 0; k < rows.size() && static_cast<int>(k) < h; ++k)
        for (int u = 0; u < w; ++u)
          epi.data[k * w + u] = static_cast<uint8_t>(std::min(255.0f, std::max(0.0f, rows[k][u])));
      camera.epi_pub.publish(epi);
    }
    if (camera.traces_pub.getNumSubscribers() > 0)
    {
      sensor_msgs::Image traces;
      traces.header = header;
      traces.width = w;
      traces.height = h;
      traces.encoding = "rgb8";
      traces.step = 3 * w;
      traces.data.assign(static_cast<size_t>(3) * w * h, 0);
      for (const auto& t : camera.stream.traces())
        for (size_t i = 0; i < t.rows.size(); ++i)
        {
          const int u = static_cast<int>(t.columns[i]), v = t.rows[i];
          if (u < 0 || u >= w || v >= h)
            continue;
          uint8_t* p = &traces.data[(static_cast<size_t>(v) * w + u) * 3];
          p[0] = t.used ? 0 : 255;
          p[1] = t.used ? 255 : 0;
        }
      camera.traces_pub.publish(traces);
    }
  }

  locale_vision::LmvOptions options_;
  std::string base_frame_;
  bool debug_images_ = true;
  ros::Subscriber odom_sub_;
  std::unique_ptr<image_transport::ImageTransport> image_transport_;
  std::vector<std::shared_ptr<Camera>> cameras_;
  std::optional<OdometryMotion> odometry_;  // the latest
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::VisionPlugin, locale_mapping::SensorPlugin)
