#include "locale_localization/recogniser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "locale_classify/evaluation.h"
#include "locale_core/locale_map_io.h"
#include "locale_localization/candidate_index.h"

namespace locale_localization
{
LocaleRecogniser::LocaleRecogniser(const locale_topology::LocaleDatabase& db, const std::string& base_directory,
                                   const RecogniserOptions& options)
  : db_(db), options_(options)
{
  if (!(options.temperature > 0.0) || !(options.other_type_likelihood > 0.0 && options.other_type_likelihood <= 1.0) ||
      !(options.rejection_quantile >= 0.0 && options.rejection_quantile <= 1.0) ||
      !(options.min_rejection_distance >= 0.0 && std::isfinite(options.min_rejection_distance)) ||
      !(options.unknown_evidence >= 0.0 && options.unknown_evidence <= 1.0))
    throw std::invalid_argument("recogniser: temperature > 0, other_type_likelihood within (0, 1], "
                                "rejection_quantile within [0, 1], a finite min_rejection_distance >= 0 and "
                                "unknown_evidence within [0, 1] are required");
  if (options.door_match.sensors != options.room_match.sensors ||
      options.door_match.align_sensor != options.room_match.align_sensor)
    throw std::invalid_argument("recogniser: door and room matching must compare the same sensors and align by "
                                "the same one");
  if (options.candidates < 0 || (options.candidates > 0 && (options.coarse_candidates < options.candidates ||
                                                             options.coarse_factor < 1)))
    throw std::invalid_argument("recogniser: candidates is 0 (every pattern) or a count > 0 with coarse_candidates "
                                ">= candidates and a coarse_factor >= 1, not " + std::to_string(options.candidates) +
                                ", " + std::to_string(options.coarse_candidates) + ", " +
                                std::to_string(options.coarse_factor));
  // The coarse matching: the same search over the same metres and degrees in fewer, larger cells.
  auto coarse = [&](locale_features::MatchOptions m) {
    m.max_shift_cells = (m.max_shift_cells + options.coarse_factor - 1) / options.coarse_factor;
    m.blur_sigma_cells = std::max(0.5, m.blur_sigma_cells / options.coarse_factor);
    m.rotation_step_deg *= 2.0;  // a 2 degree turn moves a coarse map's edge by under a cell
    return m;
  };
  coarse_door_match_ = coarse(options.door_match);
  coarse_room_match_ = coarse(options.room_match);
  // The lab's rejection rule, on training data only: each pattern's distance to its nearest same-locale
  // one. Only those distances are needed; the others stay infinite. A locale's patterns are prepared with
  // their rotations as well while its own pairs are matched, then only without.
  struct Pair
  {
    int i, j;
    double distance;
  };
  std::vector<Pair> same_pairs;
  std::map<locale_topology::LocaleType, std::vector<Eigen::VectorXd>> descriptors;
  for (size_t c = 0; c < db.locales().size(); ++c)
  {
    const int first = static_cast<int>(patterns_.size());
    const auto type = db.locales()[c].type;
    std::vector<locale_features::PreparedMaps> turned;
    for (const std::string& p : db.locales()[c].patterns)
    {
      try
      {
        const std::string path = !p.empty() && p[0] == '/' ? p : base_directory + "/" + p;
        const auto maps = locale_core::loadLocaleMapSet(path);
        const locale_features::MatchOptions& match = matchOf(static_cast<int>(c));
        patterns_.push_back(locale_features::prepareMaps(maps, match, false));
        if (db.locales()[c].patterns.size() > 1)
          turned.push_back(locale_features::prepareMaps(maps, match, true));
        if (options.candidates > 0)
        {
          descriptors[type].push_back(globalDescriptor(maps, match.sensors));
          coarse_patterns_.push_back(locale_features::prepareMaps(coarseMaps(maps, options.coarse_factor),
                                                                  coarseMatchOf(static_cast<int>(c)), false));
        }
        pattern_geometry_.emplace(static_cast<int>(c), maps.at(options.door_match.align_sensor).geometry());
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error("locale '" + db.locales()[c].id + "', pattern '" + p + "': " + e.what());
      }
      typed_patterns_[type].push_back(static_cast<int>(pattern_locale_.size()));
      pattern_locale_.push_back(static_cast<int>(c));
    }
    for (int i = 0; i < static_cast<int>(turned.size()); ++i)
      for (int j = i + 1; j < static_cast<int>(turned.size()); ++j)
        same_pairs.push_back({ first + i, first + j,
                               locale_features::matchDistance(patterns_[first + i], turned[j],
                                                              matchOf(static_cast<int>(c))) });
  }
  const Eigen::Index n = static_cast<Eigen::Index>(patterns_.size());
  Eigen::MatrixXd same = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  for (const Pair& pair : same_pairs)
    same(pair.i, pair.j) = same(pair.j, pair.i) = pair.distance;
  same_locale_distance_ = std::move(same);
  for (const auto& [type, rows] : descriptors)
  {
    Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), rows.front().size());
    for (size_t r = 0; r < rows.size(); ++r)
      m.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
    candidate_index_[type] = std::make_unique<CandidateIndex>(m);
  }
  default_threshold_ = thresholdAt(options.rejection_quantile);
}

