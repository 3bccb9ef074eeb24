#include "locale_sim/dataset.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <iomanip>
#include <limits>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "locale_core/atomic_file.h"

namespace locale_sim
{
namespace
{
locale_core::Pose2D toCore(const Pose& p)
{
  return { p.x, p.y, p.theta };
}

/// Places every reading in the run's map frame through the odometry, as the robot itself would.
class HimmRecorder : public SensorSink
{
public:
  HimmRecorder(const RobotDescription& robot, const Pose& map_frame, const locale_core::GridGeometry& geometry,
               const locale_core::HimmUpdateRules& rules, const locale_vision::LmvOptions& lmv, bool ground_truth,
               bool forward_motion_vision)
    : robot_(robot)
    , ground_truth_(ground_truth)
    , map_inverse_(map_frame.inverse())
    , sonar_(rules)
    , sonar_grid_(geometry)
    , infrared_grid_(geometry)
    , bumper_grid_(geometry)
    , vision_grid_(geometry)
    , lmv_(lmv)
  {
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

  void onMotion(double time, const Pose& odometry, const Pose& truth, double speed, double) override
  {
    odometry_ = ground_truth_ ? truth : odometry;
    speed_ = speed;
    history_.emplace_back(time, odometry_);
    while (history_.size() > 1000)  // 10 s at 100 Hz: longer than any EPI window
      history_.pop_front();
  }

  void onCamera(double time, const CameraImage& image) override
  {
    const Pose mount = robot_.cameras.cameras[image.index].mount;
    // The camera's velocity to its own left when the robot drives forward at `speed`.
    const double lateral_velocity = -speed_ * std::sin(mount.theta);
    const auto row = locale_vision::averageScanlines(image.pixels.data(), image.width, image.height, image.width,
                                                     lmv_.scanline_rows);
    const double heading = odometry_.theta + mount.theta;
    const auto points = use_fmv_[image.index]
                            ? fmvs_[image.index].addRow(time, row, speed_ * std::cos(mount.theta), heading)
                            : epis_[image.index].addRow(time, row, lateral_velocity, heading);
    for (const auto& p : points)
    {
      const Pose camera = map_inverse_.compose(odometryAt(p.time).compose(mount));
      const double bearing = std::atan2(p.lateral, p.depth), distance = std::hypot(p.depth, p.lateral);
      // HIMM along the line of sight: +3 at the located edge, -1 from the optical centre to it.
      sonar_.insert(locale_core::RangeReading{ { camera.x, camera.y, camera.theta + bearing }, distance,
                                               std::numeric_limits<double>::infinity() },
                    &vision_grid_);
    }
  }

  void onSonar(double, const std::vector<SonarReading>& readings) override
  {
    for (const auto& r : readings)
    {
      const Pose sensor = map_inverse_.compose(odometry_.compose(robot_.sonarMount(r.index)));
      // As a sensor_msgs/Range carries them: float, so the node path gives the same cells.
      sonar_.insert(locale_core::RangeReading{ toCore(sensor), static_cast<float>(r.range),
                                               static_cast<float>(robot_.sonar.max_range) },
                    &sonar_grid_);
    }
  }

  void onInfrared(double, const std::vector<InfraredReading>& readings) override
  {
    for (const auto& r : readings)
    {
      const Pose sensor = map_inverse_.compose(odometry_.compose(robot_.infraredMount(r.index)));
      infrared_.insert(locale_core::ProximityReading{ toCore(sensor), r.detected,
                                                      static_cast<float>(robot_.infrared.min_range),
                                                      static_cast<float>(robot_.infrared.max_range) },
                       &infrared_grid_);
    }
  }

  void onBumpers(double, const std::vector<BumperReading>& readings) override
  {
    for (const auto& r : readings)
    {
      const Pose contact = map_inverse_.compose(odometry_.compose(robot_.bumperMount(r.index)));
      bumper_.insert(locale_core::ContactReading{ toCore(contact), r.contact }, &bumper_grid_);
    }
  }

  std::vector<locale_core::SensorGrid> grids() const
  {
    return { { "sonar", sonar_grid_ }, { "infrared", infrared_grid_ }, { "bumper", bumper_grid_ },
             { "vision", vision_grid_ } };
  }

private:
  /// The odometry at an earlier physics step (camera rows refer back to when they were taken).
  Pose odometryAt(double time) const
  {
    for (auto it = history_.rbegin(); it != history_.rend(); ++it)
      if (it->first <= time + 1e-9)
        return it->second;
    return history_.empty() ? odometry_ : history_.front().second;
  }

  const RobotDescription& robot_;
  bool ground_truth_;
  Pose map_inverse_, odometry_;
  double speed_ = 0.0;
  std::deque<std::pair<double, Pose>> history_;
  locale_core::SonarModel sonar_;
  locale_core::InfraredModel infrared_;
  locale_core::BumperModel bumper_;
  locale_core::HimmGrid sonar_grid_, infrared_grid_, bumper_grid_, vision_grid_;
  locale_vision::LmvOptions lmv_;
  std::vector<locale_vision::LateralMotionEpi> epis_;
  std::vector<locale_vision::ForwardMotionEpi> fmvs_;
  std::vector<bool> use_fmv_;
};

std::string csvField(const std::string& s)
{
  return s.find_first_of(",\"") == std::string::npos ? s : "\"" + s + "\"";
}
}  // namespace

std::string routeField(const std::vector<Vec2>& route)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  for (size_t i = 0; i < route.size(); ++i)
    out << (i ? ";" : "") << route[i].x << " " << route[i].y;
  return out.str();
}

const std::vector<std::string>& datasetSensors()
{
  static const std::vector<std::string> sensors{ "sonar", "infrared", "bumper", "vision" };
  return sensors;
}

bool looksSideways(const Pose& mount)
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
                                                  RunRecord* record)
{
  const ExplorationPlan plan = planExploration(world, locale, run, options.seed, options.exploration);
  SimulatorOptions sim_options = runSimulatorOptions(world, robot, locale, run, options.seed);
  if (options.forward_motion_vision)
    sim_options.camera_mask = ~0u;  // the forward camera too
  Simulator sim(world, robot, plan.start, sim_options);
  WaypointFollower follower(plan, options.exploration.max_duration);
  HimmRecorder recorder(robot, plan.map_frame, gridFor(locale, options), options.rules, options.lmv,
                        options.map_with_ground_truth, options.forward_motion_vision);
  // Whole seconds until the follower is done: the run ends at follower.runEnd().
  while (!follower.done())
    sim.run(1.0, &recorder, &follower);

  record->locale_id = locale.id;
  record->locale_name = locale.name;
  record->locale_type = locale.type == LocaleType::kDoor ? "door" : "room";
  record->run = run;
  record->seed = sim_options.seed;
  record->path_length = follower.pathLength();
  record->duration = sim.time();
  record->map_error = plan.map_error;
  record->map_name = locale.id + "_run" + (run < 10 ? "0" : "") + std::to_string(run);
  auto grids = recorder.grids();
  record->route.clear();
  const Pose to_locale = locale.frame.inverse();
  record->route.push_back(to_locale.compose(plan.start).position());
  for (const Vec2& p : plan.waypoints)
    record->route.push_back(to_locale.compose(Pose{ p.x, p.y, 0.0 }).position());
  record->cells_sensed.clear();
  for (const auto& g : grids)
    record->cells_sensed.push_back(g.grid.countSensed());
  return grids;
}

