#include "locale_sim_ros/simulator_node.h"

#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <tf2/LinearMath/Quaternion.h>
#include <std_msgs/Bool.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include <locale_msgs/BumperState.h>

#include "locale_sim/dataset.h"
#include "locale_world/world_io.h"

namespace locale_sim_ros
{
namespace
{
geometry_msgs::Quaternion yawQuaternion(double yaw)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, const ros::Time& stamp,
                                          const locale_core::Pose2D& pose, double z = 0.0)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = pose.x;
  t.transform.translation.y = pose.y;
  t.transform.translation.z = z;
  t.transform.rotation = yawQuaternion(pose.theta);
  return t;
}

double positive(const ros::NodeHandle& nh, const std::string& key, double fallback, bool zero_ok = false)
{
  double v;
  nh.param(key, v, fallback);
  if (!(v > 0.0 || (zero_ok && v == 0.0)))
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be " + (zero_ok ? ">= 0" : "> 0"));
  return v;
}
}  // namespace

SimulatorParameters SimulatorParameters::read(const ros::NodeHandle& nh)
{
  SimulatorParameters p;
  if (!nh.getParam("world", p.world_file) || p.world_file.empty())
    throw std::invalid_argument("parameter " + nh.resolveName("world") + " (a world YAML file) is missing");
  if (!nh.getParam("robot_description", p.robot_file) || p.robot_file.empty())
    throw std::invalid_argument("parameter " + nh.resolveName("robot_description") + " (a robot YAML file) is missing");
  nh.param("start_x", p.start.x, p.start.x);
  nh.param("start_y", p.start.y, p.start.y);
  nh.param("start_yaw", p.start.theta, p.start.theta);
  nh.param<std::string>("start_locale", p.start_locale, "");
  int seed = 1;
  nh.param("seed", seed, seed);
  if (seed < 0)
    throw std::invalid_argument("parameter " + nh.resolveName("seed") + " must be >= 0");
  p.seed = static_cast<uint64_t>(seed);
  p.rate_factor = positive(nh, "rate_factor", p.rate_factor, true);
  p.physics_step = positive(nh, "physics_step", p.physics_step);
  p.publish_period = positive(nh, "publish_period", p.publish_period);
  p.cmd_timeout = positive(nh, "cmd_timeout", p.cmd_timeout);
  nh.param("cameras", p.cameras, p.cameras);
  nh.param("publish_world_to_odom", p.publish_world_to_odom, p.publish_world_to_odom);
  nh.param<std::string>("world_frame", p.world_frame, p.world_frame);
  nh.param<std::string>("odom_frame", p.odom_frame, p.odom_frame);
  nh.param<std::string>("base_frame", p.base_frame, p.base_frame);
  nh.param<std::string>("explore_locale", p.explore_locale, "");
  nh.param("explore_run", p.explore_run, 0);
  if (p.explore_run < 0)
    throw std::invalid_argument("parameter " + nh.resolveName("explore_run") + " must be >= 0");
  nh.param<std::string>("map_frame", p.map_frame, p.map_frame);
  nh.param("people", p.people, p.people);
  if (p.people < 0)
    throw std::invalid_argument("parameter " + nh.resolveName("people") + " must be >= 0");
  p.people_radius = positive(nh, "people_radius", p.people_radius);
  return p;
}

