#include "locale_core/locale_map_io.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <yaml-cpp/yaml.h>

#include "locale_core/atomic_file.h"
#include "locale_core/occupancy_values.h"

namespace fs = std::filesystem;

namespace locale_core
{
namespace
{
constexpr uint8_t kUnknownPixel = 255;  // map_server raw mode: 255 -> int8 -1

/// The shortest text that reads back as the same double ("0.2", not "0.20000000000000001").
std::string exact(double value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

/// Grid -> image with row 0 at the top; `pixel` maps one certainty value.
template <class PixelOf>
cv::Mat toImage(const HimmGrid& grid, PixelOf pixel)
{
  cv::Mat image(grid.height(), grid.width(), CV_8UC1);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      image.at<uint8_t>(grid.height() - 1 - y, x) = pixel(grid.at(x, y));
  return image;
}

template <class CertaintyOf>
HimmGrid fromImage(const cv::Mat& image, const GridGeometry& geometry, const std::string& source,
                   CertaintyOf certainty)
{
  if (image.type() != CV_8UC1 || image.rows != geometry.height || image.cols != geometry.width)
    throw std::runtime_error(source + ": image is " + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                             " of type " + std::to_string(image.type()) + ", expected " +
                             std::to_string(geometry.width) + " x " + std::to_string(geometry.height) +
                             " 8-bit grey");
  HimmGrid grid(geometry);
  for (int y = 0; y < geometry.height; ++y)
    for (int x = 0; x < geometry.width; ++x)
      grid.set(CellIndex{ x, y }, certainty(image.at<uint8_t>(geometry.height - 1 - y, x)));
  return grid;
}

uint8_t pixelToCertaintyChecked(uint8_t pixel, const std::string& source)
{
  if (pixel > kMaxCertainty)
    throw std::runtime_error(source + ": pixel value " + std::to_string(pixel) + " is not a certainty value 0..15");
  return pixel;
}

YAML::Node loadYaml(const std::string& path)
{
  if (!fs::exists(path))
    throw std::runtime_error(path + ": no such file");
  try
  {
    return YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(path + ": not valid YAML: " + e.what());
  }
}

template <class T>
T required(const YAML::Node& node, const char* key, const std::string& source)
{
  if (!node.IsMap())  // operator[] on a scalar or a list throws without naming the file
    throw std::runtime_error(source + ": expected a mapping with key '" + key + "'");
  if (!node[key])
    throw std::runtime_error(source + ": missing key '" + key + "'");
  try
  {
    return node[key].as<T>();
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(source + ": key '" + key + "' has the wrong type");
  }
}
/// Reads `origin: [x, y, yaw]` into the geometry (yaw must be 0: grids are axis-aligned).
void readOrigin(const YAML::Node& doc, const std::string& source, GridGeometry* geometry)
{
  const auto origin = required<std::vector<double>>(doc, "origin", source);
  if (origin.size() < 2)
    throw std::runtime_error(source + ": origin must be [x, y, yaw]");
  if (origin.size() > 2 && origin[2] != 0.0)
    throw std::runtime_error(source + ": origin yaw must be 0, HIMM grids are axis-aligned");
  geometry->origin_x = origin[0];
  geometry->origin_y = origin[1];
}
}  // namespace

void validateMapName(const std::string& name, const char* what)
{
  if (name.empty())
    throw std::invalid_argument(std::string(what) + " must not be empty");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      throw std::invalid_argument(std::string(what) + " '" + name + "' may hold only letters, digits, '_', '-' and '.'");
  if (name == "." || name == "..")
    throw std::invalid_argument(std::string(what) + " '" + name + "' is not a name");
}

std::vector<std::string> saveLocaleMaps(const std::string& directory, const std::string& name,
                                        const std::vector<SensorGrid>& grids)
{
  validateMapName(name, "locale map name");
  if (grids.empty())
    throw std::invalid_argument("locale map '" + name + "' has no sensor grids to save");
  const GridGeometry& geometry = grids.front().grid.geometry();
  for (const SensorGrid& g : grids)
  {
    validateMapName(g.sensor, "sensor name");
    if (g.grid.geometry() != geometry)
      throw std::invalid_argument("sensor grid '" + g.sensor + "' differs in geometry from '" + grids.front().sensor +
                                  "'");
  }
  const fs::path dir(directory);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir))
    throw std::runtime_error("cannot create map directory " + directory + (ec ? ": " + ec.message() : ""));

