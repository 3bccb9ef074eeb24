// log_to_maps: a CARMEN log or an MRPT rawlog replayed through the sensor models the mapper's plugins
// run (laser scans beam by beam like the LaserPlugin, range sensors like the SonarPlugin):
//  - LOG OUT_DIR NAME: one locale map set NAME;
//  - LOG OUT_DIR --locales LOCALES.yaml: the drive cut into visits of the given locales, one map set
//    per visit in its locale's frame, and the dataset's index.csv (written last, atomically).
// A CARMEN log's malformed lines are reported with their number and skipped; a rawlog's corrupt record
// ends the reading there.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "locale_core/command_line.h"
#include "locale_core/dataset_index.h"
#include "locale_core/himm_grid.h"
#include "locale_core/locale_map_io.h"
#include "locale_import/carmen_log.h"
#include "locale_import/rawlog_replay.h"
#include "locale_import/trajectory_file.h"
#include "locale_import/visits.h"

namespace
{
using locale_core::optionNumber;

const char* kUsage =
    "usage: log_to_maps LOG OUT_DIR (NAME | LOCALES [--min-visit S]) [--format carmen|rawlog]\n"
    "                   [--poses laser|odom|pos] [--beam-step N] [--max-range M] [--range-limit M]\n"
    "                   [--no-return-clear M] [--start T] [--end T]\n"
    "                   [--frame X,Y,THETA] [--trajectory FILE]\n"
    "  NAME         one map set NAME of the whole log (or of --start..--end) in --frame\n"
    "  LOCALES      a dataset instead: every stay of at least --min-visit s (default 20) inside a locale,\n"
    "               mapped in that locale's frame; OUT_DIR/index.csv lists them. The locales from\n"
    "               --locales LOCALES.yaml (polygons and frames), --world WORLD.yaml (a world file), or\n"
    "               --plan PLAN.png --labels ROOMS.png [--resolution 0.05] [--origin X,Y] (a floor plan\n"
    "               and its ground-truth room label image, in the log's frame)\n"
    "  --align      X,Y,THETA: where the locales' own frame lies in the log's frame (default 0,0,0)\n"
    "  --format     carmen or rawlog (default: rawlog for *.rawlog, else carmen)\n"
    "  --poses      CARMEN: where each scan was: its own laser pose (default), odometry and the laser's\n"
    "               mount (PARAM robot_frontlaser_offset / robot_rearlaser_offset), or the POS lines;\n"
    "               a rawlog is replayed by its odometry (observations or actions)\n"
    "  --trajectory FILE: the robot's corrected poses instead (a SLAM trajectory, 't x y theta' or TUM's\n"
    "               't x y z qx qy qz qw' per line), interpolated at each scan's time, with the laser's\n"
    "               mount as for --poses odom; for either format\n"
    "  --beam-step  every N-th beam (default 1)\n"
    "  --max-range  m, the maximum range of FLASER/RLASER scans, which do not state one (default 8): a\n"
    "               beam at or beyond it has no return (ROBOTLASER1 and RAWLASER1 state theirs; a rawlog\n"
    "               marks such beams invalid, and they are left out)\n"
    "  --range-limit  m, for every scan: an echo at or beyond it only clears, up to it (default: none)\n"
    "  --no-return-clear  m, how far a beam with no return clears (default: up to the range limit or\n"
    "               the scan's maximum; 0: not at all, for beams that pass through glass and doorways)\n"
    "  --start/--end  the scans' timestamps to keep\n"
    "  --frame      the locale frame in the log's frame (default: the first scan's laser pose);\n"
    "               the grid is 100 x 100 cells of 0.2 m from (-10, -10) in it (rooms of a dataset:\n"
    "               from (-10, -2), 18 m into the room, as the simulator's datasets)\n";

/// An option's X,Y,THETA.
locale_core::Pose2D pose(const std::string& option, const std::string& text)
{
  std::istringstream in(text);
  std::string x, y, theta;
  if (!std::getline(in, x, ',') || !std::getline(in, y, ',') || !std::getline(in, theta))
    throw std::invalid_argument(option + " must be X,Y,THETA, got '" + text + "'");
  return locale_core::Pose2D{ optionNumber(option, x), optionNumber(option, y), optionNumber(option, theta) };
}

/// The log, read once; grids of any window and frame from it.
class Log
{
public:
  /// corrected: the robot's poses from a trajectory file, instead of the log's own.
  Log(const std::string& path, bool rawlog, const locale_import::ReplayOptions& options,
      const std::optional<locale_import::Trajectory>& corrected)
    : path_(path), options_(options), corrected_(corrected)
  {
    if (rawlog)
    {
      rawlog_ = locale_import::readRawlog(path_);
      locale_import::RawlogReplayOptions all;
      all.frame = locale_core::Pose2D{};
      all.trajectory = corrected_;
      const locale_import::RawlogReplay r = locale_import::replayRawlog(*rawlog_, all);
      trajectory_ = r.trajectory;
      std::cout << path_ << ": " << r.records << " records: " << r.scans << " laser scans, " << r.range_readings
                << " range readings, " << r.odometry << " odometry observations, " << r.other << " other objects\n";
      if (!r.problem.empty())
        std::cerr << "  " << r.problem << "\n";
      return;
    }
    std::ifstream in(path_);
    if (!in)
      throw std::runtime_error("cannot read the log " + path_);
    carmen_ = locale_import::readCarmenLog(in);
    if (corrected_)  // the trajectory file's poses stand in for the log's POS lines
    {
      carmen_.positions.clear();
      for (const auto& [t, p] : *corrected_)
        carmen_.positions.push_back(locale_import::CarmenPosition{ p, t });
      options_.poses = locale_import::PoseSource::kCorrected;
    }
    trajectory_ = locale_import::carmenTrajectory(carmen_, options_.poses);
    std::cout << path_ << ": " << carmen_.lines << " lines, " << carmen_.scans.size() << " laser scans, "
              << carmen_.odometry.size() << " odometry and " << carmen_.positions.size() << " POS records; "
              << carmen_.skipped << " malformed lines skipped\n";
    for (const std::string& problem : carmen_.problems)
      std::cerr << "  skipped " << problem << "\n";
  }