SimulatorNode::SimulatorNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
  : nh_(nh), private_nh_(private_nh), params_(SimulatorParameters::read(private_nh))
{
  world_ = std::make_unique<locale_world::World>(locale_world::loadWorld(params_.world_file));
  robot_ = locale_sim::loadRobotDescription(params_.robot_file);
  locale_core::Pose2D start = params_.start;
  if (!params_.start_locale.empty())
  {
    // 1.5 m in front of the locale's doorway, facing into the room.
    const locale_core::Pose2D frame = world_->locale(params_.start_locale).frame;
    start = frame.compose(locale_core::Pose2D{ 0.0, -1.5, M_PI / 2 });
  }
  locale_sim::SimulatorOptions options;
  options.seed = params_.seed;
  options.physics_step = params_.physics_step;
  options.cameras = params_.cameras;
  if (!params_.explore_locale.empty())
  {
    // The dataset's run: its plan, its simulator options (seed, side cameras), as build_dataset.
    const locale_world::Locale& locale = world_->locale(params_.explore_locale);
    const locale_sim::DatasetOptions dataset;
    const locale_sim::ExplorationPlan plan =
        locale_sim::planExploration(*world_, locale, params_.explore_run, params_.seed, dataset.exploration);
    options = locale_sim::runSimulatorOptions(*world_, robot_, locale, params_.explore_run, params_.seed);
    options.physics_step = params_.physics_step;
    start = plan.start;
    map_in_odom_ = start.inverse().compose(plan.map_frame);  // the odometry starts at the run's start
    explorer_ = std::make_unique<locale_sim::WaypointFollower>(plan, dataset.exploration.max_duration);
  }
  options.people = params_.people;
  options.people_centre = start.position();
  options.people_radius = params_.people_radius;
  sim_ = std::make_unique<locale_sim::Simulator>(*world_, robot_, start, options);
  odom_origin_inverse_ = start.inverse();

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 50);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", 50);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
  done_pub_ = private_nh_.advertise<std_msgs::Bool>("exploration_done", 1, true);
  for (int k = 0; k < robot_.sonar.count; ++k)
    sonar_pubs_.push_back(nh_.advertise<sensor_msgs::Range>("sonar/" + std::to_string(k), 50));
  for (int k = 0; k < robot_.infrared.count; ++k)
    infrared_pubs_.push_back(nh_.advertise<sensor_msgs::Range>("ir/" + std::to_string(k), 50));
  for (const auto& b : robot_.bumpers.bumpers)
    bumper_pubs_.push_back(nh_.advertise<locale_msgs::BumperState>("bumper/" + b.name, 50));
  for (const auto& c : robot_.cameras.cameras)
  {
    image_pubs_.push_back(nh_.advertise<sensor_msgs::Image>("camera/" + c.name + "/image_raw", 10));
    info_pubs_.push_back(nh_.advertise<sensor_msgs::CameraInfo>("camera/" + c.name + "/camera_info", 10));
  }
  if (robot_.laser.present())
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 20);
  cmd_sub_ = nh_.subscribe("cmd_vel", 10, &SimulatorNode::onCmdVel, this);
  reset_srv_ = private_nh_.advertiseService("reset", &SimulatorNode::onReset, this);
  sensors_srv_ = private_nh_.advertiseService("configure_sensors", &SimulatorNode::onConfigureSensors, this);
  door_srv_ = private_nh_.advertiseService("set_door", &SimulatorNode::onSetDoor, this);
  explore_srv_ = private_nh_.advertiseService("explore", &SimulatorNode::onExplore, this);
  pose_srv_ = private_nh_.advertiseService("set_pose", &SimulatorNode::onSetPose, this);

  publishStaticFrames();
  publishWorldMarkers();
  ROS_INFO("[rome_simulator] world '%s' (%zu surfaces, %zu locales), robot '%s', start (%.2f, %.2f, %.2f), seed %lu, "
           "rate factor %s",
           world_->name.c_str(), world_->surfaces().size(), world_->locales().size(), robot_.name.c_str(), start.x,
           start.y, start.theta, static_cast<unsigned long>(params_.seed),
           params_.rate_factor > 0 ? std::to_string(params_.rate_factor).c_str() : "as fast as possible");
}

