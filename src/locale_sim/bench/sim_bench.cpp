// Benchmark, not a test: the simulator's speed. Prints one JSON object per line (ratio > 1: ours better).
//  - sim_core_realtime_factor: simulated seconds per wall second, every sensor on (cameras too), scripted
//    exploration of four locales, against real time (1x).
//  - sonar_ring_simulation: rings of 24 transducers (30 degree cone) from the same 20,000 poses, ours in
//    the vector world against MRPT's COccupancyGridMap2D::sonarSimulator on the world rasterised at 5 cm.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/poses/CPose2D.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "locale_core/bench_report.h"
#include "locale_core/command_line.h"
#include "locale_sim/exploration.h"
#include "locale_world/world_io.h"

using namespace locale_sim;
using namespace locale_world;

namespace
{
double seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const char* kUsage = "usage: sim_bench WORLD.yaml ROBOT.yaml\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc < 3)
  {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const World world = loadWorld(argv[1]);
  const RobotDescription robot = loadRobotDescription(argv[2]);

  // 1. Real-time factor of the core with every sensor on.
  double simulated = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const char* id : { "room_eb325", "room_eb340", "door_d330", "room_eb312" })
  {
    const ExplorationPlan plan = planExploration(world, world.locale(id), 0, 1);
    Simulator sim(world, robot, plan.start);  // cameras included
    WaypointFollower follower(plan);
    SensorSink sink;  // discards: the cost of producing the data, not of consuming it
    while (!follower.done())
      sim.run(1.0, &sink, &follower);
    simulated += sim.time();
  }
  locale_core::printBenchLine("sim_core_realtime_factor", simulated / seconds(t0), 1.0, "x real time", "real time");

  // 2. Sonar rings from the same poses: ours and MRPT's grid-based sonar simulator.
  std::mt19937 rng(7);
  std::vector<Pose2D> poses;
  const Vec2 lo = world.boundsMin(), hi = world.boundsMax();
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), ua(-M_PI, M_PI);
  while (poses.size() < 20000)
  {
    const Vec2 p{ ux(rng), uy(rng) };
    bool inside = false;
    for (const Room& r : world.rooms())
      inside = inside || pointInPolygon(p, r.polygon);
    inside = inside || (p.y > 0.0 && p.y < 2.4 && p.x > 0.0 && p.x < 43.0);  // the corridor
    if (inside && world.clearance(p, 0.1, 1.0) > robot.base.radius)
      poses.push_back({ p.x, p.y, ua(rng) });
  }
  RobotDescription quiet = robot;  // noise-free, as MRPT's simulator is called here
  quiet.sonar.noise_base = quiet.sonar.noise_per_metre = quiet.sonar.dropout = quiet.sonar.multipath_probability = 0;
  SimulatorOptions options;
  options.cameras = false;
  Simulator sim(world, quiet, poses.front(), options);
  double checksum = 0.0;
  auto t1 = std::chrono::steady_clock::now();
  for (const Pose2D& p : poses)
  {
    sim.reset(p);
    for (int k = 0; k < quiet.sonar.count; ++k)
    {
      const double r = sim.fireSonar(k).range;
      checksum += std::isfinite(r) ? r : 0.0;
    }
  }
  const double ours_rate = poses.size() / seconds(t1);

  // The same world as an MRPT grid: surfaces the sonar ring sees become occupied cells.
  mrpt::maps::COccupancyGridMap2D grid(static_cast<float>(lo.x), static_cast<float>(hi.x), static_cast<float>(lo.y),
                                       static_cast<float>(hi.y), 0.05f);
  for (unsigned y = 0; y < grid.getSizeY(); ++y)
    for (unsigned x = 0; x < grid.getSizeX(); ++x)
      grid.setCell(x, y, 1.0f);  // free
  for (const Surface& s : world.surfaces())
  {
    if (s.height < quiet.sonar.height)
      continue;
    for (size_t i = 0; i + 1 < s.points.size() + (s.closed ? 1 : 0); ++i)
    {
      const Vec2 a = s.points[i], b = s.points[(i + 1) % s.points.size()];
      const int steps = static_cast<int>((b - a).norm() / 0.01) + 1;
      for (int j = 0; j <= steps; ++j)
      {
        const Vec2 p = a + (b - a) * (static_cast<double>(j) / steps);
        grid.setCell(grid.x2idx(p.x), grid.y2idx(p.y), 0.0f);  // occupied
      }
    }
  }
  mrpt::obs::CObservationRange ring;
  ring.minSensorDistance = static_cast<float>(quiet.sonar.min_range);
  ring.maxSensorDistance = static_cast<float>(quiet.sonar.max_range);
  ring.sensorConeApperture = static_cast<float>(quiet.sonar.cone);
  for (int k = 0; k < quiet.sonar.count; ++k)
  {
    mrpt::obs::CObservationRange::TMeasurement m;
    m.sensorID = static_cast<uint16_t>(k);
    const Pose2D mount = quiet.sonarMount(k);
    m.sensorPose = mrpt::math::TPose3D(mount.x, mount.y, 0.0, mount.theta, 0.0, 0.0);
    ring.sensedData.push_back(m);
  }
  double mrpt_checksum = 0.0;
  auto t2 = std::chrono::steady_clock::now();
  for (const Pose2D& p : poses)
  {
    grid.sonarSimulator(ring, mrpt::poses::CPose2D(p.x, p.y, p.theta));
    for (const auto& m : ring.sensedData)
      mrpt_checksum += m.sensedDistance;
  }
  const double mrpt_rate = poses.size() / seconds(t2);
  std::fprintf(stderr, "sim_bench: %.0f s simulated; mean sonar range over %zu rings: ours %.2f m, MRPT %.2f m\n",
               simulated, poses.size(), checksum / (poses.size() * quiet.sonar.count),
               mrpt_checksum / (poses.size() * quiet.sonar.count));
  locale_core::printBenchLine("sonar_ring_simulation", ours_rate, mrpt_rate, "rings/s",
       "mrpt COccupancyGridMap2D::sonarSimulator, 5 cm grid of the same world");
  return 0;
}