  std::vector<std::string> written;
  std::vector<cv::Mat> frames;
  YAML::Emitter manifest;
  manifest << YAML::BeginMap << YAML::Key << "format_version" << YAML::Value << kLocaleMapFormatVersion;
  manifest << YAML::Key << "name" << YAML::Value << name;
  manifest << YAML::Key << "width" << YAML::Value << geometry.width;
  manifest << YAML::Key << "height" << YAML::Value << geometry.height;
  manifest << YAML::Key << "resolution" << YAML::Value << exact(geometry.resolution);
  manifest << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << exact(geometry.origin_x)
           << exact(geometry.origin_y) << 0 << YAML::EndSeq;
  manifest << YAML::Key << "multi_frame_image" << YAML::Value << name + ".tiff";
  manifest << YAML::Key << "frames" << YAML::Value << YAML::BeginSeq;

  for (const SensorGrid& g : grids)
  {
    frames.push_back(toImage(g.grid, [](uint8_t cv) { return cv; }));
    const std::string stem = name + "_" + g.sensor;
    const fs::path pgm = dir / (stem + ".pgm");
    const cv::Mat occupancy = toImage(g.grid, [](uint8_t cv) {
      return cv == kNeverSensed ? kUnknownPixel : static_cast<uint8_t>(occupancyFromCertainty(cv));
    });
    writeFileAtomically(pgm, [&](const std::string& tmp) { return cv::imwrite(tmp, occupancy); });
    written.push_back(pgm.string());

    YAML::Emitter frame;
    frame << YAML::BeginMap << YAML::Key << "image" << YAML::Value << stem + ".pgm";
    frame << YAML::Key << "resolution" << YAML::Value << exact(geometry.resolution);
    frame << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << exact(geometry.origin_x)
          << exact(geometry.origin_y) << 0 << YAML::EndSeq;
    frame << YAML::Key << "negate" << YAML::Value << 0;
    frame << YAML::Key << "occupied_thresh" << YAML::Value << exact(0.65);
    frame << YAML::Key << "free_thresh" << YAML::Value << exact(0.196);
    frame << YAML::Key << "mode" << YAML::Value << "raw" << YAML::EndMap;
    const fs::path frame_yaml = dir / (stem + ".yaml");
    writeTextFileAtomically(frame_yaml, std::string(frame.c_str()) + "\n");
    written.push_back(frame_yaml.string());

    manifest << YAML::BeginMap << YAML::Key << "sensor" << YAML::Value << g.sensor;
    manifest << YAML::Key << "map_server_yaml" << YAML::Value << stem + ".yaml";
    manifest << YAML::Key << "cells_sensed" << YAML::Value << g.grid.countSensed() << YAML::EndMap;
  }
  manifest << YAML::EndSeq << YAML::EndMap;

  const fs::path tiff = dir / (name + ".tiff");
  writeFileAtomically(tiff, [&](const std::string& tmp) { return cv::imwritemulti(tmp, frames); });
  written.push_back(tiff.string());

  const fs::path manifest_path = dir / (name + ".yaml");
  writeTextFileAtomically(manifest_path, std::string(manifest.c_str()) + "\n");
  written.push_back(manifest_path.string());
  return written;
}

