/**
 * @file himm_grid.h
 * @brief The HIMM histogram grid of one sensor (Borenstein & Koren; Courtney's thesis, section 3.2).
 *
 * Free of ROS: the mapper node and the MRPT metric map both wrap this class.
 */
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_core
{
/// Certainty value of a cell that no reading has ever touched.
constexpr uint8_t kNeverSensed = 0;
/// Sensed cells are clamped to [kMinCertainty, kMaxCertainty].
constexpr uint8_t kMinCertainty = 1;
constexpr uint8_t kMaxCertainty = 15;

/**
 * @brief Size and placement of a grid in the locale frame.
 *
 * The origin is the outer corner of cell (0, 0), as in nav_msgs/OccupancyGrid.
 * The default is the thesis's 100 x 100 cells of 0.2 m, centred on the locale origin.
 */
struct GridGeometry
{
  int width = 100;          ///< cells along x
  int height = 100;         ///< cells along y
  double resolution = 0.2;  ///< metres per cell edge
  double origin_x = -10.0;  ///< metres, x of the outer corner of cell (0, 0)
  double origin_y = -10.0;  ///< metres, y of the outer corner of cell (0, 0)

  /// @throws std::invalid_argument naming the field that is out of range.
  void validate() const;
  bool operator==(const GridGeometry& other) const;
  bool operator!=(const GridGeometry& other) const { return !(*this == other); }
};

/// A cell index; it may lie outside the grid (rays are traced through the plane).
struct CellIndex
{
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex& o) const { return x == o.x && y == o.y; }
};

/**
 * @brief A histogram grid of certainty values (CV) 0..15, row-major with row 0 at y = origin_y.
 *
 * 0 means never sensed; any update makes a cell sensed and clamps it to 1..15.
 */
class HimmGrid
{
public:
  /// @throws std::invalid_argument if the geometry is invalid.
  explicit HimmGrid(const GridGeometry& geometry = GridGeometry());

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }

  bool contains(const CellIndex& c) const
  {
    return c.x >= 0 && c.y >= 0 && c.x < geometry_.width && c.y < geometry_.height;
  }
  /// The cell holding a point of the locale frame (floor, so it may lie outside the grid).
  CellIndex cellOf(double x, double y) const
  {
    return CellIndex{ floorToInt((x - geometry_.origin_x) * cells_per_metre_),
                      floorToInt((y - geometry_.origin_y) * cells_per_metre_) };
  }
  /// Centre of a cell in the locale frame.
  void cellCentre(const CellIndex& c, double* x, double* y) const;

  /// @pre contains(c)
  uint8_t at(const CellIndex& c) const { return cells_[index(c)]; }
  uint8_t at(int x, int y) const { return at(CellIndex{ x, y }); }

  /**
   * @brief Adds delta to a cell and clamps the result to 1..15 (so the cell becomes sensed).
   * @return false (and changes nothing) when the cell lies outside the grid.
   */
  bool add(const CellIndex& c, int delta);

  /**
   * @brief HIMM growth-rate operator: the cell takes the 3x3 weighted sum of itself (weight 1)
   * and its eight neighbours (weight 0.5), rounded down and clamped to 1..15.
   * Neighbours outside the grid count as 0. Does nothing outside the grid.
   */
  void applyGrowthRateOperator(const CellIndex& c);

  /// Sets a cell to a raw value 0..15 (loading, tests). @throws std::out_of_range
  void set(const CellIndex& c, uint8_t value);

  /// Every cell back to never sensed.
  void clear();
  /// Number of cells with a certainty value > 0.
  int countSensed() const;

  const std::vector<uint8_t>& cells() const { return cells_; }
  /// Row-major cells for the sensor models' inner loops; keep every value within 0..15.
  uint8_t* data() { return cells_.data(); }
  /// Replaces all cells. @throws std::invalid_argument on a size mismatch or a value above 15.
  void assign(const std::vector<uint8_t>& cells);

  bool operator==(const HimmGrid& other) const
  {
    return geometry_ == other.geometry_ && cells_ == other.cells_;
  }

private:
  /// floor() without a libm call (baseline x86-64 has no rounding instruction); clamps far-away points.
  static int floorToInt(double v)
  {
    if (!(v > -1e9 && v < 1e9))
      return v > 0 ? 1000000000 : -1000000000;  // NaN too: far outside any grid
    const int i = static_cast<int>(v);
    return i - (v < i);
  }

  size_t index(const CellIndex& c) const
  {
    return static_cast<size_t>(c.y) * static_cast<size_t>(geometry_.width) + static_cast<size_t>(c.x);
  }

  GridGeometry geometry_;
  double cells_per_metre_;  ///< 1 / resolution: a multiply per coordinate instead of a division
  std::vector<uint8_t> cells_;
};

}  // namespace locale_core
