#pragma once
/**
 * @file camera_stream.h
 * @brief One camera's images through motion vision: lateral-motion vision for a side-looking camera,
 * forward-motion vision for a forward-looking one (locale_vision's EPIs). What the vision plugin runs per
 * camera live, and bag_to_maps offline on a bag's images.
 */
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <tf2/buffer_core.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "locale_mapping/sensor_plugin.h"
#include "locale_vision/epi.h"

namespace locale_mapping
{
/// The namespace of an image topic, `<ns>/` of `<ns>/image_raw`: its camera_info is `<ns>/camera_info`
/// (image_transport's layout).
std::string cameraNamespace(const std::string& image_topic);

/// What motion vision takes from odometry: the robot's forward speed (m/s) and heading (rad).
struct OdometryMotion
{
  double speed = 0.0;
  double heading = 0.0;
};
OdometryMotion motionOf(const nav_msgs::Odometry& odometry);

/// An image's pixels as grey levels (mono8 as is, rgb8 / bgr8 averaged); false for other encodings or
/// a buffer shorter than its step says.
bool toGrey(const sensor_msgs::Image& image, std::vector<uint8_t>* grey);

/**
 * @brief A compressed image (JPEG, PNG: sensor_msgs/CompressedImage as image_transport's compressed plugin
 * publishes it) decoded by cv_bridge into the image it was, mono8 or bgr8, with its header. False, with
 * `problem` set, for data that does not decode.
 */
bool decompress(const sensor_msgs::CompressedImage& compressed, sensor_msgs::Image* image, std::string* problem);

/// The topic a camera's images arrive on with `transport` ("raw": the image topic itself).
std::string transportTopic(const std::string& image_topic, const std::string& transport);

class CameraStream
{
public:
  CameraStream(bool forward, const locale_vision::LmvOptions& options);

  /// A camera_info: "" when taken, else why not. A new width or focal length restarts the EPI.
  std::string setInfo(const sensor_msgs::CameraInfo& info);

  /// The EPI begun afresh with the same camera (after ROS time went back: its rows' times are stale).
  void restart();

  /// "" when addImage can take the image, else why not: no camera_info yet, another width, another
  /// encoding than mono8, rgb8 or bgr8.
  std::string check(const sensor_msgs::Image& image) const;

  /**
   * @brief The optical axis' heading in the base frame, looked up once for the camera's frame (camera
   * mounts are static): "" when known, else why not (no transform yet).
   */
  std::string lookUpAxis(const tf2::BufferCore& tf, const std::string& base_frame, const std::string& frame);

  /**
   * @brief An image into the EPI: the points it located, as readings in the image's (optical) frame,
   * each stamped with the row it refers to (up to a window earlier: `delay`). The robot's speed and
   * heading from odometry. Empty, with `problem` set, for an image `check` refuses, one stamped no later
   * than the last (a duplicate, or out of order: the rows must come in time order), or before the axis
   * is known (lookUpAxis).
   */
  std::vector<PendingReading> addImage(const sensor_msgs::Image& image, const OdometryMotion& motion,
                                       std::string* problem);

  bool forward() const { return forward_; }
  const locale_vision::CameraModel* model() const;
  /// The EPI rows and the last window's traces (for debug images); only with a model.
  const std::vector<std::vector<float>>& rows() const;
  const std::vector<locale_vision::Trace>& traces() const;

private:
  void start(const locale_vision::CameraModel& camera);

  bool forward_;
  locale_vision::LmvOptions options_;
  std::unique_ptr<locale_vision::LateralMotionEpi> lmv_;  // side-looking
  std::unique_ptr<locale_vision::ForwardMotionEpi> fmv_;  // forward-looking
  std::deque<ros::Time> recent_stamps_;  // a located point refers back to the row it was last seen in
  std::optional<double> axis_yaw_;        // the optical axis' heading in the base frame
};

}  // namespace locale_mapping