std::vector<SensorGrid> loadLocaleMaps(const std::string& directory, const std::string& name)
{
  validateMapName(name, "locale map name");
  const std::string manifest_path = (fs::path(directory) / (name + ".yaml")).string();
  const YAML::Node manifest = loadYaml(manifest_path);
  const int version = required<int>(manifest, "format_version", manifest_path);
  if (version != kLocaleMapFormatVersion)
    throw std::runtime_error(manifest_path + ": format_version " + std::to_string(version) + " is not supported (" +
                             std::to_string(kLocaleMapFormatVersion) + " is)");
  GridGeometry geometry;
  geometry.width = required<int>(manifest, "width", manifest_path);
  geometry.height = required<int>(manifest, "height", manifest_path);
  geometry.resolution = required<double>(manifest, "resolution", manifest_path);
  readOrigin(manifest, manifest_path, &geometry);
  try
  {
    geometry.validate();
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(manifest_path + ": " + e.what());
  }

  const YAML::Node frames = manifest["frames"];
  if (!frames || !frames.IsSequence() || frames.size() == 0)
    throw std::runtime_error(manifest_path + ": 'frames' must be a non-empty list");

  const std::string image_path =
      (fs::path(directory) / required<std::string>(manifest, "multi_frame_image", manifest_path)).string();
  if (!fs::exists(image_path))
    throw std::runtime_error(manifest_path + ": its multi_frame_image " + image_path + ": no such file");
  std::vector<cv::Mat> images;
  bool read_ok = false;
  try
  {
    read_ok = cv::imreadmulti(image_path, images, cv::IMREAD_UNCHANGED);
  }
  catch (const cv::Exception& e)
  {
    read_ok = false;
  }
  if (!read_ok)
    throw std::runtime_error(image_path + ": not a readable multi-frame image");
  if (images.size() != frames.size())
    throw std::runtime_error(image_path + ": holds " + std::to_string(images.size()) + " frames, " + manifest_path +
                             " lists " +
                             std::to_string(frames.size()));

  std::vector<SensorGrid> grids;
  for (size_t k = 0; k < frames.size(); ++k)
  {
    const std::string sensor = required<std::string>(frames[k], "sensor", manifest_path);
    const std::string source = image_path + " frame " + std::to_string(k) + " (" + sensor + ", as " + manifest_path + " has it)";
    grids.push_back(SensorGrid{ sensor, fromImage(images[k], geometry, source, [&](uint8_t p) {
                                  return pixelToCertaintyChecked(p, source);
                                }) });
  }
  return grids;
}

std::map<std::string, HimmGrid> loadLocaleMapSet(const std::string& path)
{
  const fs::path p(path);
  std::map<std::string, HimmGrid> out;
  for (auto& g : loadLocaleMaps(p.has_parent_path() ? p.parent_path().string() : ".", p.filename().string()))
    out.emplace(g.sensor, std::move(g.grid));
  return out;
}

HimmGrid loadMapServerFrame(const std::string& yaml_path)
{
  const YAML::Node doc = loadYaml(yaml_path);
  const std::string mode = doc["mode"] ? doc["mode"].as<std::string>() : "trinary";
  if (mode != "raw")
    throw std::runtime_error(yaml_path + ": mode is '" + mode + "', HIMM frames are stored in raw mode");
  GridGeometry geometry;
  geometry.resolution = required<double>(doc, "resolution", yaml_path);
  readOrigin(doc, yaml_path, &geometry);
  fs::path image_path(required<std::string>(doc, "image", yaml_path));
  if (image_path.is_relative())
    image_path = fs::path(yaml_path).parent_path() / image_path;
  const cv::Mat image = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty())
    throw std::runtime_error(image_path.string() + ": missing or not a readable image");
  geometry.width = image.cols;
  geometry.height = image.rows;
  const std::string source = image_path.string();
  return fromImage(image, geometry, source, [&](uint8_t p) -> uint8_t {
    if (p == kUnknownPixel)
      return kNeverSensed;
    if (p > 100)
      throw std::runtime_error(source + ": pixel value " + std::to_string(p) + " is not an occupancy value");
    return certaintyFromOccupancy(p);
  });
}

}  // namespace locale_core
