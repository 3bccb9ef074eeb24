#include "locale_sim/dataset.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "locale_core/dataset_index.h"
#include "locale_core/grid_builder.h"
#include "locale_core/parallel.h"

namespace locale_sim
{
namespace
{
/// The grids of a run, in the order of the saved frames: sonar, IR, bumper and laser as the mapper's plugins
/// configure them, and the vision map (lateral-motion vision: HIMM along each line of sight).
std::vector<locale_core::SensorGridSpec> datasetGrids(const std::vector<std::string>& sensors,
                                                      const locale_core::HimmUpdateRules& rules,
                                                      const locale_core::RangeLimits& laser_limits)
{
  std::vector<locale_core::SensorGridSpec> specs;
  for (const std::string& name : sensors)
  {
    locale_core::SensorGridSpec spec;
    spec.name = name;
    spec.model = name == "infrared" ? locale_core::SensorModelKind::kProximity :
                 name == "bumper"   ? locale_core::SensorModelKind::kContact :
                                      locale_core::SensorModelKind::kRange;
    spec.rules = rules;
    if (name == "laser")
      spec.limits = laser_limits;
    specs.push_back(spec);
  }
  return specs;
}

std::vector<std::string> recordedSensors(const RobotDescription& robot, const DatasetOptions& options)
{
  return options.sensors.empty() ? datasetSensors(robot) : options.sensors;
}

/// Places every reading in the run's map frame through the odometry, as the robot itself would, and
/// converts it as a sensor message carries it (ranges as float, REP-117), so the node path gives the same
/// cells.
class HimmRecorder : public SensorSink
{
public:
  HimmRecorder(const RobotDescription& robot, const Pose2D& map_frame, const locale_core::GridGeometry& geometry,
               const DatasetOptions& options)
    : robot_(robot)
    , ground_truth_(options.map_with_ground_truth)
    , map_inverse_(map_frame.inverse())
    , grids_(datasetGrids(recordedSensors(robot, options), options.rules, options.laser_limits), geometry)
    , lmv_(options.lmv)
  {
    sonar_ = grids_.indexOf("sonar");
    infrared_ = grids_.indexOf("infrared");
    bumper_ = grids_.indexOf("bumper");
    vision_ = grids_.indexOf("vision");
    laser_ = grids_.indexOf("laser");
    const locale_vision::LmvOptions& lmv = options.lmv;
    const bool forward_motion_vision = options.forward_motion_vision;
    const auto camera = locale_vision::CameraModel::fromFieldOfView(robot.cameras.width, robot.cameras.fov);
    locale_vision::FmvOptions fmv;
    fmv.tracking = lmv;
    for (size_t k = 0; k < robot.cameras.cameras.size(); ++k)
    {
      epis_.emplace_back(camera, lmv);
      fmvs_.emplace_back(camera, fmv);
      use_fmv_.push_back(!looksSideways(robot.cameras.cameras[k].mount) && forward_motion_vision);
    }
  }

  void onMotion(double time, const Pose2D& odometry, const Pose2D& truth, double speed, double) override
  {
    odometry_ = ground_truth_ ? truth : odometry;
    speed_ = speed;
    history_.emplace_back(time, odometry_);
    while (history_.size() > 1000)  // 10 s at 100 Hz: longer than any EPI window
      history_.pop_front();
  }

  void onCamera(double time, const CameraImage& image) override
  {
    if (vision_ < 0)
      return;
    const Pose2D mount = robot_.cameras.cameras[image.index].mount;
    // The camera's velocity to its own left when the robot drives forward at `speed`.
    const double lateral_velocity = -speed_ * std::sin(mount.theta);
    const auto row = locale_vision::averageScanlines(image.pixels.data(), image.width, image.height, image.width,
                                                     lmv_.scanline_rows);
    const double heading = odometry_.theta + mount.theta;
    const auto points = use_fmv_[image.index]
                            ? fmvs_[image.index].addRow(time, row, speed_ * std::cos(mount.theta), heading)
                            : epis_[image.index].addRow(time, row, lateral_velocity, heading);
    for (const auto& p : points)
      grids_.insert(vision_, map_inverse_.compose(odometryAt(p.time).compose(mount)),
                    locale_core::lineOfSight(p.depth, p.lateral, lmv_.min_depth));
  }