void SimulatorNode::publishStaticFrames()
{
  const ros::Time now = stamp(0.0);
  std::vector<geometry_msgs::TransformStamped> frames;
  const std::string& base = params_.base_frame;
  for (int k = 0; k < robot_.sonar.count; ++k)
    frames.push_back(transform(base, "sonar_" + std::to_string(k), now, robot_.sonarMount(k), robot_.sonar.height));
  for (int k = 0; k < robot_.infrared.count; ++k)
    frames.push_back(transform(base, "ir_" + std::to_string(k), now, robot_.infraredMount(k), robot_.infrared.height));
  for (size_t k = 0; k < robot_.bumpers.bumpers.size(); ++k)
    frames.push_back(transform(base, "bumper_" + robot_.bumpers.bumpers[k].name, now,
                               robot_.bumperMount(static_cast<int>(k)), robot_.bumpers.height));
  for (const auto& c : robot_.cameras.cameras)
  {
    frames.push_back(transform(base, "camera_" + c.name, now, c.mount, robot_.cameras.mount_height));
    // REP-103 optical frame: z forward, x right, y down.
    geometry_msgs::TransformStamped optical = transform("camera_" + c.name, "camera_" + c.name + "_optical", now, {});
    tf2::Quaternion q;
    q.setRPY(-M_PI / 2, 0.0, -M_PI / 2);
    optical.transform.rotation.x = q.x();
    optical.transform.rotation.y = q.y();
    optical.transform.rotation.z = q.z();
    optical.transform.rotation.w = q.w();
    frames.push_back(optical);
  }
  if (robot_.laser.present())
    frames.push_back(transform(base, "laser", now, robot_.laser.mount, robot_.laser.height));
  if (params_.publish_world_to_odom)
    frames.push_back(transform(params_.world_frame, params_.odom_frame, now, odom_origin_inverse_.inverse()));
  if (explorer_)  // the run's map frame where the robot's odometry puts it
    frames.push_back(transform(params_.odom_frame, params_.map_frame, now, map_in_odom_));
  static_tf_.sendTransform(frames);
}

void SimulatorNode::publishWorldMarkers()
{
  visualization_msgs::MarkerArray markers;
  int id = 0;
  for (const locale_world::Surface& s : world_->surfaces())
  {
    visualization_msgs::Marker m;
    m.header.frame_id = params_.world_frame;
    m.header.stamp = stamp(0.0);
    m.ns = s.kind;
    m.id = id++;
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = s.kind == "wall" ? 0.06 : 0.04;
    // Walls grey, low furniture green, smooth surfaces red, the rest brown.
    const bool low = s.height < robot_.sonar.height;
    m.color.a = 1.0;
    m.color.r = s.smooth ? 0.9f : (low ? 0.1f : (s.kind == "wall" ? 0.6f : 0.55f));
    m.color.g = s.smooth ? 0.1f : (low ? 0.7f : (s.kind == "wall" ? 0.6f : 0.35f));
    m.color.b = s.smooth ? 0.1f : (low ? 0.1f : (s.kind == "wall" ? 0.6f : 0.15f));
    for (size_t i = 0; i < s.points.size() + (s.closed ? 1 : 0); ++i)
    {
      geometry_msgs::Point p;
      p.x = s.points[i % s.points.size()].x;
      p.y = s.points[i % s.points.size()].y;
      m.points.push_back(p);
    }
    markers.markers.push_back(m);
  }
  for (const locale_world::Locale& l : world_->locales())
  {
    if (l.type != locale_world::LocaleType::kRoom)
      continue;
    visualization_msgs::Marker t;
    t.header.frame_id = params_.world_frame;
    t.ns = "room_names";
    t.id = id++;
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    double cx = 0, cy = 0;
    for (const auto& p : l.region)
    {
      cx += p.x / l.region.size();
      cy += p.y / l.region.size();
    }
    t.pose.position.x = cx;
    t.pose.position.y = cy;
    t.pose.orientation.w = 1.0;
    t.scale.z = 0.6;
    t.color.r = t.color.g = t.color.b = 0.2f;
    t.color.a = 1.0;
    t.text = l.name;
    markers.markers.push_back(t);
  }
  markers_pub_.publish(markers);
}

