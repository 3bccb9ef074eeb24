// The planar laser, people walking by, and the real-like visit styles with frames from the robot's path.
#include <gtest/gtest.h>

#include <cmath>

#include "locale_sim/dataset.h"
#include "locale_world/world_io.h"
#include "world_fixtures.h"

using namespace locale_sim;
using namespace locale_world;

namespace
{
const World& floor3()
{
  static const World world = loadWorld(std::string(LOCALE_SIM_MAPS) + "/eb_floor3.world.yaml");
  return world;
}

/// The empty test room with a window in its east wall between y = 1 and y = 5.
World roomWithWindow()
{
  World plain = fixtures::emptyRoom();
  std::vector<Surface> surfaces = plain.surfaces();
  for (Surface& s : surfaces)
    if (s.id == "rest")  // (10, 0) -> (10, 6) -> (0, 6) -> (0, 0): the east wall is its first 6 m
      s.windows = { { 1.0, 5.0 } };
  return World("window room", surfaces, plain.rooms(), plain.doorways());
}

RobotDescription exactLaser()
{
  RobotDescription robot;
  robot.laser.beams = 181;
  robot.laser.noise = robot.laser.dropout = 0.0;
  robot.laser.no_return = robot.laser.max_range;
  return robot;
}

struct LaserRecorder : SensorSink
{
  std::vector<std::pair<double, LaserScan>> scans;
  void onLaser(double time, const LaserScan& scan) override { scans.emplace_back(time, scan); }
};

/// A pose in the locale frame.
Pose2D inFrame(const Locale& locale, const Vec2& p)
{
  return locale.frame.inverse().compose(Pose2D{ p.x, p.y, 0.0 });
}
}  // namespace

TEST(Laser, RangesToWallsAndNoReturnThroughAWindow)
{
  const World world = roomWithWindow();
  RobotDescription robot = exactLaser();
  Simulator sim(world, robot, Pose2D{ 7.0, 3.0, 0.0 }, SimulatorOptions());
  LaserScan scan = sim.fireLaser();
  ASSERT_EQ(scan.ranges.size(), 181u);
  EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-12);
  EXPECT_NEAR(scan.angle_increment, M_PI / 180, 1e-12);
  EXPECT_FLOAT_EQ(scan.ranges[90], 30.0f) << "straight ahead through the window: no return, written as max_range";
  EXPECT_NEAR(scan.ranges[180], 3.0, 1e-5) << "to the left, the north wall 3 m away";
  EXPECT_NEAR(scan.ranges[0], 3.0, 1e-5) << "to the right, the south wall";
  Simulator at_door(world, robot, Pose2D{ 5.0 - 0.25, 3.0, 0.0 }, SimulatorOptions());
  EXPECT_FLOAT_EQ(at_door.fireLaser().ranges[0], 30.0f) << "out through the open doorway";

  robot.laser.sees_through_windows = false;
  robot.laser.no_return = std::numeric_limits<double>::infinity();
  Simulator opaque(world, robot, Pose2D{ 7.0, 3.0, 0.0 }, SimulatorOptions());
  scan = opaque.fireLaser();
  EXPECT_NEAR(scan.ranges[90], 10.0 - 7.25, 1e-5) << "a laser that does not see through glass";

  robot.laser.max_range = 2.0;
  Simulator short_range(world, robot, Pose2D{ 7.0, 3.0, 0.0 }, SimulatorOptions());
  scan = short_range.fireLaser();
  EXPECT_TRUE(std::isinf(scan.ranges[90])) << "beyond max_range: the no_return value, here +Inf (REP-117)";
}

TEST(Laser, FieldsOfView)
{
  RobotDescription robot = exactLaser();
  robot.laser.fov = 1.5 * M_PI;  // 270 degrees, a Hokuyo
  robot.laser.beams = 1081;
  EXPECT_NEAR(robot.laser.bearing(0), -0.75 * M_PI, 1e-12);
  EXPECT_NEAR(robot.laser.bearing(1080), 0.75 * M_PI, 1e-12);
  robot.laser.fov = 2.0 * M_PI;  // a full circle: no beam twice
  robot.laser.beams = 360;
  EXPECT_NEAR(robot.laser.increment(), M_PI / 180, 1e-12);
  EXPECT_NEAR(robot.laser.bearing(359), M_PI - M_PI / 180, 1e-12);
  const World world = fixtures::emptyRoom();
  Simulator sim(world, robot, Pose2D{ 7.0, 3.0, 0.0 }, SimulatorOptions());
  const LaserScan scan = sim.fireLaser();
  ASSERT_EQ(scan.ranges.size(), 360u);
  EXPECT_NEAR(scan.ranges[0], 7.25, 1e-5) << "beam 0 looks straight back, at the west wall";
  EXPECT_NEAR(scan.ranges[180], 10.0 - 7.25, 1e-5) << "beam 180 straight ahead";
}

