/**
 * @file simulator.h
 * @brief The simulated robot in a world: differential drive, drifting odometry, sonar ring, IR
 * detectors, bumpers and cameras, stepped in simulated time.
 *
 * Free of ROS: the simulator node publishes what a SensorSink receives, and the dataset builder
 * feeds the same events straight into HIMM grids, so both see the same readings for a seed.
 */
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <opencv2/core.hpp>

#include "locale_sim/robot_description.h"
#include "locale_world/world.h"

namespace locale_sim
{
// The simulator runs in locale_world's building.
using locale_world::Locale;
using locale_world::LocaleType;
using locale_world::RayHit;
using locale_world::World;

/// One transducer's reading; +Inf when no echo came back (REP-117).
struct SonarReading
{
  int index = 0;
  double range = std::numeric_limits<double>::infinity();
};

struct InfraredReading
{
  int index = 0;
  bool detected = false;
};

struct BumperReading
{
  int index = 0;
  bool contact = false;
};

/// A mono8 image, row-major, row 0 at the top.
struct CameraImage
{
  int index = 0;
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

/// One sweep of the planar laser, as sensor_msgs/LaserScan carries it: beam i at angle_min + i *
/// angle_increment (to the left of the laser's axis); a beam with no return reads the description's
/// no_return value.
struct LaserScan
{
  double angle_min = 0.0, angle_increment = 0.0;
  double min_range = 0.0, max_range = 0.0;
  std::vector<float> ranges;
};

/// A person walking through the building: a 0.2 m cylinder the laser and sonar see (legs and body).
struct Person
{
  Vec2 position, goal;
  double speed = 1.0;   ///< m/s
  double wait = 0.0;    ///< s left standing at the goal
};

/// Receives what the simulator produces, in time order.
class SensorSink
{
public:
  virtual ~SensorSink() = default;
  /// After every physics step: odometry (what the robot believes) and the ground truth.
  virtual void onMotion(double /*time*/, const Pose2D& /*odometry*/, const Pose2D& /*truth*/, double /*speed*/,
                        double /*turn_rate*/)
  {
  }
  /// One firing group of the sonar ring.
  virtual void onSonar(double /*time*/, const std::vector<SonarReading>& /*readings*/) {}
  virtual void onInfrared(double /*time*/, const std::vector<InfraredReading>& /*readings*/) {}
  virtual void onBumpers(double /*time*/, const std::vector<BumperReading>& /*readings*/) {}
  virtual void onCamera(double /*time*/, const CameraImage& /*image*/) {}
  virtual void onLaser(double /*time*/, const LaserScan& /*scan*/) {}
};

/// What the operator can switch while driving (the ROME Cartographer's sensor settings).
struct SensorSwitches
{
  int sonar_active = 24;          ///< transducers that fire, the ones nearest the front
  double sonar_timeout = 10.0;    ///< m: echoes from further away count as none
  bool infrared = true;
  bool vision = true;
};

/// Decides the velocity command before every physics step (scripted driving, deterministic).
class Controller
{
public:
  virtual ~Controller() = default;
  /// The ground-truth pose: the operator sees where the robot really is.
  virtual void command(double time, const Pose2D& truth, bool blocked, double* speed, double* turn_rate) = 0;
};

struct SimulatorOptions
{
  uint64_t seed = 1;
  double physics_step = 0.01;  ///< s
  bool sonar = true, infrared = true, bumpers = true, cameras = true;
  unsigned camera_mask = ~0u;  ///< bit k set: camera k renders (when cameras is on)
  bool laser = true;           ///< the planar laser scans, if the robot has one
  /// People walking between free points within people_radius of people_centre; they keep 0.8 m from the
  /// robot (they wait) and walk through each other. Seen by the laser and sonar.
  int people = 0;
  Vec2 people_centre;
  double people_radius = 8.0;  ///< m
};

class Simulator
{
public:
  /// @throws std::invalid_argument for a bad description or a start pose inside an obstacle.
  Simulator(const World& world, const RobotDescription& robot, const Pose2D& start,
            const SimulatorOptions& options = SimulatorOptions());

  /// Velocity command (m/s, rad/s), clamped to the base's limits; held until the next one.
  void setCommand(double speed, double turn_rate);

  /// @throws std::invalid_argument for an active count outside 0..count or a negative timeout.
  void setSwitches(const SensorSwitches& switches);
  const SensorSwitches& switches() const { return switches_; }
  /// Back to a pose (the odometry restarts there too) and standstill.
  void reset(const Pose2D& pose);
  /// Carried to a pose without the odometry noticing (a kidnapped robot), and standstill.
  /// @throws std::invalid_argument for a pose inside an obstacle.
  void carry(const Pose2D& pose);

  /// Advances simulated time by `duration`, in physics steps, delivering sensor events when due.
  /// A controller, if given, sets the command before every step.
  void run(double duration, SensorSink* sink, Controller* controller = nullptr);

  double time() const { return time_; }
  const Pose2D& truePose() const { return truth_; }
  const Pose2D& odometryPose() const { return odometry_; }
  double speed() const { return speed_; }
  double turnRate() const { return turn_rate_; }
  bool blocked() const { return blocked_; }
  const RobotDescription& robot() const { return robot_; }
  const World& world() const { return world_; }

  /// Sensor models at the current true pose (public for tests and one-off queries).
  SonarReading fireSonar(int index);
  InfraredReading readInfrared(int index);
  BumperReading readBumper(int index) const;
  CameraImage renderCamera(int index);
  LaserScan fireLaser();
  const std::vector<Person>& people() const { return people_; }

  static constexpr double kPersonRadius = 0.2;  ///< m

private:
  void placePeople();
  void movePeople(double dt);
  /// A point drawn uniformly from the people's disc (not checked for being free).
  Vec2 randomPeoplePoint();
  bool pickGoal(Person* person);
  /// The nearest person along a ray within max_range, or +Inf.
  double personDistance(const Vec2& origin, double angle, double max_range) const;
  void stepPhysics(double dt);
  double sonarEcho(const Pose2D& sensor);

  const World& world_;
  RobotDescription robot_;
  SimulatorOptions options_;
  SensorSwitches switches_;
  std::vector<bool> sonar_active_;
  double time_ = 0.0;
  Pose2D truth_, odometry_;
  double speed_ = 0.0, turn_rate_ = 0.0;
  double cmd_speed_ = 0.0, cmd_turn_rate_ = 0.0;
  bool blocked_ = false;
  // Separate streams, so enabling one sensor does not change another's noise.
  std::mt19937_64 motion_rng_, sonar_rng_, infrared_rng_, camera_rng_;
  cv::RNG pixel_noise_rng_;  // the cameras' per-pixel noise, a whole image per call
  std::mt19937_64 laser_rng_, people_rng_;
  std::vector<Person> people_;
  // When each sensor is next due.
  double next_sonar_ = 0.0, next_infrared_ = 0.0, next_bumpers_ = 0.0, next_camera_ = 0.0, next_laser_ = 0.0;
  int next_sonar_group_ = 0;
};

}  // namespace locale_sim
