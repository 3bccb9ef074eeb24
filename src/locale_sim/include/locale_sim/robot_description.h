/**
 * @file robot_description.h
 * @brief One description of the simulated robot (a ROME-like Labmate base), from which the
 * simulator places its sensors and the node publishes every sensor frame.
 */
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_sim
{
using locale_core::Pose2D;
using locale_core::Vec2;

struct BaseDescription
{
  double radius = 0.3;           ///< m, the round footprint
  double wheel_base = 0.5;       ///< m, between the drive wheels
  double max_speed = 0.6;        ///< m/s
  double max_turn_rate = 1.2;    ///< rad/s
  double max_accel = 0.6;        ///< m/s^2
  double max_turn_accel = 2.0;   ///< rad/s^2
};

struct OdometryNoise
{
  double encoder_noise = 0.01;       ///< sigma of each wheel's measured distance, as a fraction of it
  double slip_probability = 0.002;   ///< per physics step and wheel: the wheel slips
  double slip_fraction = 0.2;        ///< how much of its motion a slipping wheel's encoder misreports
  double left_scale_error = 0.001;   ///< systematic: the odometry's left wheel radius is this fraction off
  double right_scale_error = -0.001;
  double wheel_base_error = 0.01;    ///< systematic: the odometry's wheel base is this fraction off
};

struct SonarDescription
{
  int count = 24;                    ///< transducers, evenly around the ring
  double ring_radius = 0.3;          ///< m
  double height = 0.9;               ///< m above the floor (tables below it are missed)
  double first_angle = 0.0;          ///< rad, direction of transducer 0
  double cone = 30.0 * M_PI / 180.0; ///< rad, full beam width
  int cone_rays = 9;                 ///< rays sampled across the cone; the first echo counts
  double min_range = 0.15, max_range = 10.0;  ///< m
  double noise_base = 0.01;          ///< m, sigma of the range noise at 0 m
  double noise_per_metre = 0.01;     ///< m of sigma per metre of range
  double dropout = 0.005;            ///< probability that an echo is lost
  double multipath_probability = 0.5;///< a specular beam comes back from a second surface (a long range)
  int firing_groups = 4;             ///< transducers k, k + groups, ... fire together
  double group_period = 0.05;        ///< s between groups: the ring every groups * period
};

struct InfraredDescription
{
  int count = 8;
  double ring_radius = 0.3;
  double height = 0.25;              ///< m; sees tables and other low furniture
  double first_angle = 0.0;
  double min_range = 0.1, max_range = 0.8;   ///< m: a detection means something in this interval
  double period = 0.1;               ///< s
  double false_detection = 0.002;    ///< probability of a detection with nothing there
  double missed_detection = 0.01;    ///< probability of no detection with something there
};

struct BumperDescription
{
  std::string name;                  ///< frame bumper_<name>
  double angle = 0.0;                ///< rad, centre of its arc on the footprint
  double arc = M_PI / 2;             ///< rad, width of its arc
};

struct BumperSet
{
  std::vector<BumperDescription> bumpers{ { "front", 0.0, M_PI / 2 },
                                          { "left", M_PI / 2, M_PI / 2 },
                                          { "back", M_PI, M_PI / 2 },
                                          { "right", -M_PI / 2, M_PI / 2 } };
  double height = 0.1;               ///< m; a surface lower than this is driven over
  double contact_distance = 0.02;    ///< m beyond the footprint that still counts as contact
  double period = 0.1;
};

struct CameraDescription
{
  std::string name;                  ///< frame camera_<name>; its optical frame camera_<name>_optical
  Pose2D mount;                        ///< on the base
};

struct CameraSet
{
  std::vector<CameraDescription> cameras{ { "left", { 0.0, 0.2, M_PI / 2 } },
                                          { "right", { 0.0, -0.2, -M_PI / 2 } },
                                          { "front", { 0.25, 0.0, 0.0 } } };
  int width = 256;                   ///< pixels
  int height = 32;                   ///< pixels; every row shows the scanline at the camera's height
  double fov = 55.0 * M_PI / 180.0;  ///< rad, horizontal
  double mount_height = 1.0;         ///< m
  double period = 0.1;               ///< s
  double brightness_noise = 0.02;    ///< sigma per pixel, of full scale
  double flicker = 0.01;             ///< sigma of a per-frame brightness offset
  double far = 30.0;                 ///< m; nothing seen within it shows the background
  double background = 0.2;
};

/// A planar scanning laser (a SICK or Hokuyo): beams evenly over its field of view, counter-clockwise from
/// its right edge, as sensor_msgs/LaserScan orders them.
struct LaserDescription
{
  int beams = 0;                     ///< 0: the robot has no laser
  double fov = M_PI;                 ///< rad, first to last beam (180, 270 or 360 degrees)
  Pose2D mount{ 0.25, 0.0, 0.0 };    ///< on the base
  double height = 0.3;               ///< m: sees tables' legs and low furniture as the walls
  double min_range = 0.05, max_range = 30.0;  ///< m
  double noise = 0.01;               ///< m, sigma of the range noise
  double dropout = 0.002;            ///< probability that a beam returns nothing
  /// What a beam with no return reads: +Inf (REP-117), or a driver's own value such as max_range or 0.
  double no_return = std::numeric_limits<double>::infinity();
  double period = 0.2;               ///< s between scans
  bool sees_through_windows = true;  ///< glass stretches of a surface (Surface::windows) let it pass

  bool present() const { return beams > 0; }
  /// rad between neighbouring beams: the first and last beam at the field's edges, but a full circle's
  /// last beam one step short of its first.
  double increment() const
  {
    return beams < 2 ? 0.0 : fov / (fov >= 2.0 * M_PI - 1e-9 ? beams : beams - 1);
  }
  /// rad to the left of the mount's axis of beam i.
  double bearing(int i) const { return -fov / 2 + increment() * i; }
};

struct RobotDescription
{
  std::string name = "rome";
  BaseDescription base;
  OdometryNoise odometry;
  SonarDescription sonar;
  InfraredDescription infrared;
  BumperSet bumpers;
  CameraSet cameras;
  LaserDescription laser;

  /// Mount poses on the base, in the order of the sensor indices.
  Pose2D sonarMount(int k) const;
  Pose2D infraredMount(int k) const;
  Pose2D bumperMount(int k) const;  ///< on the footprint at the arc's centre, facing out

  /// @throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// @throws std::runtime_error naming the file and the key; missing keys keep the ROME defaults.
RobotDescription loadRobotDescription(const std::string& path);

}  // namespace locale_sim