TEST(Laser, ScansAtItsRateOnlyWhenTheRobotHasOne)
{
  const World world = fixtures::emptyRoom();
  LaserRecorder none, some;
  Simulator plain(world, RobotDescription(), Pose2D{ 5.0, 3.0, 0.0 }, SimulatorOptions());
  plain.run(2.0, &none);
  EXPECT_TRUE(none.scans.empty());
  Simulator laser(world, exactLaser(), Pose2D{ 5.0, 3.0, 0.0 }, SimulatorOptions());
  laser.run(2.0, &some);
  EXPECT_EQ(some.scans.size(), 10u) << "5 scans a second";
}

TEST(Laser, PeopleWalkAndShortenBeams)
{
  const World world = fixtures::emptyRoom();
  SimulatorOptions with_people;
  with_people.people = 4;
  with_people.people_centre = { 5.0, 3.0 };
  with_people.people_radius = 4.0;
  Simulator busy(world, exactLaser(), Pose2D{ 2.0, 3.0, 0.0 }, with_people);
  Simulator empty(world, exactLaser(), Pose2D{ 2.0, 3.0, 0.0 }, SimulatorOptions());
  ASSERT_EQ(busy.people().size(), 4u);
  const Vec2 first = busy.people()[0].position;
  LaserRecorder a, b;
  busy.run(10.0, &a);
  empty.run(10.0, &b);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  int shorter = 0, longer = 0;
  for (size_t k = 0; k < a.scans.size(); ++k)
    for (size_t i = 0; i < a.scans[k].second.ranges.size(); ++i)
    {
      const float with = a.scans[k].second.ranges[i], without = b.scans[k].second.ranges[i];
      shorter += with < without - 1e-4f;
      longer += with > without + 1e-4f;
    }
  EXPECT_GT(shorter, 20) << "people stand in front of the walls";
  EXPECT_EQ(longer, 0) << "a person never lengthens a beam";
  EXPECT_GT((busy.people()[0].position - first).norm(), 0.1) << "they walk";
  for (const Person& p : busy.people())
  {
    EXPECT_GE(world.clearance(p.position, 0.05, 1.0), 0.3) << "people walk in free space";
    EXPECT_GE((p.position - busy.truePose().position()).norm(), 0.7) << "and keep off the robot";
  }
  EXPECT_THROW(Simulator(world, exactLaser(), Pose2D{ 2.0, 3.0, 0.0 }, [] {
                 SimulatorOptions o;
                 o.people = -1;
                 return o;
               }()),
               std::invalid_argument);
}

TEST(Visits, APassGoesThroughTheDoorwayInwardOnEvenRunsOutwardOnOdd)
{
  ExplorationOptions options;
  options.door_visit = VisitStyle::kPass;
  options.frame_from_path = true;
  for (const Locale& locale : floor3().locales())
  {
    if (locale.type != LocaleType::kDoor)
      continue;
    for (int run = 0; run < 4; ++run)
    {
      const ExplorationPlan plan = planExploration(floor3(), locale, run, 1, options);
      const double start_y = inFrame(locale, plan.start.position()).y;
      const double end_y = inFrame(locale, plan.waypoints.back()).y;
      const bool inward = run % 2 == 0;
      EXPECT_LT(inward ? start_y : end_y, -0.5) << locale.id << " run " << run << ": from (or to) the corridor";
      EXPECT_GT(inward ? end_y : start_y, 1.0) << locale.id << " run " << run << ": into (or from) the room";
      // The frame from the path: y along the direction of travel, so 180 degrees turned when leaving.
      EXPECT_LT(std::abs(locale_core::normalizeAngle(plan.map_error.theta - (inward ? 0.0 : M_PI))), 0.3)
          << locale.id << " run " << run;
      EXPECT_LT(std::hypot(plan.map_error.x, plan.map_error.y), 0.6) << locale.id << " run " << run;
    }
  }
}

TEST(Visits, APartialRoomVisitGoesAFewMetresInAndLeaves)
{
  ExplorationOptions options;
  options.room_visit = VisitStyle::kPartial;
  for (const Locale& locale : floor3().locales())
  {
    if (locale.type != LocaleType::kRoom)
      continue;
    for (int run = 0; run < 3; ++run)
    {
      const ExplorationPlan plan = planExploration(floor3(), locale, run, 1, options);
      EXPECT_LT(inFrame(locale, plan.start.position()).y, 0.0) << locale.id << ": starts in the corridor";
      EXPECT_LT(inFrame(locale, plan.waypoints.back()).y, 0.0) << locale.id << ": ends in the corridor";
      double deepest = 0.0;
      for (const Vec2& p : plan.waypoints)
      {
        deepest = std::max(deepest, inFrame(locale, p).y);
        EXPECT_LE(inFrame(locale, p).y, options.partial_depth_max + 0.75) << locale.id << ": a few metres in";
      }
      EXPECT_GT(deepest, 1.0) << locale.id << " run " << run << ": it went in";
    }
  }
}

