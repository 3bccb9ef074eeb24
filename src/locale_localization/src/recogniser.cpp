#include "locale_localization/recogniser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "locale_classify/evaluation.h"
#include "locale_core/locale_map_io.h"

namespace locale_localization
{
LocaleRecogniser::LocaleRecogniser(const locale_topology::LocaleDatabase& db, const std::string& base_directory,
                                   const RecogniserOptions& options)
  : db_(db), options_(options)
{
  if (!(options.temperature > 0.0) || !(options.other_type_likelihood > 0.0 && options.other_type_likelihood <= 1.0) ||
      !(options.rejection_quantile >= 0.0 && options.rejection_quantile <= 1.0) ||
      !(options.min_rejection_distance >= 0.0 && std::isfinite(options.min_rejection_distance)))
    throw std::invalid_argument("recogniser: temperature > 0, other_type_likelihood within (0, 1], "
                                "rejection_quantile within [0, 1] and a finite min_rejection_distance >= 0 are "
                                "required");
  if (options.door_match.sensors != options.room_match.sensors ||
      options.door_match.align_sensor != options.room_match.align_sensor)
    throw std::invalid_argument("recogniser: door and room matching must compare the same sensors and align by "
                                "the same one");
  for (size_t c = 0; c < db.locales().size(); ++c)
    for (const std::string& p : db.locales()[c].patterns)
    {
      try
      {
        const std::string path = !p.empty() && p[0] == '/' ? p : base_directory + "/" + p;
        const auto maps = locale_core::loadLocaleMapSet(path);
        patterns_.push_back(locale_features::prepareMaps(maps, matchOf(static_cast<int>(c))));
        pattern_geometry_.emplace(static_cast<int>(c), maps.at(options.door_match.align_sensor).geometry());
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error("locale '" + db.locales()[c].id + "', pattern '" + p + "': " + e.what());
      }
      pattern_locale_.push_back(static_cast<int>(c));
    }
  // The lab's rejection rule, on training data only: each pattern's distance to its nearest same-locale
  // one. Only those distances are needed; the others stay infinite.
  const Eigen::Index n = static_cast<Eigen::Index>(patterns_.size());
  Eigen::MatrixXd same = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j)
      if (pattern_locale_[i] == pattern_locale_[j])
        same(i, j) = same(j, i) = locale_features::matchDistance(patterns_[i], patterns_[j], matchOf(pattern_locale_[i]));
  same_locale_distance_ = std::move(same);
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
  // The query prepared once for each type that competes, with that type's matching; the patterns are
  // turned onto it, so it needs no rotated copies.
  std::map<locale_topology::LocaleType, locale_features::PreparedMaps> query;
  for (size_t i = 0; i < patterns_.size(); ++i)
  {
    const int c = pattern_locale_[i];
    const auto type = db_.locales()[c].type;
    if (!type_hint.empty() && locale_topology::toString(type) != type_hint)
      continue;  // only the hinted type competes for the nearest pattern
    auto q = query.find(type);
    if (q == query.end())
      q = query.emplace(type, locale_features::prepareMaps(maps, matchOf(c), false)).first;
    out.distance[c] = std::min(out.distance[c], locale_features::matchDistance(q->second, patterns_[i], matchOf(c)));
  }
  const auto nearest = std::min_element(out.distance.begin(), out.distance.end());
  if (!std::isfinite(*nearest))
  {
    out.unknown = true;
    return out;
  }
  out.nearest = static_cast<int>(nearest - out.distance.begin());
  const double learned = db_.locales()[out.nearest].rejection_distance;
  out.threshold = std::max(learned > 0.0 ? learned : default_threshold_, options_.min_rejection_distance);
  out.unknown = out.threshold > 0.0 && *nearest > out.threshold;
  if (out.unknown)
  {
    // No locale's map is like it: no information among the hinted type, but the hint still tells the type.
    for (size_t c = 0; c < n; ++c)
      if (!type_hint.empty() && locale_topology::toString(db_.locales()[c].type) != type_hint)
        out.likelihood[c] = options_.other_type_likelihood;
    return out;
  }
  for (size_t c = 0; c < n; ++c)
  {
    if (std::isfinite(out.distance[c]))
      out.likelihood[c] = std::exp(-(out.distance[c] - *nearest) / options_.temperature);
    else
      out.likelihood[c] = options_.other_type_likelihood;  // the other type, or no patterns to compare
  }
  return out;
}

}  // namespace locale_localization