double LocaleRecogniser::thresholdAt(double quantile) const
{
  std::vector<int> all(patterns_.size());
  std::iota(all.begin(), all.end(), 0);
  try
  {
    return locale_classify::rejectionThreshold(same_locale_distance_, pattern_locale_, all, quantile);
  }
  catch (const std::invalid_argument&)
  {
    return 0.0;  // no locale has two patterns: nothing to learn a threshold from, no rejection
  }
}

void LocaleRecogniser::setDecision(double temperature, double rejection_quantile, double min_rejection_distance)
{
  if (!(temperature > 0.0) || !std::isfinite(temperature) || !(rejection_quantile >= 0.0 && rejection_quantile <= 1.0) ||
      !(min_rejection_distance >= 0.0 && std::isfinite(min_rejection_distance)))
    throw std::invalid_argument("recogniser: temperature > 0, rejection_quantile within [0, 1] and a finite "
                                "min_rejection_distance >= 0 are required");
  options_.temperature = temperature;
  options_.rejection_quantile = rejection_quantile;
  options_.min_rejection_distance = min_rejection_distance;
  default_threshold_ = thresholdAt(rejection_quantile);
}

const locale_features::MatchOptions& LocaleRecogniser::matchOf(int locale) const
{
  return db_.locales()[locale].type == locale_topology::LocaleType::kRoom ? options_.room_match
                                                                          : options_.door_match;
}

const locale_features::MatchOptions& LocaleRecogniser::coarseMatchOf(int locale) const
{
  return db_.locales()[locale].type == locale_topology::LocaleType::kRoom ? coarse_room_match_ : coarse_door_match_;
}

bool LocaleRecogniser::patternOrigin(int c, double* x, double* y) const
{
  const auto g = pattern_geometry_.find(c);
  if (g == pattern_geometry_.end())
    return false;
  *x = g->second.origin_x;
  *y = g->second.origin_y;
  return true;
}