  const locale_import::Trajectory& trajectory() const { return trajectory_; }

  /// The grids of the scans within [start, end], in `frame` (unset: the first scan's laser pose).
  std::vector<locale_core::SensorGrid> grids(double start, double end, const std::optional<locale_core::Pose2D>& frame,
                                             const locale_core::GridGeometry& geometry) const
  {
    std::vector<locale_core::SensorGrid> out;
    if (rawlog_)
    {
      locale_import::RawlogReplayOptions o;
      o.beam_step = options_.beam_step;
      o.start_time = start;
      o.end_time = end;
      o.frame = frame;
      o.geometry = geometry;
      o.trajectory = corrected_;
      o.limits = options_.limits;
      const locale_import::RawlogReplay r = locale_import::replayRawlog(*rawlog_, o);
      report(r.scans, r.outside, r.without_pose, r.refused, r.frame, r.laser.countSensed() + r.sonar.countSensed());
      if (r.scans > 0)
        out.push_back({ "laser", r.laser });
      if (r.range_readings > 0)
        out.push_back({ "sonar", r.sonar });
      return out;
    }
    locale_import::ReplayOptions o = options_;
    o.start_time = start;
    o.end_time = end;
    o.frame = frame;
    locale_core::HimmGrid grid(geometry);
    const locale_import::ReplayResult r = locale_import::replayScans(carmen_, o, &grid);
    report(r.scans_used, r.scans_outside, r.scans_without_pose, r.beams_refused, r.frame, grid.countSensed());
    if (r.scans_used > 0)
      out.push_back({ "laser", grid });
    return out;
  }

private:
  static void report(std::size_t used, std::size_t outside, std::size_t without_pose, std::size_t refused,
                     const locale_core::Pose2D& f, int sensed)
  {
    std::cout << "inserted " << used << " scans (" << outside << " outside the time window, " << without_pose
              << " without a pose) in the frame (" << f.x << ", " << f.y << ", " << f.theta << "); " << sensed
              << " cells sensed\n";
    if (refused > 0)
      std::cerr << "  refused " << refused << " readings whose pose or range is not finite\n";
  }

