// Recognition that scales (make bench): time per recognition and accuracy with the candidate stage (the
// query aligned with the k map sets nearest by global descriptor) and with exhaustive aligned matching
// (every map set), on the same queries, against databases of growing size pooled from several datasets
// (floor-plan buildings: locale ids prefixed with their dataset's name, so two buildings' rooms are two
// locales). A database of N map sets holds whole locales (each but one or two map sets, its queries) in
// a random order.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "locale_core/command_line.h"
#include "locale_core/dataset_index.h"
#include "locale_core/locale_map_io.h"
#include "locale_localization/recogniser.h"

namespace fs = std::filesystem;

namespace
{
const char* kUsage =
    "usage: scale_bench DATASET [DATASET ...] [--sizes 200,1000,5000] [--queries 100] [--candidates 20]\n"
    "                   [--coarse-candidates 200] [--coarse-factor 2] [--seed 1]\n"
    "  DATASET: a dataset folder (index.csv), e.g. each building's of make floorplans; their map sets are\n"
    "  pooled. One JSON line per size: ms per recognition with the candidate stage (ours) and exhaustive\n"
    "  (peer), and both shares of queries whose nearest locale is right (up to --queries; fewer where a\n"
    "  small database has fewer locales)\n";

struct PoolEntry
{
  std::string locale, type, path;
};

std::vector<int> parseSizes(const std::string& text)
{
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    out.push_back(std::atoi(item.c_str()));
  return out;
}

struct Measured
{
  double ms = 0.0, right = 0.0;
};

struct Query
{
  PoolEntry entry;
  std::map<std::string, locale_core::HimmGrid> maps;
};

Measured measure(const locale_localization::LocaleRecogniser& recogniser, const locale_topology::LocaleDatabase& db,
                 const std::vector<Query>& queries)
{
  int right = 0;
  double seconds = 0.0;
  for (const Query& q : queries)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = recogniser.recognise(q.maps, q.entry.type);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    right += r.nearest >= 0 && db.locales()[r.nearest].id == q.entry.locale;
  }
  return { 1000.0 * seconds / queries.size(), static_cast<double>(right) / queries.size() };
}
}  // namespace

