// sim_drive_logs: one exploration run of a locale driven in the simulator (locale_sim: drifting
// odometry, the exploration planner's route) with the simulator's planar laser, written as a
// CARMEN log (PREFIX.clf: ODOM, FLASER in the odometry frame, POS with the true pose) and as an MRPT
// rawlog (PREFIX.rawlog: CObservationOdometry and CObservation2DRangeScan): the same drive in two
// formats, for the import tests (a bag of it is made from the CARMEN log).
#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "locale_core/atomic_file.h"
#include "locale_core/command_line.h"
#include "locale_sim/exploration.h"
#include "locale_sim/robot_description.h"
#include "locale_sim/simulator.h"
#include "locale_world/world_io.h"

namespace
{
const char* kUsage =
    "usage: sim_drive_logs --world W --robot R --locale ID --out PREFIX [--run 1] [--seed 1] [--rate 5]\n"
    "                      [--beams 181] [--max-range 8] [--laser-height 0.3] [--mount 0.25]\n"
    "  writes PREFIX.clf (CARMEN) and PREFIX.rawlog (MRPT): run RUN of the locale's exploration, a laser\n"
    "  MOUNT m ahead of the centre at LASER-HEIGHT m, BEAMS beams over 180 degrees, RATE scans a second\n";

std::string g17(double v)
{
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", v);
  return b;
}
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::map<std::string, std::string> a{ { "--run", "1" },      { "--seed", "1" },           { "--rate", "5" },
                                        { "--beams", "181" },  { "--max-range", "8" },      { "--laser-height", "0.3" },
                                        { "--mount", "0.25" } };
  for (int i = 1; i + 1 < argc; i += 2)
    a[argv[i]] = argv[i + 1];
  if (argc % 2 == 0 || !a.count("--world") || !a.count("--robot") || !a.count("--locale") || !a.count("--out"))
  {
    std::cerr << kUsage;
    return 2;
  }
  try
  {
    const auto num = [&](const char* key) { return locale_core::optionNumber(key, a[key]); };
    const int beams = static_cast<int>(num("--beams"));
    const double rate = num("--rate"), max_range = num("--max-range"), height = num("--laser-height"),
                 mount = num("--mount");
    if (beams < 2 || rate <= 0 || max_range <= 0)
      throw std::invalid_argument("--beams must be >= 2, --rate and --max-range > 0");
    const locale_world::World world = locale_world::loadWorld(a["--world"]);
    const locale_world::Locale& locale = world.locale(a["--locale"]);
    const uint64_t seed = static_cast<uint64_t>(num("--seed"));
    const locale_sim::ExplorationPlan plan = locale_sim::planExploration(world, locale, static_cast<int>(num("--run")), seed);
    // The simulator's laser as a CARMEN driver reports it: noiseless here, no return at max_range.
    locale_sim::RobotDescription robot = locale_sim::loadRobotDescription(a["--robot"]);
    robot.laser.beams = beams;
    robot.laser.fov = M_PI;
    robot.laser.mount = { mount, 0.0, 0.0 };
    robot.laser.height = height;
    robot.laser.min_range = 0.0;
    robot.laser.max_range = max_range;
    robot.laser.noise = robot.laser.dropout = 0.0;
    robot.laser.no_return = max_range;
    robot.laser.period = 1.0 / rate;
    locale_sim::SimulatorOptions options;
    options.seed = seed;
    options.sonar = options.infrared = options.bumpers = options.cameras = false;
    locale_sim::Simulator sim(world, robot, plan.start, options);
    locale_sim::WaypointFollower follower(plan);

    std::ostringstream clf;
    clf << "# CARMEN Logfile: sim_drive_logs, " << world.name << ", " << locale.id << " run " << a["--run"]
        << " seed " << seed << "\nPARAM robot_frontlaser_offset " << g17(mount) << "\n";
    const std::string rawlog_path = a["--out"] + ".rawlog";
    int scans = 0;
    {
      mrpt::io::CFileGZOutputStream file(rawlog_path + ".tmp");
      auto rawlog = mrpt::serialization::archiveFrom(file);
      // Each scan written with the poses of the physics step it was taken in.
      struct Writer : locale_sim::SensorSink
      {
        std::ostringstream* clf;
        mrpt::serialization::CArchive* rawlog;
        double mount;
        int* scans;
        locale_core::Pose2D odom, truth;
        void onMotion(double, const locale_core::Pose2D& o, const locale_core::Pose2D& t, double, double) override
        {
          odom = o;
          truth = t;
        }
        void onLaser(double t, const locale_sim::LaserScan& scan) override
        {
          const locale_core::Pose2D laser_odom = odom.compose({ mount, 0.0, 0.0 });
          *clf << "ODOM " << g17(odom.x) << " " << g17(odom.y) << " " << g17(odom.theta) << " 0 0 0 " << g17(t)
               << " sim " << g17(t) << "\n";
          *clf << "FLASER " << scan.ranges.size();
          for (float r : scan.ranges)
          {
            char b[24];
            std::snprintf(b, sizeof(b), " %.9g", r);
            *clf << b;
          }
          *clf << " " << g17(laser_odom.x) << " " << g17(laser_odom.y) << " " << g17(laser_odom.theta) << " "
               << g17(odom.x) << " " << g17(odom.y) << " " << g17(odom.theta) << " " << g17(t) << " sim " << g17(t)
               << "\n";
          *clf << "POS " << g17(truth.x) << " " << g17(truth.y) << " " << g17(truth.theta) << " " << g17(t)
               << " sim " << g17(t) << "\n";

          mrpt::obs::CObservationOdometry o;
          o.odometry = mrpt::poses::CPose2D(odom.x, odom.y, odom.theta);
          o.timestamp = mrpt::Clock::fromDouble(t);
          mrpt::obs::CObservation2DRangeScan s;
          s.aperture = static_cast<float>(M_PI);
          s.rightToLeft = true;
          s.maxRange = static_cast<float>(scan.max_range);
          s.sensorPose = mrpt::poses::CPose3D(mount, 0, 0, 0, 0, 0);
          s.resizeScan(scan.ranges.size());
          for (size_t i = 0; i < scan.ranges.size(); ++i)
          {
            s.setScanRange(i, scan.ranges[i]);
            s.setScanRangeValidity(i, true);
          }
          s.timestamp = o.timestamp;
          *rawlog << o << s;
          ++*scans;
        }
      } writer;
      writer.clf = &clf;
      writer.rawlog = &rawlog;
      writer.mount = mount;
      writer.scans = &scans;
      while (!follower.done())  // the follower ends a run at its max_duration
        sim.run(1.0, &writer, &follower);
    }
    if (std::rename((rawlog_path + ".tmp").c_str(), rawlog_path.c_str()) != 0)
      throw std::runtime_error("cannot write " + rawlog_path);
    locale_core::writeTextFileAtomically(a["--out"] + ".clf", clf.str());
    std::cout << "sim_drive_logs: " << locale.id << " run " << a["--run"] << ": " << scans << " scans over "
              << sim.time() << " s; wrote " << a["--out"] << ".clf and " << rawlog_path << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "sim_drive_logs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