  std::string path_;
  locale_import::ReplayOptions options_;
  std::optional<locale_import::Trajectory> corrected_;
  std::optional<locale_import::Rawlog> rawlog_;  // read once: a dataset replays one window per visit
  locale_import::CarmenLog carmen_;
  locale_import::Trajectory trajectory_;
};

void writeDataset(const Log& log, const std::string& out_dir, const std::vector<locale_import::LocaleRegion>& regions,
                  double min_visit, double start, double end)
{
  locale_import::Trajectory window;
  for (const auto& sample : log.trajectory())
    if (sample.first >= start && sample.first <= end)
      window.push_back(sample);
  locale_import::writeVisitDataset(window, regions, min_visit, out_dir, { "laser", "sonar" },
                                   [&log](double from, double to, const locale_core::Pose2D& frame,
                                          const locale_core::GridGeometry& geometry) {
                                     return log.grids(from, to, frame, geometry);
                                   });
}
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  if (argc < 4)
  {
    std::cerr << kUsage;
    return 2;
  }
  const std::string log_path = argv[1], out_dir = argv[2];
  locale_import::ReplayOptions options;
  bool rawlog = log_path.size() > 7 && log_path.compare(log_path.size() - 7, 7, ".rawlog") == 0;
  std::string name, locales, world, plan, labels, trajectory_path;
  bool poses_given = false;
  double min_visit = 20.0, resolution = 0.05, origin_x = 0.0, origin_y = 0.0;
  locale_core::Pose2D align;
  try
  {
    const locale_core::NameAndOptions line = locale_core::nameAndOptions(argc, argv, 3);
    name = line.name;
    for (const auto& [option, value] : line.options)
    {
      if (option == "--format")
      {
        if (value != "carmen" && value != "rawlog")
          throw std::invalid_argument("--format must be carmen or rawlog, got '" + value + "'");
        rawlog = value == "rawlog";
      }
      else if (option == "--poses")
      {
        poses_given = true;
        if (value == "laser")
          options.poses = locale_import::PoseSource::kLaser;
        else if (value == "odom")
          options.poses = locale_import::PoseSource::kOdometry;
        else if (value == "pos")
          options.poses = locale_import::PoseSource::kCorrected;
        else
          throw std::invalid_argument("--poses must be laser, odom or pos, got '" + value + "'");
      }
      else if (option == "--trajectory")
        trajectory_path = value;
      else if (option == "--locales")
        locales = value;
      else if (option == "--world")
        world = value;
      else if (option == "--plan")
        plan = value;
      else if (option == "--labels")
        labels = value;
      else if (option == "--resolution")
        resolution = optionNumber(option, value);
      else if (option == "--align")
        align = pose(option, value);
      else if (option == "--origin")
      {
        const std::size_t comma = value.find(',');
        if (comma == std::string::npos)
          throw std::invalid_argument("--origin must be X,Y, got '" + value + "'");
        origin_x = optionNumber(option, value.substr(0, comma));
        origin_y = optionNumber(option, value.substr(comma + 1));
      }
      else if (option == "--min-visit")
        min_visit = optionNumber(option, value);
      else if (option == "--beam-step")
        options.beam_step = static_cast<int>(optionNumber(option, value));
      else if (option == "--max-range")
        options.default_max_range = optionNumber(option, value);
      else if (option == "--range-limit")
        options.limits.range_limit = optionNumber(option, value);
      else if (option == "--no-return-clear")
        options.limits.no_return_clear = optionNumber(option, value);
      else if (option == "--start")
        options.start_time = optionNumber(option, value);
      else if (option == "--end")
        options.end_time = optionNumber(option, value);
      else if (option == "--frame")
        options.frame = pose(option, value);
      else
        throw std::invalid_argument("unknown option " + option);
    }
    if (!world.empty() + !plan.empty() + !locales.empty() > 1)
      throw std::invalid_argument("give one of --locales, --world, --plan with --labels");
    if (plan.empty() != labels.empty())
      throw std::invalid_argument("--plan and --labels go together");
    const bool dataset = !locales.empty() || !world.empty() || !plan.empty();
    if (name.empty() == !dataset)
      throw std::invalid_argument("give either a map set NAME or the locales (--locales, --world, --plan/--labels)");
    if (!name.empty())
      locale_core::validateMapName(name, "map set name");
    if (options.beam_step < 1)
      throw std::invalid_argument("--beam-step must be >= 1");
    try
    {
      options.limits.validate();
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument(std::string("--range-limit/--no-return-clear: ") + e.what());
    }

    std::vector<locale_import::LocaleRegion> regions;
    if (!locales.empty())
    {
      regions = locale_import::loadLocaleRegions(locales);
    }
    else if (!world.empty())
      regions = locale_import::regionsOfWorld(world);
    else if (!plan.empty())
      regions = locale_import::regionsOfImages(plan, labels, resolution, origin_x, origin_y);
    regions = locale_import::aligned(regions, align);
    std::optional<locale_import::Trajectory> corrected;
    if (!trajectory_path.empty())
    {
      if (poses_given)
        throw std::invalid_argument("--trajectory gives the poses: leave out --poses");
      std::ifstream in(trajectory_path);
      if (!in)
        throw std::runtime_error("cannot read the trajectory " + trajectory_path);
      const locale_import::TrajectoryFile file = locale_import::readTrajectoryFile(in);
      std::cout << trajectory_path << ": " << file.poses.size() << " poses; " << file.skipped
                << " malformed lines skipped\n";
      for (const std::string& problem : file.problems)
        std::cerr << "  skipped " << problem << "\n";
      if (file.poses.empty())
        throw std::runtime_error("the trajectory " + trajectory_path + " has no pose");
      corrected = file.poses;
    }
    const Log log(log_path, rawlog, options, corrected);
    if (dataset)
    {
      writeDataset(log, out_dir, regions, min_visit, options.start_time, options.end_time);
      return 0;
    }
    const std::vector<locale_core::SensorGrid> grids =
        log.grids(options.start_time, options.end_time, options.frame, locale_core::GridGeometry());
    if (grids.empty())
      throw std::runtime_error("nothing to map: nothing written");
    for (const std::string& path : locale_core::saveLocaleMaps(out_dir, name, grids))
      std::cout << "wrote " << path << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "log_to_maps: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