  void onSonar(double, const std::vector<SonarReading>& readings) override
  {
    if (sonar_ < 0)
      return;
    for (const auto& r : readings)
      grids_.insert(sonar_, map_inverse_.compose(odometry_.compose(robot_.sonarMount(r.index))),
                    locale_core::rangeReading(static_cast<float>(r.range), static_cast<float>(robot_.sonar.min_range),
                                              static_cast<float>(robot_.sonar.max_range)));
  }

  void onInfrared(double, const std::vector<InfraredReading>& readings) override
  {
    if (infrared_ < 0)
      return;
    for (const auto& r : readings)
      grids_.insert(infrared_, map_inverse_.compose(odometry_.compose(robot_.infraredMount(r.index))),
                    locale_core::proximityReading(r.detected, static_cast<float>(robot_.infrared.min_range),
                                                  static_cast<float>(robot_.infrared.max_range)));
  }

  void onBumpers(double, const std::vector<BumperReading>& readings) override
  {
    if (bumper_ < 0)
      return;
    for (const auto& r : readings)
      grids_.insert(bumper_, map_inverse_.compose(odometry_.compose(robot_.bumperMount(r.index))),
                    locale_core::contactReading(r.contact));
  }

  void onLaser(double, const LaserScan& scan) override
  {
    if (laser_ < 0)
      return;
    const LaserDescription& l = robot_.laser;
    const Pose2D sensor = map_inverse_.compose(odometry_.compose(l.mount));
    for (size_t i = 0; i < scan.ranges.size(); ++i)
    {
      // The driver's no-return value, known from its configuration, is no return (REP-117 +Inf).
      const float range = scan.ranges[i] == static_cast<float>(l.no_return) ? std::numeric_limits<float>::infinity()
                                                                            : scan.ranges[i];
      grids_.insert(laser_, sensor,
                    locale_core::rangeReading(range, static_cast<float>(scan.min_range),
                                              static_cast<float>(scan.max_range),
                                              scan.angle_min + static_cast<double>(i) * scan.angle_increment));
    }
  }

  std::vector<locale_core::SensorGrid> grids() const { return grids_.grids(); }

private:
  int sonar_ = -1, infrared_ = -1, bumper_ = -1, vision_ = -1, laser_ = -1;

  /// The odometry at an earlier physics step (camera rows refer back to when they were taken).
  Pose2D odometryAt(double time) const
  {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->first <= time + 1e-9)
        return it->second;
    return history_.empty() ? odometry_ : history_.front().second;
  }

  const RobotDescription& robot_;
  bool ground_truth_;
  Pose2D map_inverse_, odometry_;
  double speed_ = 0.0;
  std::deque<std::pair<double, Pose2D>> history_;
  locale_core::LocaleGridBuilder grids_;
  locale_vision::LmvOptions lmv_;
  std::vector<locale_vision::LateralMotionEpi> epis_;
  std::vector<locale_vision::ForwardMotionEpi> fmvs_;
  std::vector<bool> use_fmv_;
};
}  // namespace

const std::vector<std::string>& datasetSensors()
{
  static const std::vector<std::string> sensors{ "sonar", "infrared", "bumper", "vision" };
  return sensors;
}

std::vector<std::string> datasetSensors(const RobotDescription& robot)
{
  std::vector<std::string> sensors{ "sonar" };
  if (robot.infrared.count > 0)
    sensors.push_back("infrared");
  if (!robot.bumpers.bumpers.empty())
    sensors.push_back("bumper");
  if (!sideCameras(robot).empty())
    sensors.push_back("vision");
  if (robot.laser.present())
    sensors.push_back("laser");
  return sensors;
}