int main(int argc, char** argv)
{
  if (locale_core::answeredHelp(argc, argv, kUsage))
    return 0;
  std::vector<std::string> datasets;
  std::vector<int> sizes{ 200, 1000, 5000 };
  int queries = 100;
  std::vector<int> candidates{ 20 };
  int coarse_candidates = locale_localization::RecogniserOptions().coarse_candidates;
  int coarse_factor = locale_localization::RecogniserOptions().coarse_factor;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0)
    {
      datasets.push_back(a);
      continue;
    }
    if (i + 1 >= argc)
    {
      std::cerr << kUsage;
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--sizes")
      sizes = parseSizes(v);
    else if (a == "--queries")
      queries = std::atoi(v.c_str());
    else if (a == "--candidates")
      candidates = parseSizes(v);
    else if (a == "--coarse-factor")
      coarse_factor = std::atoi(v.c_str());
    else if (a == "--coarse-candidates")
      coarse_candidates = std::atoi(v.c_str());
    else if (a == "--seed")
      seed = static_cast<unsigned>(std::atoi(v.c_str()));
    else
    {
      std::cerr << kUsage;
      return 2;
    }
  }
  if (datasets.empty() || queries < 1 || candidates.empty() ||
      std::any_of(candidates.begin(), candidates.end(), [](int k) { return k < 1; }) || sizes.empty() ||
      std::any_of(sizes.begin(), sizes.end(), [](int s) { return s < 2; }))
  {
    std::cerr << kUsage;
    return 2;
  }
  try
  {
    std::vector<PoolEntry> pool;
    for (const std::string& d : datasets)
    {
      const locale_core::DatasetIndex index = locale_core::readDatasetIndex((fs::path(d) / "index.csv").string());
      const std::string building = fs::path(d).lexically_normal().parent_path().filename().string() + "/" +
                                   fs::path(d).lexically_normal().filename().string();
      for (const auto& row : index.rows)
        pool.push_back({ building + ":" + row.locale_id, row.locale_type,
                         fs::absolute(fs::path(d) / row.map_name).string() });
    }
    // Whole locales in a random order, each with one or two map sets kept back as queries: a database of N
    // map sets is the other map sets of the first locales, to N; its queries are those locales' kept-back
    // map sets (a building whose every locale was mapped some times, one visit asked about).
    std::map<std::string, std::vector<PoolEntry>> by_locale;
    for (const PoolEntry& e : pool)
      by_locale[e.locale].push_back(e);
    std::vector<std::string> order;
    for (const auto& [id, entries] : by_locale)
      if (entries.size() >= 2)
        order.push_back(id);
    std::mt19937 rng(seed);
    std::shuffle(order.begin(), order.end(), rng);
    for (int size : sizes)
    {
      std::vector<PoolEntry> rest, asked;
      for (const std::string& id : order)
      {
        if (static_cast<int>(rest.size()) >= size)
          break;
        const auto& entries = by_locale[id];
        const size_t kept = entries.size() >= 3 ? 2 : 1;  // two queries of a locale that keeps two patterns
        asked.insert(asked.end(), entries.begin(), entries.begin() + static_cast<long>(kept));
        for (size_t k = kept; k < entries.size() && static_cast<int>(rest.size()) < size; ++k)
          rest.push_back(entries[k]);
      }
      std::shuffle(asked.begin(), asked.end(), rng);
      if (asked.size() > static_cast<size_t>(queries))
        asked.resize(queries);
      if (static_cast<int>(rest.size()) < size || asked.empty())
      {
        std::cout << "{\"bench\": \"recognition_time_" << size << "\", \"ours\": null, \"peer\": null, \"unit\": \"ms\", "
                  << "\"ratio\": null, \"note\": \"the pool holds " << pool.size() << " map sets, too few for " << size
                  << "\"}" << std::endl;
        continue;
      }
      locale_topology::LocaleDatabase db;
      db.name = "pooled";
      std::map<std::string, std::vector<std::string>> patterns;
      std::map<std::string, std::string> type_of;
      for (int k = 0; k < size; ++k)
      {
        patterns[rest[k].locale].push_back(rest[k].path);
        type_of[rest[k].locale] = rest[k].type;
      }
      for (const auto& [id, paths] : patterns)
      {
        locale_topology::Locale l;
        l.id = id;
        l.type = locale_topology::localeTypeOf(type_of[id]);
        l.patterns = paths;
        db.addLocale(l);
      }
      std::vector<Query> loaded;  // read once, recognised by each recogniser
      for (const PoolEntry& q : asked)
        loaded.push_back({ q, locale_core::loadLocaleMapSet(q.path) });
      const auto t0 = std::chrono::steady_clock::now();
      const locale_localization::LocaleRecogniser exhaustive(db, "", locale_localization::RecogniserOptions());
      const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Measured peer = measure(exhaustive, db, loaded);
      std::vector<Measured> staged;
      for (int k : candidates)
      {
        locale_localization::RecogniserOptions options;
        options.candidates = k;
        options.coarse_candidates = std::max(k, coarse_candidates);
        options.coarse_factor = coarse_factor;
        staged.push_back(measure(locale_localization::LocaleRecogniser(db, "", options), db, loaded));
      }
      const Measured& ours = staged.front();
      std::cout << "{\"bench\": \"recognition_time_" << size << "\", \"ours\": " << ours.ms << ", \"peer\": " << peer.ms
                << ", \"unit\": \"ms per recognition\", \"ratio\": " << (ours.ms > 0 ? peer.ms / ours.ms : 0.0)
                << ", \"peer_name\": \"exhaustive aligned matching (every map set)\", \"accuracy_ours\": " << ours.right
                << ", \"accuracy_peer\": " << peer.right << ", \"candidates\": " << candidates.front()
                << ", \"coarse_candidates\": " << coarse_candidates << ", \"coarse_factor\": " << coarse_factor
                << ", \"map_sets\": " << size << ", \"locales\": " << db.locales().size()
                << ", \"queries\": " << asked.size() << ", \"datasets\": " << datasets.size()
                << ", \"load_s\": " << load_s;
      if (candidates.size() > 1)
      {
        std::cout << ", \"by_candidates\": {";
        for (size_t i = 0; i < candidates.size(); ++i)
          std::cout << (i ? ", " : "") << "\"" << candidates[i] << "\": {\"ms\": " << staged[i].ms
                    << ", \"accuracy\": " << staged[i].right << "}";
        std::cout << "}";
      }
      std::cout << "}" << std::endl;
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "scale_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