bool SimulatorNode::waitForSubscribers(double timeout)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  auto all_connected = [](const std::vector<ros::Publisher>& pubs) {
    return std::all_of(pubs.begin(), pubs.end(), [](const ros::Publisher& p) { return p.getNumSubscribers() > 0; });
  };
  while (ros::ok() && std::chrono::steady_clock::now() < deadline)
  {
    if (all_connected(sonar_pubs_) && all_connected(infrared_pubs_) && all_connected(bumper_pubs_))
      return true;
    rosgraph_msgs::Clock clock;
    clock.clock = stamp(0.0);
    clock_pub_.publish(clock);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

void SimulatorNode::spin()
{
  // The simulator is the clock: it paces itself against wall time, never against ros::Time.
  const double chunk = 0.05;  // s of simulated time per step of the loop
  ros::AsyncSpinner spinner(1);
  spinner.start();
  if (explorer_)
  {
    // A scripted run must not lose its first readings: start once a mapper listens to every sensor.
    if (!waitForSubscribers(60.0))
      ROS_WARN("[rome_simulator] exploring although not every sensor topic has a subscriber after 60 s");
    std::this_thread::sleep_for(std::chrono::seconds(1));  // let the static tf reach the listeners
    ROS_INFO("[rome_simulator] exploring %s, run %d", params_.explore_locale.c_str(), params_.explore_run);
  }
  auto wall_start = std::chrono::steady_clock::now();
  double sim_start = 0.0;
  {
    rosgraph_msgs::Clock clock;
    clock.clock = stamp(0.0);
    clock_pub_.publish(clock);
  }
  while (ros::ok())
  {
    double now;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (explorer_)
      {
        // As build_dataset: sense until the whole second after the follower is done, then stand
        // still and silent while the clock goes on, so listeners process what they have.
        if (!explorer_->done() || sim_->time() < explorer_->runEnd() - 1e-6)
          sim_->run(chunk, this, explorer_.get());
        else
          idle_time_ += chunk;
        if (explorer_->done() && !announced_done_ && sim_->time() >= explorer_->runEnd() - 1e-6)
        {
          announced_done_ = true;
          std_msgs::Bool done;
          done.data = true;
          done_pub_.publish(done);
          ROS_INFO("[rome_simulator] exploration done at %.1f s, %.1f m driven", sim_->time(),
                   explorer_->pathLength());
          if (explored_on_request_)
          {
            explorer_.reset();  // back to cmd_vel; the run's map frame stays published
            explored_on_request_ = false;
          }
        }
      }
      else
      {
        if (sim_->time() - last_cmd_time_ > params_.cmd_timeout)
          sim_->setCommand(0.0, 0.0);
        sim_->run(chunk, this);
      }
      now = sim_->time() + idle_time_;
    }
    rosgraph_msgs::Clock clock;
    clock.clock = stamp(now);
    clock_pub_.publish(clock);
    if (params_.rate_factor > 0.0)
    {
      const auto due = wall_start + std::chrono::duration<double>((now - sim_start) / params_.rate_factor);
      if (std::chrono::steady_clock::now() > due + std::chrono::seconds(1))
      {
        wall_start = std::chrono::steady_clock::now();  // fell behind: do not race to catch up
        sim_start = now;
      }
      std::this_thread::sleep_until(due);
    }
  }
}

void SimulatorNode::publishOdomTf(double time, const locale_core::Pose2D& odometry)
{
  // Sensor events and the odometry period can fall on one step: tf2 warns about a repeated stamp.
  if (time == last_tf_time_)
    return;
  last_tf_time_ = time;
  tf_.sendTransform(transform(params_.odom_frame, params_.base_frame, stamp(time),
                              odom_origin_inverse_.compose(odometry)));
}

void SimulatorNode::onMotion(double time, const locale_core::Pose2D& odometry, const locale_core::Pose2D& truth,
                             double speed, double turn_rate)
{
  if (time - last_odom_publish_ < params_.publish_period - 1e-9)
    return;
  last_odom_publish_ = time;
  publishOdomTf(time, odometry);
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp(time);
  odom.header.frame_id = params_.odom_frame;
  odom.child_frame_id = params_.base_frame;
  const locale_core::Pose2D in_odom = odom_origin_inverse_.compose(odometry);
  odom.pose.pose.position.x = in_odom.x;
  odom.pose.pose.position.y = in_odom.y;
  odom.pose.pose.orientation = yawQuaternion(in_odom.theta);
  odom.twist.twist.linear.x = speed;
  odom.twist.twist.angular.z = turn_rate;
  odom_pub_.publish(odom);
  nav_msgs::Odometry gt = odom;
  gt.header.frame_id = params_.world_frame;
  gt.pose.pose.position.x = truth.x;
  gt.pose.pose.position.y = truth.y;
  gt.pose.pose.orientation = yawQuaternion(truth.theta);
  truth_pub_.publish(gt);
}

