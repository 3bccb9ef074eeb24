/**
 * @file recogniser.h
 * @brief Locale recognition from a map set (ROS-free): the lab's best pipeline, aligned map matching with
 * a nearest-neighbour rule, turned into per-locale likelihoods for the belief filter, with rejection of
 * locales never seen in training.
 */
#pragma once

#include <Eigen/Core>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_features/map_matching.h"
#include "locale_localization/candidate_index.h"
#include "locale_topology/locale_database.h"

namespace locale_localization
{
struct RecogniserOptions
{
  /// The matching of a query against door patterns and against room patterns: by default the lab's
  /// aligned_1nn (sonar aligns, vision compared at that alignment) for both; each type may have its own
  /// (over what both maps sensed only, a full-circle search), but both must compare the same sensors.
  locale_features::MatchOptions door_match, room_match;
  /// Likelihood exp(-(d - d_nearest) / temperature) of a locale whose nearest pattern is at match distance d.
  double temperature = 0.05;
  /// Likelihood of a locale of the other type than the hint (a door map is rarely a room).
  double other_type_likelihood = 1e-3;
  /// Rejection: when a locale has no learned rejection distance, this quantile of the training patterns'
  /// distances to their nearest same-locale pattern is the threshold (the lab's rule).
  double rejection_quantile = 0.95;
  /// No map nearer than this to a locale's pattern is rejected (match distance; 0: the learned rule alone). A
  /// building taught with a few visits of each locale learns a tight rejection distance from them: a robot's
  /// own later visit, along another path, lies farther.
  double min_rejection_distance = 0.0;
  /// What a rejected map (beyond the rejection distance) still says: its likelihood tempered by this
  /// power, exp(-unknown_evidence (d - d_nearest) / temperature). 0: nothing (uniform over the hinted
  /// type, the belief stays at its prior); 1: as much as a map within it; 0.5: half (route_bench: the
  /// default world's routes 98.7 % right with the priors at 0, 100 % at 0.5). A locale's own map lies beyond
  /// the rejection distance now and then (the 95 % quantile rejects 1 in 20 by design), and its nearest
  /// pattern is still mostly right; a place the database does not have is then drawn towards its nearest.
  double unknown_evidence = 0.5;
  /// The candidate stage, for buildings of thousands of map sets: 0 aligns the query with every pattern
  /// of the competing type. k > 0: the `coarse_candidates` patterns nearest to it by their global
  /// descriptors (candidate_index.h, a k-d tree) are aligned at `coarse_factor` times coarser resolution,
  /// and the k best of those at full resolution; a locale with no pattern among the k is taken to lie as
  /// far as the farthest of them.
  int candidates = 0;
  int coarse_candidates = 200;
  int coarse_factor = 2;
};

struct Recognition
{
  std::vector<double> distance;    ///< per locale (database order): to its nearest pattern; +inf without patterns
  std::vector<double> likelihood;  ///< per locale; when unknown uniform over the hinted type (the other type low)
  int nearest = -1;                ///< the locale of the nearest pattern
  bool unknown = false;            ///< the nearest pattern is farther than the rejection distance
  double threshold = 0.0;          ///< the rejection distance used
};

class LocaleRecogniser
{
public:
  /**
   * @brief Loads and prepares every locale's training map sets (paths relative to `base_directory`).
   * @throws std::runtime_error naming a map set that cannot be read; std::invalid_argument for bad options.
   */
  LocaleRecogniser(const locale_topology::LocaleDatabase& db, const std::string& base_directory,
                   const RecogniserOptions& options = RecogniserOptions());

  /// @param type_hint "door", "room", or "" (no hint). @throws std::invalid_argument for another hint.
  Recognition recognise(const std::map<std::string, locale_core::HimmGrid>& maps, const std::string& type_hint) const;

  int patterns() const { return static_cast<int>(patterns_.size()); }
  /// Where locale `c`'s training grids lie in its frame: the origin (x, y) of its first pattern's
  /// alignment grid. A live grid compared with them is taken to cover the same ground. False without patterns.
  bool patternOrigin(int c, double* x, double* y) const;
  /// The threshold of a locale without a learned rejection distance (0 with fewer than two patterns of a locale).
  double defaultThreshold() const { return default_threshold_; }
  /**
   * @brief A new temperature, rejection quantile and rejection floor (a user tuning them live) without
   * reloading the patterns: the default threshold is the new quantile of the same training distances.
   * @throws std::invalid_argument for a temperature that is not > 0, a quantile outside [0, 1] or a floor
   * that is negative or not finite; nothing changes then.
   */
  void setDecision(double temperature, double rejection_quantile, double min_rejection_distance);
  const RecogniserOptions& options() const { return options_; }

private:
  locale_topology::LocaleDatabase db_;
  RecogniserOptions options_;
  /// Prepared without their rotated copies (the query is turned onto each instead): a pattern then
  /// takes about a twentieth of the memory, what lets a recogniser hold thousands.
  std::vector<locale_features::PreparedMaps> patterns_;
  /// Per locale type with patterns: its candidate index (rows in the order of its patterns below).
  std::map<locale_topology::LocaleType, std::unique_ptr<CandidateIndex>> candidate_index_;
  std::map<locale_topology::LocaleType, std::vector<int>> typed_patterns_;
  /// With candidates: every pattern at coarse_factor times coarser resolution, and the matching there.
  std::vector<locale_features::PreparedMaps> coarse_patterns_;
  locale_features::MatchOptions coarse_door_match_, coarse_room_match_;
  std::vector<int> pattern_locale_;
  std::map<int, locale_core::GridGeometry> pattern_geometry_;  ///< per locale with patterns: its first one's
  double default_threshold_ = 0.0;
  Eigen::MatrixXd same_locale_distance_;  ///< between training patterns of one locale (others +inf)

  const locale_features::MatchOptions& matchOf(int locale) const;
  const locale_features::MatchOptions& coarseMatchOf(int locale) const;
  double thresholdAt(double quantile) const;
};

}  // namespace locale_localization
