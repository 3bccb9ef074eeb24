#include "locale_localization/recogniser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "locale_core/locale_map_io.h"

namespace locale_localization
{
namespace
{
double matchDistance(const locale_features::PreparedMaps& a, const locale_features::PreparedMaps& b,
                     const locale_features::MatchOptions& options)
{
  const auto r = locale_features::matchMaps(a, b, options);
  double d = 0.0;
  for (double s : r.similarity)
    d += 1.0 - s;
  return d;
}

std::map<std::string, locale_core::HimmGrid> loadMapSet(const std::string& base, const std::string& relative)
{
  const std::string path = relative.empty() || relative[0] == '/' ? relative : base + "/" + relative;
  const size_t slash = path.find_last_of('/');
  const std::string directory = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::map<std::string, locale_core::HimmGrid> out;
  for (auto& g : locale_core::loadLocaleMaps(directory, name))
    out.emplace(g.sensor, std::move(g.grid));
  return out;
}
}  // namespace

LocaleRecogniser::LocaleRecogniser(const locale_topology::LocaleDatabase& db, const std::string& base_directory,
                                   const RecogniserOptions& options)
  : db_(db), options_(options)
{
  if (!(options.temperature > 0.0) || !(options.other_type_likelihood > 0.0 && options.other_type_likelihood <= 1.0) ||
      !(options.rejection_quantile >= 0.0 && options.rejection_quantile <= 1.0))
    throw std::invalid_argument("recogniser: temperature > 0, other_type_likelihood within (0, 1] and "
                                "rejection_quantile within [0, 1] are required");
  for (size_t c = 0; c < db.locales().size(); ++c)
    for (const std::string& p : db.locales()[c].patterns)
    {
      try
      {
        patterns_.push_back(locale_features::prepareMaps(loadMapSet(base_directory, p), options.match));
      }
      catch (const std::exception& e)
      {
        throw std::runtime_error("locale '" + db.locales()[c].id + "', pattern '" + p + "': " + e.what());
      }
      pattern_locale_.push_back(static_cast<int>(c));
    }
  // The lab's rejection rule, on training data only: each pattern's distance to its nearest same-locale one.
  std::vector<double> nearest;
  for (size_t i = 0; i < patterns_.size(); ++i)
  {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < patterns_.size(); ++j)
      if (j != i && pattern_locale_[j] == pattern_locale_[i])
        best = std::min(best, matchDistance(patterns_[i], patterns_[j], options.match));
    if (std::isfinite(best))
      nearest.push_back(best);
  }
  if (!nearest.empty())
  {
    std::sort(nearest.begin(), nearest.end());
    const double at = options.rejection_quantile * (nearest.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(at)), hi = std::min(nearest.size() - 1, lo + 1);
    default_threshold_ = nearest[lo] + (at - lo) * (nearest[hi] - nearest[lo]);
  }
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
  const locale_features::PreparedMaps query = locale_features::prepareMaps(maps, options_.match);
  for (size_t i = 0; i < patterns_.size(); ++i)
  {
    const int c = pattern_locale_[i];
    const auto& type = db_.locales()[c].type;
    if (!type_hint.empty() && locale_topology::toString(type) != type_hint)
      continue;  // only the hinted type competes for the nearest pattern
    out.distance[c] = std::min(out.distance[c], matchDistance(query, patterns_[i], options_.match));
  }
  const auto nearest = std::min_element(out.distance.begin(), out.distance.end());
  if (!std::isfinite(*nearest))
  {
    out.unknown = true;
    return out;
  }
  out.nearest = static_cast<int>(nearest - out.distance.begin());
  const double learned = db_.locales()[out.nearest].rejection_distance;
  out.threshold = learned > 0.0 ? learned : default_threshold_;
  out.unknown = out.threshold > 0.0 && *nearest > out.threshold;
  if (out.unknown)
    return out;  // no information: the likelihood stays uniform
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