void SimulatorNode::onSonar(double time, const std::vector<locale_sim::SonarReading>& readings)
{
  // The transform at the firing time, so every reading is placed where the robot believed it was.
  publishOdomTf(time, sim_->odometryPose());
  for (const auto& r : readings)
  {
    sensor_msgs::Range msg;
    msg.header.stamp = stamp(time);
    msg.header.frame_id = "sonar_" + std::to_string(r.index);
    msg.radiation_type = sensor_msgs::Range::ULTRASOUND;
    msg.field_of_view = static_cast<float>(robot_.sonar.cone);
    msg.min_range = static_cast<float>(robot_.sonar.min_range);
    msg.max_range = static_cast<float>(robot_.sonar.max_range);
    msg.range = static_cast<float>(r.range);  // +Inf: no echo (REP-117)
    sonar_pubs_[r.index].publish(msg);
  }
}

void SimulatorNode::onInfrared(double time, const std::vector<locale_sim::InfraredReading>& readings)
{
  publishOdomTf(time, sim_->odometryPose());
  for (const auto& r : readings)
  {
    sensor_msgs::Range msg;
    msg.header.stamp = stamp(time);
    msg.header.frame_id = "ir_" + std::to_string(r.index);
    msg.radiation_type = sensor_msgs::Range::INFRARED;
    msg.field_of_view = 0.08f;
    msg.min_range = static_cast<float>(robot_.infrared.min_range);
    msg.max_range = static_cast<float>(robot_.infrared.max_range);
    msg.range = r.detected ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    infrared_pubs_[r.index].publish(msg);
  }
}

void SimulatorNode::onBumpers(double time, const std::vector<locale_sim::BumperReading>& readings)
{
  publishOdomTf(time, sim_->odometryPose());
  for (const auto& r : readings)
  {
    locale_msgs::BumperState msg;
    msg.header.stamp = stamp(time);
    msg.header.frame_id = "bumper_" + robot_.bumpers.bumpers[r.index].name;
    msg.contact = r.contact;
    bumper_pubs_[r.index].publish(msg);
  }
}

void SimulatorNode::onCamera(double time, const locale_sim::CameraImage& image)
{
  const std::string frame = "camera_" + robot_.cameras.cameras[image.index].name + "_optical";
  sensor_msgs::Image msg;
  msg.header.stamp = stamp(time);
  msg.header.frame_id = frame;
  msg.width = static_cast<uint32_t>(image.width);
  msg.height = static_cast<uint32_t>(image.height);
  msg.encoding = "mono8";
  msg.step = msg.width;
  msg.data = image.pixels;
  image_pubs_[image.index].publish(msg);

  sensor_msgs::CameraInfo info;
  info.header = msg.header;
  info.width = msg.width;
  info.height = msg.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  const double f = (image.width / 2.0) / std::tan(robot_.cameras.fov / 2.0);
  info.K = { f, 0, image.width / 2.0, 0, f, image.height / 2.0, 0, 0, 1 };
  info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  info.P = { f, 0, image.width / 2.0, 0, 0, f, image.height / 2.0, 0, 0, 0, 1, 0 };
  info_pubs_[image.index].publish(info);
}

void SimulatorNode::onLaser(double time, const locale_sim::LaserScan& scan)
{
  publishOdomTf(time, sim_->odometryPose());
  sensor_msgs::LaserScan msg;
  msg.header.stamp = stamp(time);
  msg.header.frame_id = "laser";
  msg.angle_min = static_cast<float>(scan.angle_min);
  msg.angle_increment = static_cast<float>(scan.angle_increment);
  msg.angle_max = static_cast<float>(scan.angle_min + scan.angle_increment * (scan.ranges.size() - 1));
  msg.time_increment = 0.0f;  // the whole sweep at one instant
  msg.scan_time = static_cast<float>(robot_.laser.period);
  msg.range_min = static_cast<float>(scan.min_range);
  msg.range_max = static_cast<float>(scan.max_range);
  msg.ranges = scan.ranges;  // a beam with no return: the description's no_return value
  scan_pub_.publish(msg);
}

void SimulatorNode::onCmdVel(const geometry_msgs::Twist::ConstPtr& msg)
{
  if (explorer_)
  {
    ROS_WARN_THROTTLE(10.0, "[rome_simulator] ignoring cmd_vel: the robot follows a scripted exploration");
    return;
  }
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z))
  {
    ROS_WARN_THROTTLE(5.0, "[rome_simulator] ignored a cmd_vel with a non-finite velocity");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->setCommand(msg->linear.x, msg->angular.z);
  last_cmd_time_ = sim_->time();
}

