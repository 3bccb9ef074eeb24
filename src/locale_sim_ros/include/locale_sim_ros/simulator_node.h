/**
 * @file simulator_node.h
 * @brief ROS glue around locale_sim::Simulator: publishes /clock, odometry, tf, ground truth, sonar,
 * IR, bumper and camera messages, takes cmd_vel and the operator's services.
 */
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <locale_msgs/ConfigureSensors.h>
#include <locale_msgs/ExploreLocale.h>
#include <locale_msgs/SetDoor.h>
#include <locale_msgs/SetPose.h>

#include "locale_sim/exploration.h"
#include "locale_sim/simulator.h"
#include "locale_world/world.h"

namespace locale_sim_ros
{
/// Every parameter of the node, read and checked in one place.
struct SimulatorParameters
{
  std::string world_file;         ///< required: a world YAML
  std::string robot_file;         ///< required: a robot description YAML
  locale_core::Pose2D start;         ///< in the world frame
  std::string start_locale;       ///< if set: start 1.5 m in front of this locale's doorway, facing it
  uint64_t seed = 1;
  double rate_factor = 1.0;       ///< simulated seconds per wall second; 0: as fast as possible
  double physics_step = 0.01;     ///< s
  double publish_period = 0.02;   ///< s of simulated time between odometry messages
  double cmd_timeout = 0.5;       ///< s of simulated time after which an old cmd_vel stops the robot
  bool cameras = true;
  bool publish_world_to_odom = true;
  std::string world_frame = "world", odom_frame = "odom", base_frame = "base_link";
  /// Exploration mode: drive run `explore_run` of this locale exactly as build_dataset does
  /// (seed = the dataset seed), publishing its map frame as tf odom -> map_frame.
  std::string explore_locale;
  int explore_run = 0;
  std::string map_frame = "locale_map";
  int people = 0;                 ///< people walking within people_radius of the start (Simulator's people)
  double people_radius = 15.0;    ///< m

  /// @throws std::invalid_argument naming the parameter.
  static SimulatorParameters read(const ros::NodeHandle& private_nh);
};

class SimulatorNode : public locale_sim::SensorSink
{
public:
  /// @throws std::runtime_error or std::invalid_argument on a bad world, robot file or parameter.
  SimulatorNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  /// Steps the simulation and paces it against the wall clock until ROS shuts down.
  void spin();

  // SensorSink: publish what the simulator produces.
  void onMotion(double time, const locale_core::Pose2D& odometry, const locale_core::Pose2D& truth, double speed,
                double turn_rate) override;
  void onSonar(double time, const std::vector<locale_sim::SonarReading>& readings) override;
  void onInfrared(double time, const std::vector<locale_sim::InfraredReading>& readings) override;
  void onBumpers(double time, const std::vector<locale_sim::BumperReading>& readings) override;
  void onCamera(double time, const locale_sim::CameraImage& image) override;
  void onLaser(double time, const locale_sim::LaserScan& scan) override;

private:
  ros::Time stamp(double sim_time) const { return ros::Time(kClockStart + sim_time); }
  void publishStaticFrames();
  void publishWorldMarkers();
  void publishOdomTf(double time, const locale_core::Pose2D& odometry);
  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg);
  bool onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res);
  bool onConfigureSensors(locale_msgs::ConfigureSensors::Request& req, locale_msgs::ConfigureSensors::Response& res);
  bool onSetDoor(locale_msgs::SetDoor::Request& req, locale_msgs::SetDoor::Response& res);
  bool onExplore(locale_msgs::ExploreLocale::Request& req, locale_msgs::ExploreLocale::Response& res);
  bool onSetPose(locale_msgs::SetPose::Request& req, locale_msgs::SetPose::Response& res);

  static constexpr double kClockStart = 1.0;  // ros::Time(0) means "no time": start the clock at 1 s

  ros::NodeHandle nh_, private_nh_;
  SimulatorParameters params_;
  std::unique_ptr<locale_world::World> world_;
  locale_sim::RobotDescription robot_;
  std::unique_ptr<locale_sim::Simulator> sim_;
  std::mutex mutex_;  // guards sim_ and world_ between the stepping loop and the callbacks
  double last_cmd_time_ = -1e9;
  double last_odom_publish_ = -1e9;
  double last_tf_time_ = -1e9;  // stamp of the last odom -> base_link sent
  locale_core::Pose2D odom_origin_inverse_;  // odometry is published relative to where it started

  std::unique_ptr<locale_sim::WaypointFollower> explorer_;
  locale_core::Pose2D map_in_odom_;  // exploration mode: the run's map frame where the odometry puts it
  bool explored_on_request_ = false;  // a run of ~explore: back to cmd_vel when it ends
  double idle_time_ = 0.0;      // clock time after the run ended, when the simulator stands still
  bool announced_done_ = false;
  bool waitForSubscribers(double timeout);

  ros::Publisher clock_pub_, odom_pub_, truth_pub_, markers_pub_, done_pub_, scan_pub_;
  std::vector<ros::Publisher> sonar_pubs_, infrared_pubs_, bumper_pubs_, image_pubs_, info_pubs_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_, sensors_srv_, door_srv_, explore_srv_, pose_srv_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace locale_sim_ros