void applyRealLike(DatasetOptions* options)
{
  options->sensors = { "laser" };
  options->exploration.room_visit = VisitStyle::kPartial;
  options->exploration.door_visit = VisitStyle::kPass;
  options->exploration.frame_from_path = true;
  options->people = 3;
  // A laser sees through the doorway across the corridor, where look-alike rooms differ: the room's
  // grid centred on its doorway, as a doorway's (rooms reach 10 m in).
  options->room_grid.origin_y = options->door_grid.origin_y;
}

void DatasetOptions::validate(const RobotDescription& robot) const
{
  const std::vector<std::string> available = datasetSensors(robot);
  for (const std::string& name : sensors)
    if (std::find(available.begin(), available.end(), name) == available.end())
    {
      std::string known;
      for (const std::string& a : available)
        known += (known.empty() ? "" : ", ") + a;
      throw std::invalid_argument("robot '" + robot.name + "' cannot record a '" + name + "' map (it has: " + known +
                                  ")");
    }
  if (people < 0)
    throw std::invalid_argument("people must be >= 0");
  laser_limits.validate();
  exploration.validate();
}

bool looksSideways(const Pose2D& mount)
{
  return std::abs(std::abs(mount.theta) - M_PI / 2) < M_PI / 6;
}

std::vector<int> sideCameras(const RobotDescription& robot)
{
  std::vector<int> side;
  for (size_t k = 0; k < robot.cameras.cameras.size(); ++k)
    if (looksSideways(robot.cameras.cameras[k].mount))
      side.push_back(static_cast<int>(k));
  return side;
}

SimulatorOptions runSimulatorOptions(const World& world, const RobotDescription& robot, const Locale& locale, int run,
                                     uint64_t dataset_seed)
{
  const auto& all = world.locales();
  const auto position = std::find_if(all.begin(), all.end(), [&](const Locale& l) { return l.id == locale.id; });
  if (position == all.end())
    throw std::invalid_argument("locale '" + locale.id + "' is not a locale of world '" + world.name + "'");
  SimulatorOptions options;
  options.seed = dataset_seed * 1000003u + static_cast<uint64_t>(run) * 7919u +
                 static_cast<uint64_t>(position - all.begin());
  options.camera_mask = 0;
  for (int k : sideCameras(robot))
    options.camera_mask |= 1u << k;
  options.cameras = options.camera_mask != 0;
  return options;
}

const locale_core::GridGeometry& gridFor(const Locale& locale, const DatasetOptions& options)
{
  return locale.type == LocaleType::kDoor ? options.door_grid : options.room_grid;
}

