// numpy <-> HimmGrid for the Python binding: 2-D uint8 arrays of certainty values, row j = y.
#pragma once

#include <pybind11/numpy.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"

using GridArray = pybind11::array_t<uint8_t, pybind11::array::c_style | pybind11::array::forcecast>;

inline locale_core::HimmGrid toGrid(const GridArray& array)
{
  if (array.ndim() != 2)
    throw std::invalid_argument("a grid must be a 2-D array of certainty values, got " + std::to_string(array.ndim()) +
                                " dimensions");
  locale_core::GridGeometry g;
  g.height = static_cast<int>(array.shape(0));
  g.width = static_cast<int>(array.shape(1));
  locale_core::HimmGrid grid(g);
  const uint8_t* data = array.data();
  grid.assign(std::vector<uint8_t>(data, data + array.size()));  // refuses values above 15
  return grid;
}

inline std::map<std::string, locale_core::HimmGrid> toGrids(const std::map<std::string, GridArray>& maps)
{
  std::map<std::string, locale_core::HimmGrid> grids;
  for (const auto& [name, array] : maps)
    grids.emplace(name, toGrid(array));
  return grids;
}
