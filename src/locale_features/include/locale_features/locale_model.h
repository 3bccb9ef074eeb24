/**
 * @file locale_model.h
 * @brief A locale's model from all its training visits: their HIMM maps fused in the locale frame, and
 * the nearest model to one visit's maps. A visit that saw a locale in part (a room entered for a few
 * metres, a doorway passed one way) is compared with everything the locale's visits saw together, not
 * with each visit alone.
 */
#pragma once

#include <map>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_features/map_matching.h"

namespace locale_features
{
using MapSet = std::map<std::string, locale_core::HimmGrid>;

/**
 * @brief Per cell, the mean certainty of the visits that sensed it (certainty > 0), rounded to the
 * nearest; 0 where none did. A wall every visit saw stays certain, one a person made in one visit fades,
 * and what only some visits saw is kept.
 * @throws std::invalid_argument for no visits or grids of different geometry.
 */
locale_core::HimmGrid fuseVisits(const std::vector<const locale_core::HimmGrid*>& visits);

/// Per sensor, fuseVisits of the map sets' maps of that sensor (a set without it is left out of that
/// sensor's fusion). @throws std::invalid_argument for no sets.
MapSet fuseMapSets(const std::vector<const MapSet*>& sets);

/**
 * @brief The nearest-model rule over patterns (map sets) of known classes: the model of each class is
 * fuseMapSets of its training patterns, and a pattern goes to the class whose model is at the least
 * matchDistance (the model aligned to, the pattern turned and shifted onto it). Each pattern's maps are
 * prepared once, with their rotations; models are prepared per training set.
 */
class LocaleModelClassifier
{
public:
  /// @throws std::invalid_argument for sizes that do not agree, a label outside 0..classes-1, or bad options.
  LocaleModelClassifier(std::vector<MapSet> sets, std::vector<int> y, int classes, MatchOptions options);

  /// The classes' models from the patterns `training` (a pattern named twice counts once); a class with
  /// no training pattern has no model (an empty PreparedMaps: never nearest).
  std::vector<PreparedMaps> models(const std::vector<int>& training) const;

  /// The class of the model nearest to pattern `pattern`'s maps; -1 if no class has a model.
  int nearest(const std::vector<PreparedMaps>& models, int pattern) const;

  /// matchDistance of pattern `pattern` to each model (a class without one: infinity).
  std::vector<double> distances(const std::vector<PreparedMaps>& models, int pattern) const;

private:
  std::vector<MapSet> sets_;
  std::vector<int> y_;
  int classes_;
  MatchOptions options_;
  std::vector<PreparedMaps> queries_;  // per pattern, with rotations
};

}  // namespace locale_features
