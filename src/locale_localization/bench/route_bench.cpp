// Locale recognition along delivery routes, with the topological priors and without them (make bench),
// in any world whose database build_locale_database made. A route: a random start door, a random target
// room, and the route the locale graph plans between them (locale_topology::planRoute: the doors passed,
// then the room). Each locale on the way is recognised from one of its map sets the recogniser never
// trained on; odometry between them is the true displacement plus noise. With priors: the belief filter's
// most likely locale after predict + update; without: the nearest pattern alone. Kidnapped: a second
// filter fed the same recognitions but never reset, so each route's start is a kidnapping from the last
// route's room; how many locales it takes until its most likely locale is right again.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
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
#include "locale_topology/route_planner.h"

namespace
{
const char* kUsage =
    "usage: route_bench --database DB.yaml [--routes 50] [--train-runs 7] [--seed 1]\n"
    "                   [--max-rotation-deg 20] [--max-shift 20] [--door-overlap 0] [--room-overlap 0]\n"
    "                   [--temperature 0.05] [--sigma-m 2] [--adjacency-share 0.15] [--uniform-floor 0.02]\n"
    "                   [--candidates 0] [--unknown-evidence 0.5] [--trace TRACE.csv]\n"
    "  DB.yaml: a trained database of any world (make locales; build_locale_database --world W\n"
    "           --dataset D); map sets of runs >= train-runs are held out and recognised along routes\n"
    "  the matching as the localizer's parameters of the same names: rotation and shift searched\n"
    "  each way, doors and rooms compared over what both maps sensed (1) or over the whole grid (0); the\n"
    "  likelihood's temperature and the belief filter's motion model, as the localizer's parameters;\n"
    "  --candidates K: align the query with the K patterns nearest by global descriptor (0: all)\n"
    "  --unknown-evidence W: a map beyond the rejection distance still counts, its likelihood to the power W\n"
    "  (default 0.5, the localizer's; 0: not at all)\n"
    "  --trace: one row per recognition (route, locale, nearest pattern, belief before and after)\n";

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
  std::string database, trace_path;
  int routes = 50, train_runs = 7;
  unsigned seed = 1;
  locale_localization::RecogniserOptions options;
  locale_topology::MotionModel motion;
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
    else if (a == "--temperature")
      options.temperature = std::atof(argv[i + 1]);
    else if (a == "--unknown-evidence")
      options.unknown_evidence = std::atof(argv[i + 1]);
    else if (a == "--sigma-m")
      motion.sigma_m = std::atof(argv[i + 1]);
    else if (a == "--adjacency-share")
      motion.adjacency_share = std::atof(argv[i + 1]);
    else if (a == "--uniform-floor")
      motion.uniform_floor = std::atof(argv[i + 1]);
    else if (a == "--candidates")
      options.candidates = std::atoi(argv[i + 1]);
    else if (a == "--trace")
      trace_path = argv[i + 1];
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
    // The building as the world gives it (every locale, the graph routes are planned on) and as the
    // recogniser knows it: the locales with training map sets, trained on runs < train_runs. A locale
    // without map sets (one the exploration could not drive) is passed unrecognised on a route.
    const locale_topology::LocaleDatabase full = locale_topology::loadDatabase(database);
    const std::vector<std::pair<double, double>> full_positions = locale_topology::BeliefFilter(full).positions();
    locale_topology::LocaleDatabase trained = full;
    std::map<std::string, std::vector<std::string>> held_out;  // per locale id: the map sets tested on
    for (const locale_topology::Locale& l : full.locales())
    {
      std::vector<std::string> keep;
      for (const std::string& p : l.patterns)
        (runOf(p) < train_runs ? keep : held_out[l.id]).push_back(p);
      if (keep.empty())
        trained.removeLocale(l.id);
      else
        trained.retrainLocale(l.id, keep, 0.0);
    }
    if (trained.locales().empty())
      throw std::runtime_error(database + ": no locale has a map set of a run < " + std::to_string(train_runs));
    const std::string base = std::filesystem::path(database).parent_path().string();
    const locale_localization::LocaleRecogniser recogniser(trained, base, options);
    locale_topology::BeliefFilter filter(trained, motion);