std::vector<RunRecord> buildDataset(const World& world, const RobotDescription& robot, const std::string& out_dir,
                                    const DatasetOptions& options, const std::function<void(int, int)>& progress,
                                    std::vector<std::string>* skipped)
{
  if (options.runs < 1 || options.jobs < 1)
    throw std::invalid_argument("runs and jobs must be >= 1");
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
  std::vector<RunRecord> records(jobs.size());
  std::vector<bool> built(jobs.size(), false);
  std::atomic<size_t> next{ 0 };
  std::atomic<int> done{ 0 };
  std::mutex error_mutex, progress_mutex;
  std::string error;

  auto worker = [&] {
    for (size_t j; (j = next++) < jobs.size();)
    {
      try
      {
        std::vector<locale_core::SensorGrid> grids;
        try
        {
          grids = mapLocaleRun(world, robot, *jobs[j].locale, jobs[j].run, options, &records[j]);
        }
        catch (const std::runtime_error& e)
        {
          if (!options.skip_unexplorable)
            throw;
          std::lock_guard<std::mutex> lock(error_mutex);
          if (skipped)
            skipped->push_back(e.what());
        }
        if (!grids.empty())
        {
          locale_core::saveLocaleMaps(out_dir + "/" + jobs[j].locale->id, records[j].map_name, grids);
          built[j] = true;
        }
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty())
          error = e.what();
        next = jobs.size();  // stop the others early
      }
      const int finished = ++done;
      if (progress)
      {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(finished, static_cast<int>(jobs.size()));
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(options.jobs, static_cast<int>(jobs.size())); ++t)
    threads.emplace_back(worker);
  for (auto& t : threads)
    t.join();
  if (!error.empty())
    throw std::runtime_error(error);

  // The index, written last and atomically: a crashed build leaves no index pointing at missing maps.
  std::ostringstream csv;
  csv << "locale_id,locale_name,locale_type,run,seed,path_length_m,duration_s,map_error_x_m,map_error_y_m,"
         "map_error_yaw_deg,map_name";
  for (const std::string& s : datasetSensors())
    csv << ",cells_" << s;
  csv << ",route\n";
  std::vector<RunRecord> kept;
  for (size_t j = 0; j < records.size(); ++j)
    if (built[j])
      kept.push_back(records[j]);
  records = kept;
  for (const RunRecord& r : records)
  {
    char numbers[256];
    std::snprintf(numbers, sizeof(numbers), "%d,%llu,%.3f,%.2f,%.4f,%.4f,%.3f", r.run,
                  static_cast<unsigned long long>(r.seed), r.path_length, r.duration, r.map_error.x, r.map_error.y,
                  r.map_error.theta * 180.0 / M_PI);
    csv << csvField(r.locale_id) << "," << csvField(r.locale_name) << "," << r.locale_type << "," << numbers << ","
        << r.locale_id << "/" << r.map_name;
    for (int c : r.cells_sensed)
      csv << "," << c;
    csv << "," << routeField(r.route) << "\n";
  }
  locale_core::writeTextFileAtomically(out_dir + "/index.csv", csv.str());
  return records;
}

}  // namespace locale_sim