TEST(Visits, ACorridorRunPassesTheDoorwayWithoutEntering)
{
  ExplorationOptions options;
  options.door_visit = VisitStyle::kCorridor;
  options.frame_from_path = true;
  const Locale& locale = floor3().locale("door_d330");
  for (int run = 0; run < 2; ++run)
  {
    const ExplorationPlan plan = planExploration(floor3(), locale, run, 1, options);
    for (const Vec2& p : plan.waypoints)
      EXPECT_LT(inFrame(locale, p).y, -0.3);
    const double travel = inFrame(locale, plan.waypoints.back()).x - inFrame(locale, plan.start.position()).x;
    EXPECT_GT(run % 2 == 0 ? travel : -travel, 3.0) << "eastward on even runs, westward on odd";
  }
}

TEST(Visits, StylesThatDoNotFitTheLocaleAreRefused)
{
  ExplorationOptions options;
  options.room_visit = VisitStyle::kPass;
  EXPECT_THROW(options.validate(), std::invalid_argument);
  options = ExplorationOptions();
  options.door_visit = VisitStyle::kPartial;
  EXPECT_THROW(planExploration(floor3(), floor3().locale("door_d330"), 0, 1, options), std::invalid_argument);
  EXPECT_EQ(visitStyleFromName("pass"), VisitStyle::kPass);
  try
  {
    visitStyleFromName("wander");
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("wander"), std::string::npos);
  }
}

TEST(RealLikeDataset, RecordsTheLaserMapOnly)
{
  const RobotDescription robot = loadRobotDescription(std::string(LOCALE_SIM_CONFIG) + "/rome_front_laser.yaml");
  EXPECT_EQ(robot.laser.beams, 181);
  EXPECT_FLOAT_EQ(static_cast<float>(robot.laser.no_return), 30.0f);
  EXPECT_EQ(robot.sonar.count, 24) << "the rest is the ROME's";
  const std::vector<std::string> all{ "sonar", "infrared", "bumper", "vision", "laser" };
  EXPECT_EQ(datasetSensors(robot), all);
  DatasetOptions options;
  applyRealLike(&options);
  EXPECT_EQ(options.sensors, std::vector<std::string>{ "laser" });
  EXPECT_EQ(options.exploration.room_visit, VisitStyle::kPartial);
  EXPECT_EQ(options.exploration.door_visit, VisitStyle::kPass);
  EXPECT_TRUE(options.exploration.frame_from_path);
  EXPECT_DOUBLE_EQ(options.room_grid.origin_y, options.door_grid.origin_y) << "a room's grid centred on its doorway";
  options.people = 2;
  for (const char* id : { "room_eb330", "door_d330" })
  {
    locale_core::DatasetIndexRow record;
    const auto grids = mapLocaleRun(floor3(), robot, floor3().locale(id), 1, options, &record);
    ASSERT_EQ(grids.size(), 1u) << id;
    EXPECT_EQ(grids[0].sensor, "laser");
    EXPECT_GT(record.cells[0].second, 1000) << id << ": a laser sees the room and, through the door, the corridor";
    // The corridor's far side (2.4 m before EB 330's doorway) and EB 325 through the doorway across it.
    const locale_core::HimmGrid& grid = grids[0].grid;
    int across = 0;
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x)
      {
        double cx = 0.0, cy = 0.0;
        grid.cellCentre(locale_core::CellIndex{ x, y }, &cx, &cy);
        across += cy < -2.6 && grid.at(x, y) > 0;
      }
    EXPECT_GT(across, 20) << id << ": cells sensed across the corridor";
  }
  options.sensors = { "sonar", "lidar" };
  try
  {
    options.validate(robot);
    FAIL();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("'lidar'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(options.validate(RobotDescription()), std::invalid_argument);
}

TEST(RobotDescription, BadLaserFieldsAreRefused)
{
  RobotDescription robot;
  robot.laser.beams = 1;
  EXPECT_THROW(robot.validate(), std::invalid_argument);
  robot.laser.beams = 181;
  robot.laser.fov = 7.0;
  EXPECT_THROW(robot.validate(), std::invalid_argument);
  robot.laser.fov = M_PI;
  robot.laser.no_return = std::nan("");
  EXPECT_THROW(robot.validate(), std::invalid_argument);
  robot.laser.no_return = 0.0;
  EXPECT_NO_THROW(robot.validate());
}
