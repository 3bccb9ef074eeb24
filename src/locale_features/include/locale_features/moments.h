/**
 * @file moments.h
 * @brief Moments of a HIMM grid and Hu's seven invariants (thesis section 4.2).
 *
 * Coordinates: i is the grid's x index (east), j its y index (north), as nav_msgs/OccupancyGrid and
 * OpenCV (x = column, y = row of the row-major data) count them. The saved map images put north up,
 * a mirror of that: on them phi7 has the opposite sign.
 */
#pragma once

#include <array>

#include "locale_core/himm_grid.h"

namespace locale_features
{
/// Where central moments are taken about.
enum class Centroid
{
  kSensedMask,  ///< the thesis: the centroid of B(i,j), the cells ever sensed
  kWeighted,    ///< the certainty-weighted centroid (OpenCV's cv::moments)
};

/// Moments up to order three of a grid weighted by its certainty values I(i,j).
struct Moments
{
  double m[4][4] = {};   ///< raw m_pq = sum i^p j^q I, p + q <= 3, about the grid's cell (0, 0)
  double mu[4][4] = {};  ///< central mu_pq about the centroid
  double centroid_x = 0.0, centroid_y = 0.0;  ///< in cells
  double sensed_cells = 0.0;                  ///< m00 of B: the area of the sensed region
  bool empty() const { return mu[0][0] == 0.0; }
};

/**
 * @brief The moments of a grid. Sums run in coordinates relative to the sensed region's corner, so a
 * translated map gives bit-identical central moments.
 */
Moments computeMoments(const locale_core::HimmGrid& grid, Centroid centroid = Centroid::kSensedMask);

/// Hu's seven invariants from eta_pq = mu_pq / mu00^(1 + (p + q) / 2). All zero for an empty map.
std::array<double, 7> huInvariants(const Moments& moments);

}  // namespace locale_features
