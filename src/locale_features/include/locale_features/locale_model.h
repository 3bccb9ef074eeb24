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
 * @brief Map set `b` turned and shifted onto `a` by the fit of matchMaps(a, b) (its rotation about the grid
 * centre, then its shift in cells), resampled to the nearest cell; what falls outside the grid is lost
 * and what comes in from outside is never sensed.
 */
MapSet alignOnto(const MapSet& b, const MatchResult& fit);

/**
 * @brief The nearest-model rule over patterns (map sets) of known classes. A class's training patterns are
 * fused into one model per direction: each is aligned onto the first pattern of a model it fits as well
 * within the query search's turn (MatchOptions::max_rotation_deg) as over the full circle (within 0.02 of
 * similarity), or starts a model of its own, so a doorway passed both ways is two models, each seen from
 * its side. A pattern
 * goes to the class with the model at the least matchDistance (the model aligned to, the pattern turned and
 * shifted onto it). Each pattern's maps are prepared once, with their rotations; the alignments of each
 * class's patterns onto one another are found once; models are prepared per training set.
 */
class LocaleModelClassifier
{
public:
  /// @throws std::invalid_argument for sizes that do not agree, a label outside 0..classes-1, or bad options.
  LocaleModelClassifier(std::vector<MapSet> sets, std::vector<int> y, int classes, MatchOptions options);

  /// Per class, its models from the patterns `training` (a pattern named twice counts once); a class with
  /// no training pattern has none (never nearest).
  using Models = std::vector<std::vector<PreparedMaps>>;
  Models models(const std::vector<int>& training) const;

  /// The class of the model nearest to pattern `pattern`'s maps; -1 if no class has a model.
  int nearest(const Models& models, int pattern) const;

  /// Per class, the least matchDistance of pattern `pattern` to its models (a class without one: infinity).
  std::vector<double> distances(const Models& models, int pattern) const;

private:
  std::vector<MapSet> sets_;
  std::vector<int> y_;
  int classes_;
  MatchOptions options_;
  std::size_t align_;                  // the alignment sensor's place in options_.sensors
  std::vector<PreparedMaps> queries_;  // per pattern, with rotations
  /// Pattern i aligned onto pattern j of the same class: within the query search's turn, and the alignment
  /// sensor's similarity of the best fit over the full circle.
  struct PairFit
  {
    MatchResult in_range;
    double full_circle_similarity = 0.0;
  };
  std::vector<std::map<std::size_t, PairFit>> fit_;  ///< fit_[i][j]; empty across classes
};

}  // namespace locale_features
