// Benchmark, not a test: the same sonar readings into our HIMM grid and into MRPT's
// COccupancyGridMap2D, in one run. Prints one JSON object per line (ratio > 1: ours is better).
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "locale_core/bench_report.h"
#include "locale_core/command_line.h"
#include "locale_core/himm_metric_map.h"
#include "locale_core/sensor_models.h"

namespace
{
constexpr int kRingSize = 24;           // ROME's sonar ring, 15 degrees apart
constexpr double kRingRadius = 0.3;     // metres from the base centre
constexpr float kMaxRange = 8.0f;       // metres
constexpr double kConeDegrees = 30.0;   // a typical Polaroid transducer cone

struct Ring
{
  locale_core::Pose2D robot;
  float ranges[kRingSize];
};

constexpr int kRepetitions = 5;  // each side is timed this often on a fresh grid; the median counts

/// Median wall time of `kRepetitions` runs of `run()`, each after `reset()` (which is not timed).
template <class Reset, class Run>
double medianSeconds(Reset reset, Run run)
{
  std::vector<double> times;
  for (int i = 0; i < kRepetitions; ++i)
  {
    reset();
    const auto t0 = std::chrono::steady_clock::now();
    run();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return times[kRepetitions / 2];
}

}  // namespace

namespace
{
const char* kUsage =
    "usage: himm_insert_bench [READINGS]\n"
    "  the same sonar readings (default 1000000, 10 % without echo) into our HIMM grid, through its\n"
    "  MRPT metric-map API and into MRPT's COccupancyGridMap2D; one JSON bench line each\n";
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  const long readings = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (readings <= 0)
  {
    std::fprintf(stderr, "himm_insert_bench: READINGS must be a positive number, got '%s'\n", argv[1]);
    return 2;
  }
  const long rings_count = (readings + kRingSize - 1) / kRingSize;

  // One set of readings for everybody, 10% without echo. Robots stay within 1.5 m of the centre of
  // the 20 m grid, so no ray leaves it: MRPT would grow its grid, ours would clip.
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> position(-1.5, 1.5), heading(-M_PI, M_PI), range(0.3, 7.9), unit(0.0, 1.0);
  std::vector<Ring> rings(rings_count);
  for (Ring& r : rings)
  {
    r.robot = locale_core::Pose2D{ position(rng), position(rng), heading(rng) };
    for (float& d : r.ranges)
      d = unit(rng) < 0.1 ? kMaxRange : static_cast<float>(range(rng));
  }
  const long total = rings_count * kRingSize;

  // Ours: the ring API, one robot pose per ring as a real ring reports it.
  std::vector<locale_core::SensorMount> mounts;
  for (int k = 0; k < kRingSize; ++k)
  {
    const double a = k * (2.0 * M_PI / kRingSize);
    mounts.emplace_back(locale_core::Pose2D{ kRingRadius * std::cos(a), kRingRadius * std::sin(a), a });
  }
  locale_core::HimmGrid grid;
  const locale_core::SonarModel sonar;
  const double ours_rate = total / medianSeconds([&] { grid.clear(); },
                                                 [&] {
                                                   for (const Ring& r : rings)
                                                     sonar.insertRing(r.robot, mounts, r.ranges, kMaxRange, &grid);
                                                 });

  // The same readings as MRPT observations, built before the clock starts.
  std::vector<mrpt::obs::CObservationRange> observations(rings_count);
  std::vector<mrpt::poses::CPose3D> poses(rings_count);
  for (long i = 0; i < rings_count; ++i)
  {
    auto& obs = observations[i];
    obs.minSensorDistance = 0.1f;
    obs.maxSensorDistance = kMaxRange;
    obs.sensorConeApperture = static_cast<float>(kConeDegrees * M_PI / 180.0);
    for (int k = 0; k < kRingSize; ++k)
    {
      const double a = k * (2.0 * M_PI / kRingSize);
      mrpt::obs::CObservationRange::TMeasurement m;
      m.sensorID = static_cast<uint16_t>(k);
      m.sensorPose = mrpt::math::TPose3D(kRingRadius * std::cos(a), kRingRadius * std::sin(a), 0.0, a, 0.0, 0.0);
      m.sensedDistance = rings[i].ranges[k] >= kMaxRange ? 0.0f : rings[i].ranges[k];
      obs.sensedData.push_back(m);
    }
    poses[i] = mrpt::poses::CPose3D(rings[i].robot.x, rings[i].robot.y, 0.0, rings[i].robot.theta, 0.0, 0.0);
  }

  mrpt::maps::COccupancyGridMap2D mrpt_grid(-10.0f, 10.0f, -10.0f, 10.0f, 0.2f);
  const double mrpt_rate = total / medianSeconds([&] { mrpt_grid.clear(); },
                                                 [&] {
                                                   for (long i = 0; i < rings_count; ++i)
                                                     mrpt_grid.insertObservation(observations[i], poses[i]);
                                                 });

  // Ours again, through MRPT's own CMetricMap::insertObservation, to compare on the same API.
  locale_core::CHimmGridMap himm_map;
  const double ours_api_rate = total / medianSeconds([&] { himm_map.clear(); },
                                                     [&] {
                                                       for (long i = 0; i < rings_count; ++i)
                                                         himm_map.insertObservation(observations[i], poses[i]);
                                                     });

  int mrpt_updated = 0;  // cells MRPT moved away from the prior 0.5: proof that it really inserted
  for (unsigned y = 0; y < mrpt_grid.getSizeY(); ++y)
    for (unsigned x = 0; x < mrpt_grid.getSizeX(); ++x)
      mrpt_updated += std::abs(mrpt_grid.getCell(x, y) - 0.5f) > 1e-3f;
  std::fprintf(stderr,
               "himm_insert_bench: %ld readings (%ld rings of %d), median of %d runs each; cells sensed: ours %d, ours via MRPT API %d, "
               "MRPT grid %d\n",
               total, rings_count, kRingSize, kRepetitions, grid.countSensed(), himm_map.grid().countSensed(), mrpt_updated);
  locale_core::printBenchLine("himm_sonar_insert", ours_rate, mrpt_rate, "readings/s", "mrpt COccupancyGridMap2D, 30 deg cone");
  locale_core::printBenchLine("himm_sonar_insert_mrpt_api", ours_api_rate, mrpt_rate, "readings/s",
            "mrpt COccupancyGridMap2D, 30 deg cone (both via CMetricMap::insertObservation)");
  return 0;
}
