// Lateral-motion vision: side-looking cameras (sensor_msgs/Image + CameraInfo) and odometry into one
// vision HIMM grid. The EPI work is locale_vision's; this plugin converts messages and looks up tf.
#include <pluginlib/class_list_macros.hpp>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2/exceptions.h>

#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <stdexcept>

#include "locale_mapping/msg_conversion.h"
#include "locale_mapping/sensor_plugin.h"
#include "locale_vision/epi.h"

namespace locale_mapping
{
class VisionPlugin : public SensorPlugin
{
protected:
  void onInitialize() override
  {
    locale_vision::LmvOptions& o = options_;
    private_nh_.param("scanline_rows", o.scanline_rows, o.scanline_rows);
    double threshold = o.edge_threshold;
    private_nh_.param("edge_threshold", threshold, threshold);
    o.edge_threshold = static_cast<float>(threshold);
    private_nh_.param("window_rows", o.window_rows, o.window_rows);
    private_nh_.param("min_trace_rows", o.min_trace_rows, o.min_trace_rows);
    private_nh_.param("link_radius", o.link_radius, o.link_radius);
    private_nh_.param("max_fit_rms", o.max_fit_rms, o.max_fit_rms);
    private_nh_.param("min_speed", o.min_speed, o.min_speed);
    private_nh_.param("max_turn_rate", o.max_turn_rate, o.max_turn_rate);
    private_nh_.param("max_speed_change", o.max_speed_change, o.max_speed_change);
    private_nh_.param("min_depth", o.min_depth, o.min_depth);
    private_nh_.param("max_depth", o.max_depth, o.max_depth);
    try
    {
      o.validate();
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("parameters under " + private_nh_.resolveName("") + ": " + e.what());
    }
    private_nh_.param<std::string>("base_frame", base_frame_, "base_link");
    private_nh_.param("debug_images", debug_images_, true);
    std::string odom_topic;
    private_nh_.param<std::string>("odom_topic", odom_topic, "odom");
    model_ = locale_core::SonarModel(context_.rules);  // HIMM along the line of sight
    odom_sub_ = nh_.subscribe(odom_topic, 200, &VisionPlugin::onOdometry, this);
    // Side-looking cameras use lateral-motion vision; forward-looking ones, if listed, forward-motion
    // vision (off by default: measured less accurate, see the README).
    std::vector<std::string> forward;
    private_nh_.param("forward_topics", forward, forward);
    std::vector<std::pair<std::string, bool>> topics;
    for (const std::string& t : topicsParameter())
      topics.emplace_back(t, false);
    for (const std::string& t : forward)
      topics.emplace_back(t, true);
    for (const auto& [topic, is_forward] : topics)
    {
      auto camera = std::make_shared<Camera>();
      camera->topic = topic;
      camera->forward = is_forward;
      // image_transport's layout: <ns>/image_raw beside <ns>/camera_info.
      const std::string ns = topic.substr(0, topic.find_last_of('/') + 1);
      camera->info_topic = ns + "camera_info";
      const std::string label = ns.empty() ? std::to_string(cameras_.size()) : ns.substr(0, ns.size() - 1);
      const std::string short_name = label.substr(label.find_last_of('/') + 1);
      camera->info_sub = nh_.subscribe<sensor_msgs::CameraInfo>(
          camera->info_topic, 1, [this, camera](const sensor_msgs::CameraInfo::ConstPtr& m) { onInfo(*camera, m); });
      // Deep queues: faster than real time the frames come in bursts, and a dropped frame breaks the EPI.
      camera->image_sub = nh_.subscribe<sensor_msgs::Image>(
          topic, 50, [this, camera](const sensor_msgs::Image::ConstPtr& m) { onImage(*camera, m); });
      if (debug_images_)
      {
        camera->epi_pub = private_nh_.advertise<sensor_msgs::Image>(short_name + "/epi", 1);
        camera->traces_pub = private_nh_.advertise<sensor_msgs::Image>(short_name + "/traces", 1);
      }
      cameras_.push_back(camera);
    }
    ROS_INFO("[%s] lateral-motion vision on %zu cameras, forward-motion vision on %zu, odometry from %s",
             name().c_str(), cameras_.size() - forward.size(), forward.size(), nh_.resolveName(odom_topic).c_str());
  }

  void insert(const PendingReading& r, const locale_core::Pose2D& camera, locale_core::HimmGrid* grid) override
  {
    model_.insert(locale_core::RangeReading{ { camera.x, camera.y, camera.theta + r.bearing }, r.range,
                                             std::numeric_limits<double>::infinity() },
                  grid);
  }

private:
  struct Camera
  {
    std::string topic, info_topic;
    ros::Subscriber image_sub, info_sub;
    ros::Publisher epi_pub, traces_pub;
    bool forward = false;
    std::unique_ptr<locale_vision::LateralMotionEpi> epi;     // side-looking
    std::unique_ptr<locale_vision::ForwardMotionEpi> fmv;     // forward-looking
    const locale_vision::CameraModel* model() const { return epi ? &epi->camera() : fmv ? &fmv->camera() : nullptr; }
    const std::vector<std::vector<float>>& rows() const { return epi ? epi->rows() : fmv->rows(); }
    const std::vector<locale_vision::Trace>& traces() const
    {
      return epi ? epi->lastWindowTraces() : fmv->lastWindowTraces();
    }
    std::string frame;
    bool axis_known = false;
    double axis_yaw = 0.0;  // the optical axis' heading in the base frame
    std::deque<ros::Time> recent_stamps;
  };

  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg)
  {
    speed_ = msg->twist.twist.linear.x;
    const auto& q = msg->pose.pose.orientation;
    heading_ = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    have_odometry_ = true;
  }