Recognition LocaleRecogniser::recognise(const std::map<std::string, locale_core::HimmGrid>& maps,
                                        const std::string& type_hint) const
{
  if (!type_hint.empty() && type_hint != "door" && type_hint != "room")
    throw std::invalid_argument("a type hint is 'door', 'room' or empty, not '" + type_hint + "'");
  const size_t n = db_.locales().size();
  Recognition out;
  out.distance.assign(n, std::numeric_limits<double>::infinity());
  out.likelihood.assign(n, 1.0);
  if (patterns_.empty())
  {
    out.unknown = true;
    return out;
  }
  // The query prepared once, with its rotations, for each type that competes, with that type's
  // matching, and turned onto each pattern it is aligned with: every one of the type's, or the candidates.
  // With the candidate stage, the query's descriptor and coarse maps, once (both types compare the same
  // sensors).
  Eigen::VectorXd descriptor;
  std::map<std::string, locale_core::HimmGrid> coarse_maps;
  if (options_.candidates > 0)
  {
    descriptor = globalDescriptor(maps, options_.door_match.sensors);
    coarse_maps = coarseMaps(maps, options_.coarse_factor);
  }
  std::vector<bool> was_aligned(n, false);
  for (const auto& [type, rows] : typed_patterns_)
  {
    if (!type_hint.empty() && locale_topology::toString(type) != type_hint)
      continue;  // only the hinted type competes for the nearest pattern
    const locale_features::MatchOptions& match = matchOf(pattern_locale_[rows.front()]);
    const locale_features::PreparedMaps query = locale_features::prepareMaps(maps, match, true);
    std::vector<int> aligned = rows;
    if (options_.candidates > 0)
    {
      aligned.clear();
      for (int r : candidate_index_.at(type)->nearest(descriptor, options_.coarse_candidates))
        aligned.push_back(rows[r]);
      if (static_cast<int>(aligned.size()) > options_.candidates)
      {
        const locale_features::MatchOptions& coarse_match = coarseMatchOf(pattern_locale_[rows.front()]);
        const locale_features::PreparedMaps coarse_query = locale_features::prepareMaps(coarse_maps, coarse_match, true);
        std::vector<std::pair<double, int>> ranked;
        for (int i : aligned)
          ranked.emplace_back(locale_features::matchDistance(coarse_patterns_[i], coarse_query, coarse_match), i);
        std::partial_sort(ranked.begin(), ranked.begin() + options_.candidates, ranked.end());
        aligned.clear();
        for (int k = 0; k < options_.candidates; ++k)
          aligned.push_back(ranked[k].second);
      }
    }
    for (int i : aligned)
    {
      const int c = pattern_locale_[i];
      was_aligned[c] = true;
      out.distance[c] = std::min(out.distance[c], locale_features::matchDistance(patterns_[i], query, match));
    }
    if (options_.candidates > 0)
    {
      double farthest = 0.0;  // of the aligned locales' distances (each its nearest aligned pattern's)
      for (int i : aligned)
        farthest = std::max(farthest, out.distance[pattern_locale_[i]]);
      for (int i : rows)  // the type's locales without a candidate: at least as far as the farthest one
        if (!was_aligned[pattern_locale_[i]])
          out.distance[pattern_locale_[i]] = farthest;
    }
  }
  // The nearest locale is one whose pattern was aligned (a locale passed over only shares the farthest
  // candidate's distance).
  int best = -1;
  for (size_t c = 0; c < n; ++c)
    if (was_aligned[c] && (best < 0 || out.distance[c] < out.distance[best]))
      best = static_cast<int>(c);
  if (best < 0 || !std::isfinite(out.distance[best]))
  {
    out.unknown = true;
    return out;
  }
  out.nearest = best;
  const double nearest = out.distance[best];
  const double learned = db_.locales()[out.nearest].rejection_distance;
  out.threshold = std::max(learned > 0.0 ? learned : default_threshold_, options_.min_rejection_distance);
  out.unknown = out.threshold > 0.0 && nearest > out.threshold;
  if (out.unknown && options_.unknown_evidence <= 0.0)
  {
    // No locale's map is like it: no information among the hinted type, but the hint still tells the type.
    for (size_t c = 0; c < n; ++c)
      if (!type_hint.empty() && locale_topology::toString(db_.locales()[c].type) != type_hint)
        out.likelihood[c] = options_.other_type_likelihood;
    return out;
  }
  const double weight = out.unknown ? options_.unknown_evidence : 1.0;
  for (size_t c = 0; c < n; ++c)
  {
    if (std::isfinite(out.distance[c]))
      out.likelihood[c] = std::exp(-weight * (out.distance[c] - nearest) / options_.temperature);
    else
      out.likelihood[c] = options_.other_type_likelihood;  // the other type, or no patterns to compare
  }
  return out;
}

}  // namespace locale_localization
