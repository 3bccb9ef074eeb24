// The lab's Python access to the C++ core: locale_features, locale_core's map loader and dataset index,
// and the classifiers (python_lab.cpp): the same code, not a second implementation. Grids are 2-D numpy
// uint8 arrays of certainty values, row j = y (as the grids store them).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>

#include "locale_core/dataset_index.h"
#include "locale_core/locale_map_io.h"
#include "locale_features/features.h"
#include "locale_features/shape.h"
#include "python_grids.h"

namespace py = pybind11;
using namespace locale_features;

namespace
{
py::array_t<uint8_t> toArray(const locale_core::HimmGrid& grid)
{
  py::array_t<uint8_t> out({ grid.height(), grid.width() });
  std::copy(grid.cells().begin(), grid.cells().end(), out.mutable_data());
  return out;
}

Centroid centroidOf(const std::string& name)
{
  if (name == "sensed")
    return Centroid::kSensedMask;
  if (name == "weighted")
    return Centroid::kWeighted;
  throw std::invalid_argument("centroid must be 'sensed' or 'weighted', got '" + name + "'");
}
}  // namespace

void defineLab(py::module_& m);  // python_lab.cpp

PYBIND11_MODULE(locale_lab_py, m)
{
  m.doc() = "The classification lab's C++ core: locale features of HIMM grids (thesis chapter 4), map sets, "
            "dataset indexes and the classifiers (chapter 5).";

  m.def(
      "moments",
      [](const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& grid, const std::string& centroid) {
        const Moments mo = computeMoments(toGrid(grid), centroidOf(centroid));
        py::dict out;
        for (int p = 0; p <= 3; ++p)
          for (int q = 0; p + q <= 3; ++q)
          {
            out[py::str("m" + std::to_string(p) + std::to_string(q))] = mo.m[p][q];
            out[py::str("mu" + std::to_string(p) + std::to_string(q))] = mo.mu[p][q];
          }
        out["centroid_x"] = mo.centroid_x;
        out["centroid_y"] = mo.centroid_y;
        return out;
      },
      py::arg("grid"), py::arg("centroid") = "sensed",
      "Raw m_pq and central mu_pq (p + q <= 3), weighted by the certainty values; centroid 'sensed' (the "
      "thesis's B(i,j)) or 'weighted' (OpenCV's).");

  m.def(
      "hu_invariants",
      [](const py::array_t<uint8_t, py::array::c_style | py::array::forcecast>& grid, const std::string& centroid) {
        const auto phi = huInvariants(computeMoments(toGrid(grid), centroidOf(centroid)));
        return std::vector<double>(phi.begin(), phi.end());
      },
      py::arg("grid"), py::arg("centroid") = "sensed", "Hu's phi1..phi7.");

  m.def(
      "features",
      [](const std::map<std::string, py::array_t<uint8_t, py::array::c_style | py::array::forcecast>>& maps,
         const std::vector<std::string>& sensors, bool log_scale, bool keep_phi7_sign, bool standard_moments,
         int fourier_descriptors) {
        const auto grids = toGrids(maps);
        FeatureOptions options;
        if (!sensors.empty())
          options.sensors = sensors;
        options.log_scale = log_scale;
        options.keep_phi7_sign = keep_phi7_sign;
        options.standard_moments = standard_moments;
        options.fourier_descriptors = fourier_descriptors;
        const FeatureVector f = computeFeatures(grids, options);
        return py::make_tuple(f.names, f.values, f.empty_sensors);
      },
      py::arg("maps"), py::arg("sensors") = std::vector<std::string>{}, py::arg("log_scale") = false,
      py::arg("keep_phi7_sign") = true, py::arg("standard_moments") = false, py::arg("fourier_descriptors") = 0,
      "The Table 4.1 feature vector of {sensor: grid}: (names, values, empty_sensors).");

  m.def(
      "load_locale_maps",
      [](const std::string& directory, const std::string& name, bool confine_to_room) {
        std::map<std::string, locale_core::HimmGrid> maps;
        for (const auto& g : locale_core::loadLocaleMaps(directory, name))
          maps.emplace(g.sensor, g.grid);
        if (confine_to_room)  // by the range sensor's map: the sonar's, or a laser-only set's laser map
          maps = locale_features::confineToRoom(maps, maps.count("sonar") || !maps.count("laser") ? "sonar" : "laser");
        py::dict out;
        for (const auto& [sensor, grid] : maps)
          out[py::str(sensor)] = toArray(grid);
        return out;
      },
      py::arg("directory"), py::arg("name"), py::arg("confine_to_room") = false,
      "A saved locale map set as {sensor: grid}; confine_to_room: every map cut to the room region of its "
      "range sensor's map (locale_features::confineToRoom, the free space cut at the doorway).");

  m.def(
      "read_dataset_index",
      [](const std::string& path) {
        const locale_core::DatasetIndex index = locale_core::readDatasetIndex(path);
        py::list rows;
        for (const auto& r : index.rows)
        {
          py::dict row;
          row["locale_id"] = r.locale_id;
          row["locale_name"] = r.locale_name;
          row["locale_type"] = r.locale_type;
          row["run"] = r.run;
          row["map_name"] = r.map_name;
          row["path_length"] = r.path_length;
          row["duration"] = r.duration;
          rows.append(row);
        }
        return py::make_tuple(rows, index.problems);
      },
      py::arg("path"),
      "A dataset's index.csv (locale_core/dataset_index.h): (rows as dicts, problems naming the lines left out). "
      "Raises RuntimeError naming the file when it is missing or lacks a required column.");

  defineLab(m);
}