  void onInfo(Camera& camera, const sensor_msgs::CameraInfo::ConstPtr& info)
  {
    if (info->width < 3 || !(info->K[0] > 0.0))
    {
      rejectBadInput("camera_info on " + camera.info_topic + " has width " + std::to_string(info->width) +
                     " and fx " + std::to_string(info->K[0]));
      return;
    }
    const locale_vision::CameraModel model{ static_cast<int>(info->width), info->K[0] };
    if (camera.model() && camera.model()->width == model.width && camera.model()->focal == model.focal)
      return;
    if (camera.forward)
    {
      locale_vision::FmvOptions fmv;
      fmv.tracking = options_;
      camera.fmv = std::make_unique<locale_vision::ForwardMotionEpi>(model, fmv);
    }
    else
      camera.epi = std::make_unique<locale_vision::LateralMotionEpi>(model, options_);
  }

  void onImage(Camera& camera, const sensor_msgs::Image::ConstPtr& image)
  {
    if (!camera.model())
      return rejectBadInput("no camera_info on " + camera.info_topic + " yet for " + camera.topic);
    if (static_cast<int>(image->width) != camera.model()->width)
      return rejectBadInput(camera.topic + ": image " + std::to_string(image->width) + " pixels wide, camera_info says " +
                            std::to_string(camera.model()->width));
    std::vector<uint8_t> grey;
    if (!toGrey(*image, &grey))
      return rejectBadInput(camera.topic + ": encoding '" + image->encoding + "' is not mono8, rgb8 or bgr8");
    if (!have_odometry_)
      return rejectBadInput("no odometry yet: LMV needs the robot's speed");
    if (!camera.axis_known && !lookUpAxis(camera, image->header.frame_id))
      return;
    const auto row = locale_vision::averageScanlines(grey.data(), static_cast<int>(image->width),
                                                     static_cast<int>(image->height), static_cast<int>(image->width),
                                                     options_.scanline_rows);
    // The camera's velocity to the left of its optical axis when the robot drives forward.
    const double lateral_velocity = -speed_ * std::sin(camera.axis_yaw);
    // Points refer back to the row they were last seen in: keep the exact stamps of recent rows.
    camera.recent_stamps.push_back(image->header.stamp);
    while (camera.recent_stamps.size() > static_cast<size_t>(2 * options_.window_rows))
      camera.recent_stamps.pop_front();
    const double t = image->header.stamp.toSec(), heading = heading_ + camera.axis_yaw;
    const auto points = camera.epi ? camera.epi->addRow(t, row, lateral_velocity, heading)
                                   : camera.fmv->addRow(t, row, speed_ * std::cos(camera.axis_yaw), heading);
    for (const auto& p : points)
    {
      PendingReading r;
      r.header = image->header;
      r.header.stamp = ros::Time(p.time);
      for (const ros::Time& stamp : camera.recent_stamps)
        if (stamp.toSec() == p.time)
          r.header.stamp = stamp;
      r.optical_frame = true;
      r.bearing = std::atan2(p.lateral, p.depth);
      r.range = std::hypot(p.depth, p.lateral);
      r.min_range = options_.min_depth;
      r.max_range = std::numeric_limits<double>::infinity();
      r.delay = std::max(0.0, (image->header.stamp - r.header.stamp).toSec());
      enqueue(r);
    }
    if (debug_images_)
      publishDebug(camera, image->header);
  }

  /// The optical axis' heading in the base frame, once (camera mounts are static).
  bool lookUpAxis(Camera& camera, const std::string& frame)
  {
    try
    {
      camera.axis_yaw = toOpticalPose2D(context_.tf->lookupTransform(base_frame_, frame, ros::Time(0)).transform).theta;
      camera.frame = frame;
      camera.axis_known = true;
      return true;
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE(5.0, "[%s] no transform %s -> %s yet: %s", name().c_str(), base_frame_.c_str(), frame.c_str(),
                        e.what());
      return false;
    }
  }

  static bool toGrey(const sensor_msgs::Image& image, std::vector<uint8_t>* grey)
  {
    const size_t w = image.width, h = image.height;
    if (image.encoding == "mono8" && image.step >= w && image.data.size() >= image.step * h)
    {
      grey->resize(w * h);
      for (size_t v = 0; v < h; ++v)
        std::copy_n(image.data.begin() + v * image.step, w, grey->begin() + v * w);
      return true;
    }
    if ((image.encoding == "rgb8" || image.encoding == "bgr8") && image.step >= 3 * w &&
        image.data.size() >= image.step * h)
    {
      grey->resize(w * h);
      for (size_t v = 0; v < h; ++v)
        for (size_t u = 0; u < w; ++u)
        {
          const uint8_t* p = &image.data[v * image.step + 3 * u];
          (*grey)[v * w + u] = static_cast<uint8_t>((p[0] + p[1] + p[2]) / 3);
        }
      return true;
    }
    return false;
  }

  /// The EPI as it is built (mono8) and the last window's traces: used ones green, abandoned red.
  void publishDebug(Camera& camera, const std_msgs::Header& header)
  {
    const auto& rows = camera.rows();
    const int w = camera.model()->width, h = options_.window_rows;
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
      for (const auto& t : camera.traces())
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
  locale_core::SonarModel model_;
  std::string base_frame_;
  bool debug_images_ = true;
  ros::Subscriber odom_sub_;
  std::vector<std::shared_ptr<Camera>> cameras_;
  double speed_ = 0.0, heading_ = 0.0;
  bool have_odometry_ = false;
};
}  // namespace locale_mapping

PLUGINLIB_EXPORT_CLASS(locale_mapping::VisionPlugin, locale_mapping::SensorPlugin)