bool SimulatorNode::onExplore(locale_msgs::ExploreLocale::Request& req, locale_msgs::ExploreLocale::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    if (req.run < 0)
      throw std::invalid_argument("run must be >= 0, got " + std::to_string(req.run));
    if (explorer_ && !explorer_->done())
      throw std::invalid_argument("a run is being driven; wait for exploration_done");
    const locale_world::Locale& locale = world_->locale(req.locale);  // throws listing the known ones
    const locale_sim::DatasetOptions dataset;
    const locale_sim::ExplorationPlan plan =
        locale_sim::planExploration(*world_, locale, req.run, params_.seed, dataset.exploration);
    sim_->carry(plan.start);
    // Where the odometry puts the run's map frame: the robot perceives the doorway relative to itself.
    const locale_core::Pose2D odom_pose = odom_origin_inverse_.compose(sim_->odometryPose());
    map_in_odom_ = odom_pose.compose(sim_->truePose().inverse().compose(plan.map_frame));
    explorer_ = std::make_unique<locale_sim::WaypointFollower>(plan, sim_->time() + dataset.exploration.max_duration);
    explored_on_request_ = true;
    announced_done_ = false;
    params_.explore_locale = req.locale;
    params_.explore_run = req.run;
    publishStaticFrames();
    std_msgs::Bool done;
    done.data = false;
    done_pub_.publish(done);
    res.success = true;
    res.message = "exploring " + req.locale + ", run " + std::to_string(req.run);
    ROS_INFO("[rome_simulator] %s (carried to its start)", res.message.c_str());
  }
  catch (const std::exception& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool SimulatorNode::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  sim_->reset(odom_origin_inverse_.inverse());
  res.success = true;
  res.message = "robot back at its start pose, odometry reset";
  return true;
}

bool SimulatorNode::onSetPose(locale_msgs::SetPose::Request& req, locale_msgs::SetPose::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    if (!std::isfinite(req.x) || !std::isfinite(req.y) || !std::isfinite(req.yaw))
      throw std::invalid_argument("set_pose needs a finite x, y and yaw");
    if (explorer_ && !explorer_->done())
      throw std::invalid_argument("a run is being driven; wait for exploration_done");
    const locale_core::Pose2D pose{ req.x, req.y, locale_core::normalizeAngle(req.yaw) };
    sim_->carry(pose);  // refuses a pose inside an obstacle
    sim_->reset(pose);  // and the odometry restarts there
    odom_origin_inverse_ = pose.inverse();
    publishStaticFrames();
    res.success = true;
    res.message = "robot restarted at (" + std::to_string(pose.x) + ", " + std::to_string(pose.y) + ", " +
                  std::to_string(pose.theta) + "), odometry restarted";
    ROS_INFO("[rome_simulator] %s", res.message.c_str());
  }
  catch (const std::invalid_argument& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool SimulatorNode::onConfigureSensors(locale_msgs::ConfigureSensors::Request& req,
                                       locale_msgs::ConfigureSensors::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    locale_sim::SensorSwitches s;
    s.sonar_active = req.sonar_active;
    s.sonar_timeout = req.sonar_timeout;
    s.infrared = req.infrared;
    s.vision = req.vision;
    sim_->setSwitches(s);
    res.success = true;
    res.message = "sonar " + std::to_string(s.sonar_active) + " active, timeout " + std::to_string(s.sonar_timeout) +
                  " m, IR " + (s.infrared ? "on" : "off") + ", vision " + (s.vision ? "on" : "off");
  }
  catch (const std::invalid_argument& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

bool SimulatorNode::onSetDoor(locale_msgs::SetDoor::Request& req, locale_msgs::SetDoor::Response& res)
{
  std::lock_guard<std::mutex> lock(mutex_);
  try
  {
    world_->setDoorOpen(req.doorway, req.open);
    res.success = true;
    res.message = "doorway '" + req.doorway + "' " + (req.open ? "open" : "closed");
  }
  catch (const std::out_of_range& e)
  {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

}  // namespace locale_sim_ros
