#include "locale_mapping/camera_stream.h"

#include "locale_mapping/msg_conversion.h"

#include <cv_bridge/cv_bridge.h>
#include <tf2/exceptions.h>

#include <algorithm>
#include <cmath>

namespace locale_mapping
{
std::string cameraNamespace(const std::string& image_topic)
{
  return image_topic.substr(0, image_topic.find_last_of('/') + 1);
}

bool decompress(const sensor_msgs::CompressedImage& compressed, sensor_msgs::Image* image, std::string* problem)
{
  if (compressed.data.empty())
  {
    *problem = "compressed image (format '" + compressed.format + "') has no data";
    return false;
  }
  try
  {
    // No target encoding: the decoded image as it was (mono8 or bgr8); toGrey makes it grey as for raw ones.
    cv_bridge::CvImagePtr decoded = cv_bridge::toCvCopy(compressed);
    if (!decoded || decoded->image.empty())
      throw std::runtime_error("no image decoded");
    decoded->toImageMsg(*image);
    image->header = compressed.header;
    return true;
  }
  catch (const std::exception& e)  // cv_bridge::Exception and cv::Exception both
  {
    *problem = "compressed image (format '" + compressed.format + "', " + std::to_string(compressed.data.size()) +
               " bytes) does not decode: " + e.what();
    return false;
  }
}

std::string transportTopic(const std::string& image_topic, const std::string& transport)
{
  return transport == "raw" ? image_topic : image_topic + "/" + transport;
}

OdometryMotion motionOf(const nav_msgs::Odometry& odometry)
{
  const auto& q = odometry.pose.pose.orientation;
  return { odometry.twist.twist.linear.x,
           std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)) };
}

bool toGrey(const sensor_msgs::Image& image, std::vector<uint8_t>* grey)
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

CameraStream::CameraStream(bool forward, const locale_vision::LmvOptions& options)
  : forward_(forward), options_(options)
{
}

const locale_vision::CameraModel* CameraStream::model() const
{
  return lmv_ ? &lmv_->camera() : fmv_ ? &fmv_->camera() : nullptr;
}

const std::vector<std::vector<float>>& CameraStream::rows() const
{
  return lmv_ ? lmv_->rows() : fmv_->rows();
}

const std::vector<locale_vision::Trace>& CameraStream::traces() const
{
  return lmv_ ? lmv_->lastWindowTraces() : fmv_->lastWindowTraces();
}

std::string CameraStream::setInfo(const sensor_msgs::CameraInfo& info)
{
  if (info.width < 3 || !(info.K[0] > 0.0))
    return "has width " + std::to_string(info.width) + " and fx " + std::to_string(info.K[0]);
  const locale_vision::CameraModel camera{ static_cast<int>(info.width), info.K[0] };
  if (model() && model()->width == camera.width && model()->focal == camera.focal)
    return "";
  start(camera);
  return "";
}

void CameraStream::start(const locale_vision::CameraModel& camera)
{
  recent_stamps_.clear();
  if (forward_)
  {
    locale_vision::FmvOptions fmv;
    fmv.tracking = options_;
    fmv_ = std::make_unique<locale_vision::ForwardMotionEpi>(camera, fmv);
  }
  else
    lmv_ = std::make_unique<locale_vision::LateralMotionEpi>(camera, options_);
}

void CameraStream::restart()
{
  if (!model())
    return;
  const locale_vision::CameraModel camera = *model();  // a copy: start() replaces its owner
  start(camera);
}

std::string CameraStream::check(const sensor_msgs::Image& image) const
{
  if (!model())
    return "no camera_info yet";
  if (static_cast<int>(image.width) != model()->width)
    return "image " + std::to_string(image.width) + " pixels wide, camera_info says " + std::to_string(model()->width);
  if (image.encoding != "mono8" && image.encoding != "rgb8" && image.encoding != "bgr8")
    return "encoding '" + image.encoding + "' is not mono8, rgb8 or bgr8";
  return "";
}

std::string CameraStream::lookUpAxis(const tf2::BufferCore& tf, const std::string& base_frame,
                                     const std::string& frame)
{
  if (axis_yaw_)
    return "";
  try
  {
    axis_yaw_ = toOpticalPose2D(tf.lookupTransform(base_frame, frame, ros::Time(0)).transform).theta;
    return "";
  }
  catch (const tf2::TransformException& e)
  {
    return "no transform " + base_frame + " -> " + frame + " yet: " + e.what();
  }
}

std::vector<PendingReading> CameraStream::addImage(const sensor_msgs::Image& image, const OdometryMotion& motion,
                                                   std::string* problem)
{
  std::vector<PendingReading> out;
  *problem = axis_yaw_ ? check(image) : "the optical axis is not known yet";
  if (problem->empty() && !recent_stamps_.empty() && image.header.stamp <= recent_stamps_.back())
    *problem = "frame stamped " + std::to_string(image.header.stamp.toSec()) + " is not after the last (" +
               std::to_string(recent_stamps_.back().toSec()) + "): the image rows must come in time order";
  std::vector<uint8_t> grey;
  if (problem->empty() && !toGrey(image, &grey))
    *problem = "image data shorter than its step and height say";
  if (!problem->empty())
    return out;
  const auto row = locale_vision::averageScanlines(grey.data(), static_cast<int>(image.width),
                                                   static_cast<int>(image.height), static_cast<int>(image.width),
                                                   options_.scanline_rows);
  // Points refer back to the row they were last seen in: keep the exact stamps of recent rows.
  recent_stamps_.push_back(image.header.stamp);
  while (recent_stamps_.size() > static_cast<size_t>(2 * options_.window_rows))
    recent_stamps_.pop_front();
  const double axis_yaw = *axis_yaw_, speed = motion.speed;
  const double t = image.header.stamp.toSec(), axis_heading = motion.heading + axis_yaw;
  // The camera's velocity to the left of its optical axis when the robot drives forward.
  const auto points = lmv_ ? lmv_->addRow(t, row, -speed * std::sin(axis_yaw), axis_heading)
                           : fmv_->addRow(t, row, speed * std::cos(axis_yaw), axis_heading);
  for (const auto& p : points)
  {
    PendingReading r;
    r.header = image.header;
    r.header.stamp = ros::Time(p.time);
    for (const ros::Time& stamp : recent_stamps_)
      if (stamp.toSec() == p.time)
        r.header.stamp = stamp;
    r.optical_frame = true;
    r.reading = locale_core::lineOfSight(p.depth, p.lateral, options_.min_depth);
    r.delay = std::max(0.0, (image.header.stamp - r.header.stamp).toSec());
    out.push_back(r);
  }
  return out;
}

}  // namespace locale_mapping
