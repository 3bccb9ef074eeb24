/**
 * @file shape.h
 * @brief Grid-map preprocessing (thesis section 4.1, Figure 4.1), standard moments (4.2.2) and
 * Fourier descriptors of the free space's boundary (4.2.1).
 */
#pragma once

#include <array>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_features/moments.h"

namespace locale_features
{
struct PreprocessOptions
{
  int occupied_threshold = 8;  ///< CV at or above: occupied
  int kernel = 3;              ///< cells, the square structuring element of dilation and erosion
  int iterations = 1;
};

/// The six panels of Figure 4.1, as 8-bit masks (255 = set) of the grid's size, row j = y.
struct Preprocessed
{
  cv::Mat sensed;    ///< (a) the original map's sensed cells, B(i,j)
  cv::Mat occupied;  ///< (b) threshold: occupied regions
  cv::Mat free_and_anomalies;  ///< (c) sensed XOR occupied: disconnected free space and sonar anomalies
  cv::Mat free_space;          ///< (d) its largest connected region (4-connected): the locale's free space
  cv::Mat dilated;             ///< (e) morphological dilation of (d)
  cv::Mat smoothed;            ///< (f) then erosion: the smoothed free space
};

Preprocessed preprocess(const locale_core::HimmGrid& grid, const PreprocessOptions& options = PreprocessOptions());

/// A room's map confined to the room: what its walls enclose (the thesis's Figure 4.1 free space, closed
/// at the doorway and the windows), without what was seen through them.
struct ConfineOptions
{
  int occupied_threshold = 8;  ///< CV at or above: a wall or furniture
  /// Gaps in the walls up to twice this (a doorway, a window) are closed when finding what they enclose.
  double seal_m = 1.0;
  double wall_reach_m = 0.4;  ///< the region keeps what was sensed within this of the enclosed space: its walls
  /// Of several enclosed spaces, the largest within `seed_reach_m` of this point of the locale frame (x,
  /// y into the room from the doorway's midpoint at the origin), or else the nearest.
  double seed_x_m = 0.0, seed_y_m = 1.0, seed_reach_m = 2.0;
};

/**
 * @brief The room region of a room's grid (255 = kept): the walls (cells at or above the occupied
 * threshold) grown by `seal_m`, the space they enclose (not reachable from the grid's edge) grown back
 * by as much and its largest part near the seed point, widened by `wall_reach_m`. All 255 (nothing cut) when
 * the walls enclose nothing: a room seen too little to close.
 * @throws std::invalid_argument for a negative or non-finite distance or seed.
 */
cv::Mat roomRegion(const locale_core::HimmGrid& grid, const ConfineOptions& options = ConfineOptions());

/**
 * @brief Every map of the set with the cells outside the room region of the `by` map set to 0 (never sensed).
 * @throws std::invalid_argument when the set has no `by` map or its maps differ in geometry.
 */
std::map<std::string, locale_core::HimmGrid> confineToRoom(const std::map<std::string, locale_core::HimmGrid>& maps,
                                                           const std::string& by,
                                                           const ConfineOptions& options = ConfineOptions());

/// Writes the six panels side by side, north up, as one PNG (atomically). @throws std::runtime_error
void writeFigure41(const Preprocessed& panels, const std::string& path, int scale = 3);

/**
 * @brief Standard moments N_pq = phi_pq / phi00^(1 + (p+q)/2), phi_pq the central moments rotated to
 * the major axis theta = 1/2 atan2(2 mu11, mu20 - mu02) of B(i,j) (equation 4.3).
 * @return N20, N11, N02, N30, N21, N12, N03 (all 0 for an empty map).
 */
std::array<double, 7> standardMoments(const locale_core::HimmGrid& grid);

/**
 * @brief Fourier descriptors |X(1)| .. |X(count)| of the intrinsic function phi(k) = psi(k) - 2 pi k / N
 * of a closed boundary given as N equally spaced samples (psi: the unwrapped tangent angle),
 * by FFT. Invariant to the starting sample.
 */
std::vector<double> fourierDescriptorsOfSamples(const std::vector<cv::Point2d>& samples, int count);

/**
 * @brief The same for the boundary of the smoothed free space (Figure 4.1 (f)), resampled to
 * `samples` points equally spaced by arc length. All 0 if there is no free space.
 */
std::vector<double> fourierDescriptors(const Preprocessed& panels, int count = 8, int samples = 64);

}  // namespace locale_features