    // Routes start at a door and end in a room that can be recognised.
    std::vector<int> doors, rooms;
    for (size_t c = 0; c < full.locales().size(); ++c)
    {
      const locale_topology::Locale& l = full.locales()[c];
      if (trained.contains(l.id) && !held_out[l.id].empty())
        (l.type == locale_topology::LocaleType::kDoor ? doors : rooms).push_back(static_cast<int>(c));
    }
    if (doors.empty() || rooms.empty())
      throw std::runtime_error(database + ": a route needs a door and a room with map sets of runs >= " +
                               std::to_string(train_runs) + " to test on");
    std::ofstream trace;
    if (!trace_path.empty())
    {
      trace.open(trace_path);
      if (!trace)
        throw std::runtime_error(trace_path + ": cannot write the trace");
      trace << "route,step,locale,nearest,unknown,distance_locale,distance_nearest,prior_locale,prior_most_likely,"
               "most_likely,belief_locale\n";
    }
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    int with_right = 0, without_right = 0, recognitions = 0, unknown = 0, unplanned = 0, passed_unknown = 0;
    int nearest_right_any = 0;  // the nearest pattern right, rejected or not
    std::map<locale_topology::LocaleType, std::pair<int, int>> nearest_right;  // per type: right, recognitions
    locale_topology::BeliefFilter kidnapped(trained, motion);
    int kidnaps = 0, recovered = 0, recovered_within_2 = 0, recovery_locales = 0, worst_recovery = 0;
    double seconds = 0.0;
    for (int route = 0; route < routes; ++route)
    {
      const int start = doors[std::uniform_int_distribution<int>(0, static_cast<int>(doors.size()) - 1)(rng)];
      const int target_room = rooms[std::uniform_int_distribution<int>(0, static_cast<int>(rooms.size()) - 1)(rng)];
      std::vector<int> path;  // indices into full
      try
      {
        for (const locale_topology::RouteStep& s :
             locale_topology::planRoute(full, full.locales()[start].id, full.locales()[target_room].id))
          path.push_back(full.indexOf(s.locale));
      }
      catch (const std::runtime_error&)  // parts of a building the graph does not join: another route
      {
        ++unplanned;
        if (unplanned > 10 * routes)
          throw std::runtime_error(database + ": the locale graph joins too few doors and rooms for routes");
        --route;
        continue;
      }
      filter.reset();  // a start somewhere in the building, not known
      const bool kidnapping = route > 0;  // carried from the last route's room to this start, unaware
      int recovered_after = 0;            // recognitions until the kidnapped filter is right again; 0: not yet
      int recognised_on_route = 0;
      int last = -1;  // the last locale recognised (index into full)
      for (const int here : path)
      {
        const std::string& id = full.locales()[here].id;
        if (held_out[id].empty() || !trained.contains(id))
        {
          ++passed_unknown;  // passed without a map set to recognise it from; odometry goes on
          continue;
        }
        const int truth = trained.indexOf(id);
        if (last >= 0)
        {
          const double dx = full_positions[here].first - full_positions[last].first;
          const double dy = full_positions[here].second - full_positions[last].second;
          const double sigma = 0.3 + 0.05 * std::hypot(dx, dy);  // odometry drift per leg
          const double odom_x = dx + sigma * noise(rng), odom_y = dy + sigma * noise(rng);
          filter.predict(odom_x, odom_y);
          kidnapped.predict(odom_x, odom_y);
        }
        last = here;
        const auto& tests = held_out[id];
        const std::string pattern = tests[std::uniform_int_distribution<int>(0, static_cast<int>(tests.size()) - 1)(rng)];
        const auto maps = locale_core::loadLocaleMapSet(base + "/" + pattern);
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = recogniser.recognise(maps, locale_topology::toString(trained.locales()[truth].type));
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::vector<double> prior;  // for the trace only
        int prior_best = -1;
        if (trace)
        {
          prior = filter.belief();
          prior_best = filter.mostLikely();
        }
        filter.update(r.likelihood);
        if (trace)
        {
          const auto name = [&](int c) { return c >= 0 ? trained.locales()[c].id : std::string("-"); };
          trace << route << ',' << recognised_on_route << ',' << id << ',' << name(r.nearest) << ',' << r.unknown << ','
                << r.distance[truth] << ',' << (r.nearest >= 0 ? r.distance[r.nearest] : 0.0) << ',' << prior[truth]
                << ',' << name(prior_best) << ',' << name(filter.mostLikely()) << ',' << filter.belief()[truth] << '\n';
        }
        kidnapped.update(r.likelihood);
        ++recognised_on_route;
        if (kidnapping && recovered_after == 0 && kidnapped.mostLikely() == truth)
          recovered_after = recognised_on_route;
        ++recognitions;
        unknown += r.unknown;
        without_right += !r.unknown && r.nearest == truth;
        nearest_right_any += r.nearest == truth;
        auto& typed = nearest_right[trained.locales()[truth].type];
        typed.first += !r.unknown && r.nearest == truth;
        ++typed.second;
        with_right += filter.mostLikely() == truth;
      }
      if (kidnapping)
      {
        ++kidnaps;
        if (recovered_after > 0)
        {
          ++recovered;
          recovered_within_2 += recovered_after <= 2;
          recovery_locales += recovered_after;
          worst_recovery = std::max(worst_recovery, recovered_after);
        }
      }
    }
    std::cout << "{\"bench\": \"route_recognition\", \"ours\": " << static_cast<double>(with_right) / recognitions
              << ", \"peer\": " << static_cast<double>(without_right) / recognitions
              << ", \"unit\": \"fraction of recognitions right\", \"ratio\": "
              << (without_right > 0 ? static_cast<double>(with_right) / without_right : 0.0)
              << ", \"peer_name\": \"the same recognitions without the topological priors (nearest pattern alone)\""
              << ", \"accuracy_with_priors\": " << static_cast<double>(with_right) / recognitions
              << ", \"accuracy_without_priors\": " << static_cast<double>(without_right) / recognitions
              << ", \"nearest_right_rejected_or_not\": " << static_cast<double>(nearest_right_any) / recognitions
              << ", \"doors_right_without_priors\": " << nearestShare(nearest_right, locale_topology::LocaleType::kDoor)
              << ", \"rooms_right_without_priors\": " << nearestShare(nearest_right, locale_topology::LocaleType::kRoom)
              << ", \"candidates\": " << options.candidates << ", \"temperature\": " << options.temperature
              << ", \"unknown_evidence\": " << options.unknown_evidence << ", \"sigma_m\": " << motion.sigma_m
              << ", \"adjacency_share\": " << motion.adjacency_share << ", \"uniform_floor\": " << motion.uniform_floor
              << ", \"max_rotation_deg\": " << max_rotation_deg << ", \"max_shift_cells\": " << max_shift
              << ", \"door_sensed_overlap\": " << (options.door_match.sensed_overlap_only ? "true" : "false")
              << ", \"room_sensed_overlap\": " << (options.room_match.sensed_overlap_only ? "true" : "false")
              << ", \"database\": \"" << full.name << "\", \"locales\": " << full.locales().size()
              << ", \"locales_recognisable\": " << doors.size() + rooms.size()
              << ", \"passed_without_map_sets\": " << passed_unknown
              << ", \"routes\": " << routes << ", \"recognitions\": " << recognitions << ", \"unknown\": " << unknown
              << ", \"kidnaps\": " << kidnaps << ", \"kidnaps_recovered\": " << recovered
              << ", \"kidnaps_recovered_within_2\": " << recovered_within_2 << ", \"mean_locales_to_recover\": "
              << (recovered > 0 ? static_cast<double>(recovery_locales) / recovered : 0.0)
              << ", \"most_locales_to_recover\": " << worst_recovery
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
