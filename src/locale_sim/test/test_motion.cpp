#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <numeric>

#include "locale_sim/simulator.h"
#include "world_fixtures.h"

using namespace locale_sim;
using namespace locale_world;

namespace
{
struct Recorder : SensorSink
{
  std::vector<double> sonar;
  std::vector<Pose2D> odometry;
  int camera_frames = 0, infrared_sets = 0, bumper_sets = 0;
  void onMotion(double, const Pose2D& odom, const Pose2D&, double, double) override { odometry.push_back(odom); }
  void onSonar(double, const std::vector<SonarReading>& r) override
  {
    for (const auto& s : r)
      sonar.push_back(s.range);
  }
  void onInfrared(double, const std::vector<InfraredReading>&) override { ++infrared_sets; }
  void onBumpers(double, const std::vector<BumperReading>&) override { ++bumper_sets; }
  void onCamera(double, const CameraImage&) override { ++camera_frames; }
};

World openField()
{
  return World("open", { fixtures::box("far", -200, -200, 200, 200) }, {}, {});
}
}  // namespace

TEST(Motion, AccelerationIsLimited)
{
  const World world = openField();
  SimulatorOptions options;
  options.cameras = false;
  Simulator sim(world, RobotDescription(), Pose2D{}, options);
  sim.setCommand(0.6, 0.0);
  sim.run(0.5, nullptr);
  EXPECT_NEAR(sim.speed(), 0.3, 1e-9) << "0.6 m/s^2 for 0.5 s";
  sim.run(1.0, nullptr);
  EXPECT_NEAR(sim.speed(), 0.6, 1e-9);
  sim.setCommand(5.0, 9.0);
  sim.run(2.0, nullptr);
  EXPECT_NEAR(sim.speed(), 0.6, 1e-9) << "clamped to max_speed";
  EXPECT_NEAR(sim.turnRate(), 1.2, 1e-9) << "clamped to max_turn_rate";
}

TEST(Motion, WallStopsTheRobotAndPressesTheBumper)
{
  const World world = fixtures::emptyRoom();
  SimulatorOptions options;
  options.cameras = false;
  Simulator sim(world, RobotDescription(), Pose2D{ 8.0, 3.0, 0.0 }, options);
  sim.setCommand(0.5, 0.0);
  sim.run(8.0, nullptr);
  EXPECT_TRUE(sim.blocked());
  EXPECT_GT(sim.truePose().x, 9.6);
  EXPECT_LE(sim.truePose().x, 10.0 - 0.3 + 1e-9) << "never through the wall";
  EXPECT_TRUE(sim.readBumper(0).contact);
}

TEST(Odometry, DriftStatisticsOverALongStraightDrive)
{
  // 50 m straight at 0.5 m/s: the truth is exact, the odometry drifts by its systematic errors
  // (a heading bias from the wheel radius mismatch) plus noise that differs between seeds.
  const World world = openField();
  const RobotDescription robot;
  std::vector<double> heading_error, position_error;
  for (uint64_t seed = 1; seed <= 12; ++seed)
  {
    SimulatorOptions options;
    options.seed = seed;
    options.sonar = options.infrared = options.cameras = options.bumpers = false;
    Simulator sim(world, robot, Pose2D{}, options);
    sim.setCommand(0.5, 0.0);
    sim.run(101.0, nullptr);
    EXPECT_NEAR(sim.truePose().y, 0.0, 1e-9);
    EXPECT_NEAR(sim.truePose().theta, 0.0, 1e-9);
    heading_error.push_back(locale_core::normalizeAngle(sim.odometryPose().theta - sim.truePose().theta));
    position_error.push_back((sim.odometryPose().position() - sim.truePose().position()).norm());
  }
  const double distance = 0.5 * 101.0 - 0.5 * 0.5 * 0.5 / 0.6;  // minus the acceleration phase deficit
  const OdometryNoise& n = robot.odometry;
  const double expected_heading =
      distance * (n.right_scale_error - n.left_scale_error) / (robot.base.wheel_base * (1 + n.wheel_base_error));
  const double mean = std::accumulate(heading_error.begin(), heading_error.end(), 0.0) / heading_error.size();
  EXPECT_NEAR(mean, expected_heading, 0.02 + 0.1 * std::abs(expected_heading));
  double spread = 0.0;
  for (double h : heading_error)
    spread = std::max(spread, std::abs(h - mean));
  EXPECT_GT(spread, 1e-4) << "seeds differ: the noise is random";
  EXPECT_LT(spread, 0.1);
  for (double e : position_error)
  {
    EXPECT_GT(e, 0.1) << "50 m of odometry drifts";
    EXPECT_LT(e, 10.0);
  }
}

TEST(Simulator, SameSeedSameRunOtherSeedOtherNoise)
{
  const World world = fixtures::emptyRoom({ fixtures::box("table", 4, 2, 6, 4, 0.75, "table") });
  auto drive = [&](uint64_t seed) {
    SimulatorOptions options;
    options.seed = seed;
    Simulator sim(world, RobotDescription(), Pose2D{ 2.0, 1.5, 0.3 }, options);
    Recorder rec;
    sim.setCommand(0.3, 0.2);
    sim.run(6.0, &rec);
    return rec;
  };
  const Recorder a = drive(3), b = drive(3), c = drive(4);
  ASSERT_FALSE(a.sonar.empty());
  EXPECT_EQ(a.sonar, b.sonar);
  ASSERT_EQ(a.odometry.size(), b.odometry.size());
  EXPECT_EQ(a.odometry.back().x, b.odometry.back().x);
  EXPECT_NE(a.sonar, c.sonar);
  // Rates: 6 s of sonar groups every 0.05 s (6 transducers each), IR and bumpers at 10 Hz, 3 cameras at 10 Hz.
  EXPECT_EQ(a.sonar.size(), 120u * 6u);
  EXPECT_EQ(a.infrared_sets, 60);
  EXPECT_EQ(a.bumper_sets, 60);
  EXPECT_EQ(a.camera_frames, 180);
}

