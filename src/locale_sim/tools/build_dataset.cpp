// build_dataset: the thesis dataset (every locale explored N times) as HIMM map files plus an index.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include "locale_core/command_line.h"
#include "locale_sim/dataset.h"
#include "locale_world/world_io.h"

namespace
{
std::vector<std::string> commaList(const std::string& list)
{
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= list.size())
  {
    const size_t comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty())
      items.push_back(item);
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  return items;
}

const char* kUsage =
    "usage: build_dataset --world WORLD.yaml --robot ROBOT.yaml --out DIR [--runs N] [--seed S] [--jobs J]\n"
    "                     [--locales id,id,...] [--skip-unexplorable] [--sensors name,name,...]\n"
    "                     [--room-visit explore|partial] [--door-visit explore|pass|corridor]\n"
    "                     [--frame planned|path] [--people N] [--range-limit M] [--no-return-clear M]\n"
    "                     [--real-like] [--room-grid-corridor M]\n"
    "  --real-like    the real-like preset: --sensors laser --room-visit partial --door-visit pass\n"
    "                 --frame path --people 3 --room-grid-corridor 10 (options after it change it);\n"
    "                 the robot needs a laser\n"
    "  --room-grid-corridor  m of the corridor a room's grid holds before its doorway (default 2;\n"
    "                 the grid reaches 20 m - M into the room; 10: centred on the doorway)\n"
    "  --sensors      the maps each run records (default: all the robot has: sonar, infrared, bumper,\n"
    "                 vision, and laser if its description has one)\n"
    "  --room-visit   explore: loops through the room (the thesis's); partial: in a few metres and out\n"
    "  --door-visit   explore: in and out again; pass: through it, inward on even runs, outward on odd;\n"
    "                 corridor: along the corridor past it, both ways\n"
    "  --frame        planned: the locale frame perturbed; path: from the robot's path at the doorway\n"
    "  --people N     N people walking near the locale in every run\n"
    "  --range-limit  m, the laser map: an echo at or beyond it only clears, up to it (default: none)\n"
    "  --no-return-clear  m, the laser map: how far a beam with no return clears (default: up to the\n"
    "                 range limit or the laser's max_range; 0: not at all), as log_to_maps takes them\n";

void usage()
{
  std::fputs(kUsage, stderr);
}
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string world_path, robot_path, out_dir;
  locale_sim::DatasetOptions options;
  // A bad option's value is refused by name (its parser's invalid_argument), exit code 2.
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
        {
          std::fprintf(stderr, "build_dataset: %s needs a value\n", arg.c_str());
          std::exit(2);
        }
        return argv[++i];
      };
      auto number = [&](const std::string& text) {
        char* end = nullptr;
        const long v = std::strtol(text.c_str(), &end, 10);
        if (end == text.c_str() || *end != '\0' || v < 0)
        {
          std::fprintf(stderr, "build_dataset: %s wants a non-negative integer, got '%s'\n", arg.c_str(), text.c_str());
          std::exit(2);
        }
        return v;
      };
      if (arg == "--world")
        world_path = value();
      else if (arg == "--robot")
        robot_path = value();
      else if (arg == "--out")
        out_dir = value();
      else if (arg == "--runs")
        options.runs = static_cast<int>(number(value()));
      else if (arg == "--seed")
        options.seed = static_cast<uint64_t>(number(value()));
      else if (arg == "--jobs")
        options.jobs = static_cast<int>(number(value()));
      else if (arg == "--skip-unexplorable")
        options.skip_unexplorable = true;
      else if (arg == "--locales")
        options.locales = commaList(value());
      else if (arg == "--real-like")
        locale_sim::applyRealLike(&options);
      else if (arg == "--sensors")
        options.sensors = commaList(value());
      else if (arg == "--room-grid-corridor")
      {
        const double margin = locale_core::optionNumber(arg, value());
        if (!(margin >= 0.0 && margin <= 18.0))
          throw std::invalid_argument(arg + " must be within 0..18 m");
        options.room_grid.origin_y = -margin;
      }
      else if (arg == "--range-limit")
        options.laser_limits.range_limit = locale_core::optionNumber(arg, value());
      else if (arg == "--no-return-clear")
        options.laser_limits.no_return_clear = locale_core::optionNumber(arg, value());
      else if (arg == "--people")
        options.people = static_cast<int>(number(value()));
      else if (arg == "--room-visit" || arg == "--door-visit")
      {
        const std::string name = value();
        try
        {
          (arg == "--room-visit" ? options.exploration.room_visit : options.exploration.door_visit) =
              locale_sim::visitStyleFromName(name);
        }
        catch (const std::invalid_argument& e)
        {
          throw std::invalid_argument(arg + ": " + e.what());
        }
      }
      else if (arg == "--frame")
      {
        const std::string name = value();
        if (name != "planned" && name != "path")
          throw std::invalid_argument("--frame wants planned or path, got '" + name + "'");
        options.exploration.frame_from_path = name == "path";
      }
      else
      {
        usage();
        return 2;
      }
    }
  }
  catch (const std::invalid_argument& e)
  {
    std::fprintf(stderr, "build_dataset: %s\n", e.what());
    return 2;
  }
  if (world_path.empty() || robot_path.empty() || out_dir.empty())
  {
    usage();
    return 2;
  }
  try
  {
    const locale_world::World world = locale_world::loadWorld(world_path);
    const locale_sim::RobotDescription robot = locale_sim::loadRobotDescription(robot_path);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    std::vector<std::string> skipped;
    // A bar redrawn in place on a terminal; into a log file, a line at every tenth (not one line of
    // thousands of redraws).
    const bool terminal = isatty(fileno(stderr));
    int last_tenth = -1;
    const auto records = locale_sim::buildDataset(world, robot, out_dir, options, [&](int done, int total) {
      const int width = 40, filled = width * done / total;
      if (terminal)
        std::fprintf(stderr, "\r[%.*s%*s] %d/%d runs, %.1f s", filled, "########################################",
                     width - filled, "", done, total, elapsed());
      else if (10 * done / total != last_tenth)
      {
        last_tenth = 10 * done / total;
        std::fprintf(stderr, "%d/%d runs, %.1f s\n", done, total, elapsed());
      }
      std::fflush(stderr);
    }, &skipped);
    for (const std::string& s : skipped)
      std::fprintf(stderr, "\nbuild_dataset: skipped: %s", s.c_str());
    double path = 0.0, duration = 0.0;
    for (const auto& r : records)
    {
      path += r.path_length;
      duration += r.duration;
    }
    std::fprintf(stderr, "\n");
    std::printf("build_dataset: %zu map sets of %zu locales in %.1f s (%.0f m driven, %.0f s simulated, %.0fx real "
                "time); index: %s/index.csv\n",
                records.size(), (records.size() + options.runs - 1) / options.runs, elapsed(), path, duration,
                duration / elapsed(),
                out_dir.c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "\nbuild_dataset: %s\n", e.what());
    return 1;
  }
  return 0;
}
