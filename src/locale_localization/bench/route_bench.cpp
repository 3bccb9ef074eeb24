// Locale recognition along delivery routes, with the topological priors and without them (make bench).
// A route: a random start door, a random target room; the robot passes the doors between them along the
// corridor, then enters the room. Each locale on the way is recognised from one of its map sets the
// recogniser never trained on; odometry between them is the true displacement plus noise. With priors:
// the belief filter's most likely locale after predict + update; without: the nearest pattern alone.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "locale_core/command_line.h"
#include "locale_core/locale_map_io.h"
#include "locale_localization/recogniser.h"
#include "locale_topology/belief_filter.h"
#include "locale_topology/database_file.h"

namespace
{
const char* kUsage =
    "usage: route_bench --database DB.yaml [--routes 50] [--train-runs 7] [--seed 1]\n"
    "                   [--max-rotation-deg 20] [--max-shift 20] [--door-overlap 0] [--room-overlap 0]\n"
    "  DB.yaml: a trained database (make locales); map sets of runs >= train-runs are held out\n"
    "  the matching as the localizer's parameters of the same names: rotation and shift searched\n"
    "  each way, doors and rooms compared over what both maps sensed (1) or over the whole grid (0)\n";

int usage()
{
  std::cerr << kUsage;
  return 2;
}

int runOf(const std::string& pattern)
{
  const size_t at = pattern.rfind("_run");
  return at == std::string::npos ? -1 : std::atoi(pattern.c_str() + at + 4);
}

double nearestShare(const std::map<locale_topology::LocaleType, std::pair<int, int>>& counts,
                    locale_topology::LocaleType type)
{
  const auto it = counts.find(type);
  return it == counts.end() || it->second.second == 0 ? 0.0
                                                      : static_cast<double>(it->second.first) / it->second.second;
}

}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::string database;
  int routes = 50, train_runs = 7;
  unsigned seed = 1;
  locale_localization::RecogniserOptions options;
  double max_rotation_deg = options.door_match.max_rotation_deg;
  int max_shift = options.door_match.max_shift_cells;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--database")
      database = argv[i + 1];
    else if (a == "--routes")
      routes = std::atoi(argv[i + 1]);
    else if (a == "--train-runs")
      train_runs = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(argv[i + 1]));
    else if (a == "--max-rotation-deg")
      max_rotation_deg = std::atof(argv[i + 1]);
    else if (a == "--max-shift")
      max_shift = std::atoi(argv[i + 1]);
    else if (a == "--door-overlap")
      options.door_match.sensed_overlap_only = std::atoi(argv[i + 1]) != 0;
    else if (a == "--room-overlap")
      options.room_match.sensed_overlap_only = std::atoi(argv[i + 1]) != 0;
    else
      return usage();
  }
  if (database.empty() || routes < 1 || train_runs < 1)
    return usage();
  for (locale_features::MatchOptions* match : { &options.door_match, &options.room_match })
  {
    match->max_rotation_deg = max_rotation_deg;
    match->max_shift_cells = max_shift;
  }
  try
  {
    const locale_topology::LocaleDatabase full = locale_topology::loadDatabase(database);
    locale_topology::LocaleDatabase trained = full;
    std::vector<std::vector<std::string>> held_out(full.locales().size());
    for (size_t c = 0; c < full.locales().size(); ++c)
    {
      std::vector<std::string> keep;
      for (const std::string& p : full.locales()[c].patterns)
        (runOf(p) < train_runs ? keep : held_out[c]).push_back(p);
      if (held_out[c].empty())
        throw std::runtime_error("locale '" + full.locales()[c].id + "' has no map set of run >= " +
                                 std::to_string(train_runs) + " to test on");
      trained.retrainLocale(full.locales()[c].id, keep, 0.0);
    }
    const std::string base = std::filesystem::path(database).parent_path().string();
    const locale_localization::LocaleRecogniser recogniser(trained, base, options);
    locale_topology::BeliefFilter filter(trained);
    const auto& positions = filter.positions();

    std::vector<int> doors, rooms;  // database order: doors along the corridor, as build_locale_database adds them
    for (size_t c = 0; c < trained.locales().size(); ++c)
      (trained.locales()[c].type == locale_topology::LocaleType::kDoor ? doors : rooms).push_back(static_cast<int>(c));
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    int with_right = 0, without_right = 0, recognitions = 0, unknown = 0;
    std::map<locale_topology::LocaleType, std::pair<int, int>> nearest_right;  // per type: right, recognitions
    double seconds = 0.0;
    for (int route = 0; route < routes; ++route)
    {
      const int start = std::uniform_int_distribution<int>(0, static_cast<int>(doors.size()) - 1)(rng);
      const int target_room = rooms[std::uniform_int_distribution<int>(0, static_cast<int>(rooms.size()) - 1)(rng)];
      const std::string& target_door = trained.locales()[target_room].entered_through;
      const int goal = static_cast<int>(std::find_if(doors.begin(), doors.end(), [&](int d) {
                                          return trained.locales()[d].id == target_door;
                                        }) - doors.begin());
      std::vector<int> path;
      for (int k = start; k != goal; k += goal > start ? 1 : -1)
        path.push_back(doors[k]);
      path.push_back(doors[goal]);
      path.push_back(target_room);
      filter.reset();  // a start somewhere in the corridor, not known
      for (size_t step = 0; step < path.size(); ++step)
      {
        const int truth = path[step];
        if (step > 0)
        {
          const double dx = positions[truth].first - positions[path[step - 1]].first;
          const double dy = positions[truth].second - positions[path[step - 1]].second;
          const double sigma = 0.3 + 0.05 * std::hypot(dx, dy);  // odometry drift per leg
          filter.predict(dx + sigma * noise(rng), dy + sigma * noise(rng));
        }
        const auto& tests = held_out[truth];
        const std::string pattern = tests[std::uniform_int_distribution<int>(0, static_cast<int>(tests.size()) - 1)(rng)];
        const auto maps = locale_core::loadLocaleMapSet(base + "/" + pattern);
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = recogniser.recognise(maps, locale_topology::toString(trained.locales()[truth].type));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        filter.update(r.likelihood);
        ++recognitions;
        unknown += r.unknown;
        without_right += !r.unknown && r.nearest == truth;
        auto& typed = nearest_right[trained.locales()[truth].type];
        typed.first += !r.unknown && r.nearest == truth;
        ++typed.second;
        with_right += filter.mostLikely() == truth;
      }
    }
    std::cout << "{\"bench\": \"route_recognition\", \"ours\": " << static_cast<double>(with_right) / recognitions
              << ", \"peer\": " << static_cast<double>(without_right) / recognitions
              << ", \"unit\": \"fraction of recognitions right\", \"ratio\": "
              << (without_right > 0 ? static_cast<double>(with_right) / without_right : 0.0)
              << ", \"peer_name\": \"the same recognitions without the topological priors (nearest pattern alone)\""
              << ", \"accuracy_with_priors\": " << static_cast<double>(with_right) / recognitions
              << ", \"accuracy_without_priors\": " << static_cast<double>(without_right) / recognitions
              << ", \"doors_right_without_priors\": " << nearestShare(nearest_right, locale_topology::LocaleType::kDoor)
              << ", \"rooms_right_without_priors\": " << nearestShare(nearest_right, locale_topology::LocaleType::kRoom)
              << ", \"max_rotation_deg\": " << max_rotation_deg << ", \"max_shift_cells\": " << max_shift
              << ", \"door_sensed_overlap\": " << (options.door_match.sensed_overlap_only ? "true" : "false")
              << ", \"room_sensed_overlap\": " << (options.room_match.sensed_overlap_only ? "true" : "false")
              << ", \"routes\": " << routes << ", \"recognitions\": " << recognitions << ", \"unknown\": " << unknown
              << ", \"train_runs\": " << train_runs << ", \"ms_per_recognition\": " << 1000.0 * seconds / recognitions
              << "}" << std::endl;
  }
  catch (const std::exception& e)
  {
    std::cerr << "route_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
