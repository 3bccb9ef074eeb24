// log_to_maps LOG OUT_DIR NAME [options]: a CARMEN log or an MRPT rawlog replayed through the sensor
// models the mapper's plugins run (laser scans beam by beam like the LaserPlugin, range sensors like the
// SonarPlugin) into one locale map set NAME, written atomically with locale_core's map files. A CARMEN
// log's malformed lines are reported with their number and skipped; a rawlog's corrupt record ends it.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_core/locale_map_io.h"
#include "locale_import/carmen_log.h"
#include "locale_import/rawlog_replay.h"
#include "locale_import/scan_replay.h"

namespace
{
const char* kUsage =
    "usage: log_to_maps LOG OUT_DIR NAME [--format carmen|rawlog] [--poses laser|odom|pos] [--beam-step N]\n"
    "                   [--max-range M] [--start T] [--end T] [--frame X,Y,THETA]\n"
    "  --format     carmen or rawlog (default: rawlog for *.rawlog, else carmen)\n"
    "  --poses      CARMEN: where each scan was: its own laser pose (default), odometry and the laser's\n"
    "               mount (PARAM robot_frontlaser_offset / robot_rearlaser_offset), or the POS lines;\n"
    "               a rawlog is replayed by its odometry (observations or actions)\n"
    "  --beam-step  every N-th beam (default 1)\n"
    "  --max-range  m, for FLASER/RLASER scans, which do not say (default 8)\n"
    "  --start/--end  the scans' timestamps to keep\n"
    "  --frame      the locale frame in the log's frame (default: the first scan's laser pose);\n"
    "               the grid is 100 x 100 cells of 0.2 m from (-10, -10) in it\n";

double number(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0')
    throw std::invalid_argument(option + ": '" + text + "' is not a number");
  return value;
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 4)
  {
    std::cerr << kUsage;
    return 2;
  }
  const std::string log_path = argv[1], out_dir = argv[2], name = argv[3];
  locale_import::ReplayOptions options;
  bool rawlog = log_path.size() > 7 && log_path.compare(log_path.size() - 7, 7, ".rawlog") == 0;
  try
  {
    for (int i = 4; i < argc; i += 2)
    {
      const std::string option = argv[i];
      if (i + 1 >= argc)
        throw std::invalid_argument(option + " needs a value");
      const std::string value = argv[i + 1];
      if (option == "--format")
      {
        if (value != "carmen" && value != "rawlog")
          throw std::invalid_argument("--format must be carmen or rawlog, got '" + value + "'");
        rawlog = value == "rawlog";
      }
      else if (option == "--poses")
      {
        if (value == "laser")
          options.poses = locale_import::PoseSource::kLaser;
        else if (value == "odom")
          options.poses = locale_import::PoseSource::kOdometry;
        else if (value == "pos")
          options.poses = locale_import::PoseSource::kCorrected;
        else
          throw std::invalid_argument("--poses must be laser, odom or pos, got '" + value + "'");
      }
      else if (option == "--beam-step")
        options.beam_step = static_cast<int>(number(option, value));
      else if (option == "--max-range")
        options.default_max_range = number(option, value);
      else if (option == "--start")
        options.start_time = number(option, value);
      else if (option == "--end")
        options.end_time = number(option, value);
      else if (option == "--frame")
      {
        std::istringstream in(value);
        std::string x, y, theta;
        if (!std::getline(in, x, ',') || !std::getline(in, y, ',') || !std::getline(in, theta))
          throw std::invalid_argument("--frame must be X,Y,THETA, got '" + value + "'");
        options.frame = locale_core::Pose2D{ number(option, x), number(option, y), number(option, theta) };
      }
      else
        throw std::invalid_argument("unknown option " + option);
    }
    locale_core::validateMapName(name, "map set name");

    std::vector<locale_core::SensorGrid> grids;
    const locale_core::SonarModel model;
    if (rawlog)
    {
      locale_import::RawlogReplayOptions r_options;
      r_options.beam_step = options.beam_step;
      r_options.start_time = options.start_time;
      r_options.end_time = options.end_time;
      r_options.frame = options.frame;
      const locale_import::RawlogReplay r = locale_import::replayRawlog(log_path, r_options, model);
      std::cout << log_path << ": " << r.records << " records: " << r.scans << " laser scans, " << r.range_readings
                << " range readings, " << r.odometry << " odometry observations, " << r.other
                << " other objects; " << r.outside << " observations outside the time window\n";
      if (!r.problem.empty())
        std::cerr << "  " << r.problem << "\n";
      std::cout << "frame (" << r.frame.x << ", " << r.frame.y << ", " << r.frame.theta << "); cells sensed: laser "
                << r.laser.countSensed() << ", sonar " << r.sonar.countSensed() << "\n";
      if (r.scans > 0)
        grids.push_back({ "laser", r.laser });
      if (r.range_readings > 0)
        grids.push_back({ "sonar", r.sonar });
    }
    else
    {
      std::ifstream in(log_path);
      if (!in)
        throw std::runtime_error("cannot read the log " + log_path);
      const locale_import::CarmenLog log = locale_import::readCarmenLog(in);
      std::cout << log_path << ": " << log.lines << " lines, " << log.scans.size() << " laser scans, "
                << log.odometry.size() << " odometry and " << log.positions.size() << " POS records; "
                << log.skipped << " malformed lines skipped\n";
      for (const std::string& problem : log.problems)
        std::cerr << "  skipped " << problem << "\n";
      locale_core::HimmGrid grid{ locale_core::GridGeometry() };
      const locale_import::ReplayResult r = locale_import::replayScans(log, options, model, &grid);
      std::cout << "inserted " << r.scans_used << " scans (" << r.scans_outside << " outside the time window, "
                << r.scans_without_pose << " without a pose) in the frame (" << r.frame.x << ", " << r.frame.y
                << ", " << r.frame.theta << "); " << grid.countSensed() << " cells sensed\n";
      if (r.scans_used > 0)
        grids.push_back({ "laser", grid });
    }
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
