#include "locale_core/himm_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace locale_core
{
void GridGeometry::validate() const
{
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("grid width and height must be positive, got " + std::to_string(width) + " x " +
                                std::to_string(height));
  if (width > 100000 || height > 100000 || static_cast<long long>(width) * height > 100000000LL)
    throw std::invalid_argument("grid of " + std::to_string(width) + " x " + std::to_string(height) +
                                " cells is too large (at most 1e8 cells)");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("grid resolution must be a positive number of metres, got " +
                                std::to_string(resolution));
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y))
    throw std::invalid_argument("grid origin must be finite");
}

bool GridGeometry::operator==(const GridGeometry& o) const
{
  return width == o.width && height == o.height && resolution == o.resolution && origin_x == o.origin_x &&
         origin_y == o.origin_y;
}

HimmGrid::HimmGrid(const GridGeometry& geometry) : geometry_(geometry)
{
  geometry_.validate();
  cells_per_metre_ = 1.0 / geometry_.resolution;
  cells_.assign(static_cast<size_t>(geometry_.width) * static_cast<size_t>(geometry_.height), kNeverSensed);
}

void HimmGrid::cellCentre(const CellIndex& c, double* x, double* y) const
{
  *x = geometry_.origin_x + (c.x + 0.5) * geometry_.resolution;
  *y = geometry_.origin_y + (c.y + 0.5) * geometry_.resolution;
}

bool HimmGrid::add(const CellIndex& c, int delta)
{
  if (!contains(c))
    return false;
  uint8_t& cell = cells_[index(c)];
  cell = static_cast<uint8_t>(std::clamp<int>(cell + delta, kMinCertainty, kMaxCertainty));
  return true;
}

void HimmGrid::applyGrowthRateOperator(const CellIndex& c)
{
  if (!contains(c))
    return;
  int neighbour_sum = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
    {
      const CellIndex n{ c.x + dx, c.y + dy };
      if ((dx != 0 || dy != 0) && contains(n))
        neighbour_sum += cells_[index(n)];
    }
  uint8_t& cell = cells_[index(c)];
  // weight 0.5 on the neighbours: cell + sum/2, rounded down.
  cell = static_cast<uint8_t>(std::clamp<int>(cell + neighbour_sum / 2, kMinCertainty, kMaxCertainty));
}

void HimmGrid::set(const CellIndex& c, uint8_t value)
{
  if (!contains(c))
    throw std::out_of_range("cell (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ") is outside the grid");
  if (value > kMaxCertainty)
    throw std::out_of_range("certainty value " + std::to_string(value) + " is above 15");
  cells_[index(c)] = value;
}

void HimmGrid::clear()
{
  std::fill(cells_.begin(), cells_.end(), kNeverSensed);
}

int HimmGrid::countSensed() const
{
  return static_cast<int>(std::count_if(cells_.begin(), cells_.end(), [](uint8_t v) { return v != kNeverSensed; }));
}

void HimmGrid::assign(const std::vector<uint8_t>& cells)
{
  if (cells.size() != cells_.size())
    throw std::invalid_argument("grid data has " + std::to_string(cells.size()) + " cells, expected " +
                                std::to_string(cells_.size()));
  for (uint8_t v : cells)
    if (v > kMaxCertainty)
      throw std::invalid_argument("grid data holds certainty value " + std::to_string(v) + ", above 15");
  cells_ = cells;
}

}  // namespace locale_core