std::vector<locale_core::SensorGrid> mapLocaleRun(const World& world, const RobotDescription& robot,
                                                  const Locale& locale, int run, const DatasetOptions& options,
                                                  locale_core::DatasetIndexRow* record)
{
  const ExplorationPlan plan = planExploration(world, locale, run, options.seed, options.exploration);
  SimulatorOptions sim_options = runSimulatorOptions(world, robot, locale, run, options.seed);
  if (options.forward_motion_vision)
    sim_options.camera_mask = ~0u;  // the forward camera too
  // Sensors whose map is not recorded are not simulated (each has its own noise stream: no other changes).
  const std::vector<std::string> recorded = recordedSensors(robot, options);
  const auto records = [&](const char* name) {
    return std::find(recorded.begin(), recorded.end(), name) != recorded.end();
  };
  sim_options.sonar = records("sonar");
  sim_options.infrared = records("infrared");
  sim_options.bumpers = records("bumper");
  sim_options.cameras = sim_options.cameras && records("vision");
  sim_options.laser = records("laser");
  sim_options.people = options.people;
  sim_options.people_centre = locale.frame.position();
  Simulator sim(world, robot, plan.start, sim_options);
  WaypointFollower follower(plan, options.exploration.max_duration);
  HimmRecorder recorder(robot, plan.map_frame, gridFor(locale, options), options);
  // Whole seconds until the follower is done: the run ends at follower.runEnd().
  while (!follower.done())
    sim.run(1.0, &recorder, &follower);

  const std::string name = locale.id + "_run" + (run < 10 ? "0" : "") + std::to_string(run);
  *record = locale_core::DatasetIndexRow();
  record->locale_id = locale.id;
  record->locale_name = locale.name;
  record->locale_type = locale.type == LocaleType::kDoor ? "door" : "room";
  record->run = run;
  record->seed = sim_options.seed;
  record->path_length = follower.pathLength();
  record->duration = sim.time();
  record->map_error = plan.map_error;
  record->map_name = locale.id + "/" + name;
  auto grids = recorder.grids();
  const Pose2D to_locale = locale.frame.inverse();
  record->route.push_back(to_locale.compose(plan.start).position());
  for (const Vec2& p : plan.waypoints)
    record->route.push_back(to_locale.compose(Pose2D{ p.x, p.y, 0.0 }).position());
  for (const auto& g : grids)
    record->cells.emplace_back(g.sensor, g.grid.countSensed());
  return grids;
}

std::vector<locale_core::DatasetIndexRow> buildDataset(const World& world, const RobotDescription& robot,
                                                      const std::string& out_dir, const DatasetOptions& options,
                                                      const std::function<void(int, int)>& progress,
                                                      std::vector<std::string>* skipped)
{
  if (options.runs < 1 || options.jobs < 1)
    throw std::invalid_argument("runs and jobs must be >= 1");
  options.validate(robot);
  std::vector<const Locale*> locales;
  if (options.locales.empty())
    for (const Locale& l : world.locales())
      locales.push_back(&l);
  else
    for (const std::string& id : options.locales)
      locales.push_back(&world.locale(id));  // throws for an unknown locale, naming it

  struct Job
  {
    const Locale* locale;
    int run;
  };
  std::vector<Job> jobs;
  for (const Locale* l : locales)
    for (int r = 0; r < options.runs; ++r)
      jobs.push_back({ l, r });
  std::vector<locale_core::DatasetIndexRow> records(jobs.size());
  std::vector<char> built(jobs.size(), 0);
  std::atomic<int> done{ 0 };
  std::mutex skipped_mutex, progress_mutex;
  locale_core::parallelFor(
      static_cast<int>(jobs.size()),
      [&](int j, bool) {
        std::vector<locale_core::SensorGrid> grids;
        try
        {
          grids = mapLocaleRun(world, robot, *jobs[j].locale, jobs[j].run, options, &records[j]);
        }
        catch (const std::runtime_error& e)
        {
          if (!options.skip_unexplorable)
            throw;
          std::lock_guard<std::mutex> lock(skipped_mutex);
          if (skipped)
            skipped->push_back(e.what());
        }
        if (!grids.empty())
        {
          const std::string& name = records[j].map_name;
          locale_core::saveLocaleMaps(out_dir + "/" + jobs[j].locale->id, name.substr(name.find('/') + 1), grids);
          built[j] = 1;
        }
        const int finished = ++done;
        if (progress)
        {
          std::lock_guard<std::mutex> lock(progress_mutex);
          progress(finished, static_cast<int>(jobs.size()));
        }
      },
      options.jobs);

  // The index, written last and atomically: a crashed build leaves no index pointing at missing maps.
  std::vector<locale_core::DatasetIndexRow> kept;
  for (size_t j = 0; j < records.size(); ++j)
    if (built[j])
      kept.push_back(records[j]);
  locale_core::writeDatasetIndex(out_dir + "/index.csv", kept);
  return kept;
}

}  // namespace locale_sim
