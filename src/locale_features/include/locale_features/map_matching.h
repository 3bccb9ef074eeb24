/**
 * @file map_matching.h
 * @brief Aligned comparison of two locale map sets: a rotation- and shift-tolerant similarity.
 *
 * Maps of one locale are drawn in the locale's frame, but that frame is only as good as odometry: the
 * simulated robot's is up to 0.5 m and 15 degrees off. Moments are blind to where things are; an aligned
 * correlation is not. The sonar map finds the alignment (the rotation and shift with the highest
 * normalised cross-correlation); the other sensors' maps are then correlated at that same alignment.
 */
#pragma once

#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"

namespace locale_features
{
/// The defaults are the lab's aligned matching (its aligned_1nn), which the localizer uses too.
struct MatchOptions
{
  std::string align_sensor = "sonar";                  ///< the map whose correlation picks the alignment
  std::vector<std::string> sensors{ "sonar", "vision" };  ///< maps compared, each a similarity in 0..1
  /// Per sensor (same order), the CV at or above which a cell counts; 0: the sensor's default (sonar and
  /// infrared 8, vision 1: a vision map's cells are evidence of an edge at any certainty).
  std::vector<int> thresholds{};
  double max_rotation_deg = 20.0;  ///< searched both ways
  double rotation_step_deg = 2.0;
  int max_shift_cells = 20;        ///< searched both ways in x and y (0.2 m cells: 4 m)
  double blur_sigma_cells = 1.5;   ///< Gaussian blur before correlating: tolerance of small misplacement
  /// The alignment map's similarity over what both maps sensed only (cells of any certainty > 0): walls
  /// one map shows where the other never looked (a room seen in part, a doorway passed the other way) do
  /// not count against it. A shift whose shared sensed area is under `min_overlap` of the smaller map's
  /// sensed area scores 0; the similarity is multiplied by that share to the power `overlap_weight`.
  bool sensed_overlap_only = false;
  double min_overlap = 0.3;
  double overlap_weight = 0.5;
};

struct SpectrumPlans;  ///< FFTW plans of one transform size (map_matching.cpp)

/// One map set, blurred and rotated once for every searched angle.
struct PreparedMaps
{
  std::vector<cv::Mat> padded;                ///< per sensor: blurred, bordered by max_shift_cells of zeros
  std::vector<std::vector<cv::Mat>> rotated;  ///< per sensor, per angle: rotated and cropped by the shift margin
  /// The alignment search in the frequency domain: the normalised cross-correlation of cv::matchTemplate's
  /// TM_CCORR_NORMED, with each map's transforms made once here instead of for every pair and angle.
  cv::Mat padded_spectrum;                ///< FFTW half spectrum (CV_64FC2) of the padded alignment map, zero-filled square
  cv::Mat window_norm;                    ///< per shift (response row, column): root of the sum of squares under the template
  std::vector<cv::Mat> rotated_spectrum;  ///< per angle: half spectrum of the rotated, cropped alignment map
  std::vector<double> rotated_norm;       ///< per angle: root of its sum of squares (0: nothing of it left in view)
  const SpectrumPlans* plans = nullptr;   ///< the plans of its spectra's size, made once per size and kept
  /// With MatchOptions::sensed_overlap_only, the spectra of the alignment map's squares and of its sensed
  /// cells (0 or 1), padded and per angle as above, and the number of sensed cells in view per angle.
  cv::Mat padded_square_spectrum, padded_sensed_spectrum;
  std::vector<cv::Mat> rotated_square_spectrum, rotated_sensed_spectrum;
  double sensed_cells = 0.0;
  std::vector<double> rotated_sensed_cells;
};

/**
 * @brief A map set prepared for matching. `with_rotations` false: only what it needs to have others matched
 * onto it (the `a` of matchMaps), without its rotated copies, for a search over many angles and map sets.
 * @throws std::invalid_argument for bad options, grids of different sizes, or a missing alignment map.
 */
PreparedMaps prepareMaps(const std::map<std::string, locale_core::HimmGrid>& maps, const MatchOptions& options,
                         bool with_rotations = true);

struct MatchResult
{
  std::vector<double> similarity;  ///< per sensor of MatchOptions::sensors, normalised correlation 0..1
  double rotation_deg = 0.0;  ///< rotation of `b` about the grid centre (counter-clockwise in x-y) that fits `a`
  int shift_x = 0, shift_y = 0;    ///< then its shift in cells (x = column, y = row)
};

/// The alignment of b onto a and the similarities there. A sensor whose map is empty in either set: 0.
/// @throws std::invalid_argument when b was prepared without its rotations or with other options.
MatchResult matchMaps(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options);

/// The same alignment search done by cv::matchTemplate (TM_CCORR_NORMED) at every angle, each pair's maps
/// transformed anew: the reference matchMaps is tested and benchmarked against. Similarity of the
/// alignment sensor only.
MatchResult matchTemplateAlignment(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options);

/// The distance of two map sets: sum over sensors of weight (1 if none given) * (1 - similarity).
double matchDistance(const PreparedMaps& a, const PreparedMaps& b, const MatchOptions& options,
                     const std::vector<double>& weights = {});

/**
 * @brief Distances between all map sets (matchDistance): d(i, j) = sum over sensors of weight * (1 - similarity),
 * symmetric with a zero diagonal (b is matched onto a for i < j). Both threads of the machine are used;
 * `progress(done, total)` is called from the calling thread.
 */
cv::Mat matchDistanceMatrix(const std::vector<PreparedMaps>& sets, const MatchOptions& options,
                            const std::vector<double>& weights = {},
                            const std::function<void(int, int)>& progress = nullptr);

}  // namespace locale_features