TEST(Simulator, RefusesAStartInsideAnObstacle)
{
  const World world = fixtures::emptyRoom({ fixtures::box("cabinet", 4, 2, 6, 4, 1.8, "cabinet") });
  EXPECT_THROW(Simulator(world, RobotDescription(), Pose2D{ 4.1, 3.0, 0.0 }), std::invalid_argument);
}

TEST(RobotDescription, RomeFileMatchesTheDefaults)
{
  const RobotDescription file = loadRobotDescription(std::string(LOCALE_SIM_CONFIG) + "/rome.yaml");
  const RobotDescription code;
  EXPECT_EQ(file.sonar.count, 24);
  EXPECT_EQ(file.infrared.count, 8);
  EXPECT_EQ(file.bumpers.bumpers.size(), 4u);
  EXPECT_EQ(file.cameras.cameras.size(), 3u);
  EXPECT_NEAR(file.sonar.cone, code.sonar.cone, 1e-12);
  EXPECT_NEAR(file.cameras.fov, 55.0 * M_PI / 180.0, 1e-12);
  EXPECT_THROW(loadRobotDescription("/nonexistent/robot.yaml"), std::runtime_error);
}

TEST(RobotDescription, ABrokenFileIsRefusedNamingTheFileAndKey)
{
  // Mutations of rome.yaml as a fuzzer makes them: each refusal names the file and the key.
  std::ifstream in(std::string(LOCALE_SIM_CONFIG) + "/rome.yaml");
  const std::string rome((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto refusal = [&](const std::string& from, const std::string& to) {
    std::string text = rome;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = ::testing::TempDir() + "/robot_mutated.yaml";
    std::ofstream(path) << text;
    try
    {
      loadRobotDescription(path);
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal("base: {", "base: 5\nxbase: {").find("base must be a map of keys"), std::string::npos);
  EXPECT_NE(refusal("radius: 0.3", "radius: .inf").find("base.radius must be a finite number, got .inf"),
            std::string::npos);
  EXPECT_NE(refusal("radius: 0.3", "radius: .nan").find("base.radius must be a finite number"), std::string::npos);
  EXPECT_NE(refusal("radius: 0.3", "radius: abc").find("base.radius must be a number"), std::string::npos);
  EXPECT_NE(refusal("name: rome", "name: [a, b]").find("name must be a string"), std::string::npos);
  EXPECT_NE(refusal("name: rome", "- 1\n- 2\n#").find("must be a map of sections"), std::string::npos);
  EXPECT_NE(refusal("{name: left, angle_deg: 90, arc_deg: 90}", "{name: left}").find(
                "bumpers.list[1] must be a map with name and angle_deg"),
            std::string::npos);
  EXPECT_NE(refusal("{name: right, x: 0.0, y: -0.2, yaw_deg: -90}", "{name: right, x: 0.0, y: .inf, yaw_deg: -90}")
                .find("cameras.list[1].y must be a finite number"),
            std::string::npos);
}

TEST(Simulator, SwitchesNarrowTheSonarScanAndMuteSensors)
{
  const World world = fixtures::emptyRoom();
  SimulatorOptions options;
  options.cameras = true;
  Simulator sim(world, RobotDescription(), Pose2D{ 5.0, 3.0, 0.0 }, options);
  SensorSwitches switches = sim.switches();
  EXPECT_EQ(switches.sonar_active, 24);
  switches.sonar_active = 3;  // the front transducer and its two neighbours
  switches.sonar_timeout = 4.0;
  switches.infrared = false;
  switches.vision = false;
  sim.setSwitches(switches);
  struct : SensorSink
  {
    std::vector<int> fired;
    std::vector<double> ranges;
    int infrared = 0, cameras = 0;
    void onSonar(double, const std::vector<SonarReading>& r) override
    {
      for (const auto& s : r)
      {
        fired.push_back(s.index);
        ranges.push_back(s.range);
      }
    }
    void onInfrared(double, const std::vector<InfraredReading>&) override { ++infrared; }
    void onCamera(double, const CameraImage&) override { ++cameras; }
  } sink;
  sim.run(1.0, &sink);
  ASSERT_FALSE(sink.fired.empty());
  for (int k : sink.fired)
    EXPECT_TRUE(k == 0 || k == 1 || k == 23) << k;
  for (size_t i = 0; i < sink.fired.size(); ++i)
  {
    if (sink.fired[i] == 0)
    {
      EXPECT_TRUE(std::isinf(sink.ranges[i])) << "the east wall at 4.7 m is beyond the 4 m timeout";
    }
  }
  EXPECT_EQ(sink.infrared, 0);
  EXPECT_EQ(sink.cameras, 0);
  switches.sonar_active = 25;
  EXPECT_THROW(sim.setSwitches(switches), std::invalid_argument);
}
