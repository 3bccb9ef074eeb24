#include "locale_features/locale_model.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace locale_features
{
locale_core::HimmGrid fuseVisits(const std::vector<const locale_core::HimmGrid*>& visits)
{
  if (visits.empty())
    throw std::invalid_argument("fusing visits: no visit to fuse");
  const locale_core::GridGeometry& geometry = visits.front()->geometry();
  const std::size_t cells = visits.front()->cells().size();
  std::vector<int> sum(cells, 0), seen(cells, 0);
  for (const locale_core::HimmGrid* v : visits)
  {
    if (v->geometry() != geometry)
      throw std::invalid_argument("fusing visits: grids of different geometry (" + std::to_string(v->width()) + " x " +
                                  std::to_string(v->height()) + " and " + std::to_string(geometry.width) + " x " +
                                  std::to_string(geometry.height) + ", or placed differently)");
    const std::vector<uint8_t>& c = v->cells();
    for (std::size_t k = 0; k < cells; ++k)
      if (c[k] > 0)
      {
        sum[k] += c[k];
        ++seen[k];
      }
  }
  std::vector<uint8_t> fused(cells, 0);
  for (std::size_t k = 0; k < cells; ++k)
    if (seen[k] > 0)  // rounded to the nearest, and a sensed cell stays sensed
      fused[k] = static_cast<uint8_t>(std::max(1, (2 * sum[k] + seen[k]) / (2 * seen[k])));
  locale_core::HimmGrid out(geometry);
  out.assign(fused);
  return out;
}

MapSet fuseMapSets(const std::vector<const MapSet*>& sets)
{
  if (sets.empty())
    throw std::invalid_argument("fusing map sets: no map set to fuse");
  std::map<std::string, std::vector<const locale_core::HimmGrid*>> by_sensor;
  for (const MapSet* set : sets)
    for (const auto& [sensor, grid] : *set)
      by_sensor[sensor].push_back(&grid);
  MapSet out;
  for (const auto& [sensor, grids] : by_sensor)
    out.emplace(sensor, fuseVisits(grids));
  return out;
}

LocaleModelClassifier::LocaleModelClassifier(std::vector<MapSet> sets, std::vector<int> y, int classes,
                                             MatchOptions options)
  : sets_(std::move(sets)), y_(std::move(y)), classes_(classes), options_(std::move(options))
{
  if (sets_.size() != y_.size())
    throw std::invalid_argument("locale models: " + std::to_string(sets_.size()) + " map sets but " +
                                std::to_string(y_.size()) + " labels");
  for (int label : y_)
    if (label < 0 || label >= classes_)
      throw std::invalid_argument("locale models: label " + std::to_string(label) + " outside 0.." +
                                  std::to_string(classes_ - 1));
  queries_.reserve(sets_.size());
  for (const MapSet& set : sets_)
    queries_.push_back(prepareMaps(set, options_));
}

std::vector<PreparedMaps> LocaleModelClassifier::models(const std::vector<int>& training) const
{
  std::vector<std::vector<const MapSet*>> of_class(static_cast<std::size_t>(classes_));
  std::vector<bool> taken(sets_.size(), false);
  for (int p : training)
  {
    if (p < 0 || static_cast<std::size_t>(p) >= sets_.size())
      throw std::out_of_range("locale models: training pattern " + std::to_string(p) + " of " +
                              std::to_string(sets_.size()));
    if (taken[static_cast<std::size_t>(p)])
      continue;
    taken[static_cast<std::size_t>(p)] = true;
    of_class[static_cast<std::size_t>(y_[static_cast<std::size_t>(p)])].push_back(&sets_[static_cast<std::size_t>(p)]);
  }
  std::vector<PreparedMaps> out(static_cast<std::size_t>(classes_));
  for (std::size_t k = 0; k < of_class.size(); ++k)
    if (!of_class[k].empty())
      out[k] = prepareMaps(fuseMapSets(of_class[k]), options_, false);
  return out;
}

std::vector<double> LocaleModelClassifier::distances(const std::vector<PreparedMaps>& models, int pattern) const
{
  if (pattern < 0 || static_cast<std::size_t>(pattern) >= queries_.size())
    throw std::out_of_range("locale models: pattern " + std::to_string(pattern) + " of " +
                            std::to_string(queries_.size()));
  std::vector<double> out(models.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < models.size(); ++k)
    if (!models[k].padded.empty())
      out[k] = matchDistance(models[k], queries_[static_cast<std::size_t>(pattern)], options_);
  return out;
}

int LocaleModelClassifier::nearest(const std::vector<PreparedMaps>& models, int pattern) const
{
  const std::vector<double> d = distances(models, pattern);
  int best = -1;
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d[k] < std::numeric_limits<double>::infinity() && (best < 0 || d[k] < d[static_cast<std::size_t>(best)]))
      best = static_cast<int>(k);
  return best;
}

}  // namespace locale_features
