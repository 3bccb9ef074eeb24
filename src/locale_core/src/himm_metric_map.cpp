#include "locale_core/himm_metric_map.h"

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/core/initializer.h>
#include <mrpt/obs/CObservationRange.h>
#include <mrpt/opengl/CPointCloudColoured.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/stl_serialization.h>

#include <filesystem>
#include <sstream>

#include "locale_core/grid_builder.h"
#include "locale_core/locale_map_io.h"

namespace locale_core
{
MAP_DEFINITION_REGISTER("locale_core::CHimmGridMap,himmGrid", locale_core::CHimmGridMap)

IMPLEMENTS_SERIALIZABLE(CHimmGridMap, CMetricMap, locale_core)

// Lets MRPT archives read a stored CHimmGridMap back by its class name.
MRPT_INITIALIZER(registerLocaleCoreClasses)
{
  mrpt::rtti::registerClass(CLASS_ID(locale_core::CHimmGridMap));
}

CHimmGridMap::TMapDefinition::TMapDefinition() = default;

void CHimmGridMap::TMapDefinition::loadFromConfigFile_map_specific(const mrpt::config::CConfigFileBase& source,
                                                                     const std::string& prefix)
{
  const std::string creation = prefix + "_creationOpts";
  geometry.width = source.read_int(creation, "width", geometry.width);
  geometry.height = source.read_int(creation, "height", geometry.height);
  geometry.resolution = source.read_double(creation, "resolution", geometry.resolution);
  geometry.origin_x = source.read_double(creation, "origin_x", geometry.origin_x);
  geometry.origin_y = source.read_double(creation, "origin_y", geometry.origin_y);
  geometry.validate();
  insertion.loadFromConfigFile(source, prefix + "_insertOpts");
}

void CHimmGridMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
  out << "width = " << geometry.width << "\nheight = " << geometry.height << "\nresolution = " << geometry.resolution
      << "\norigin = (" << geometry.origin_x << ", " << geometry.origin_y << ")\nsensor_model = "
      << (insertion.sensor_model == SensorKind::kSonar ? "sonar" : "infrared") << "\n";
}

mrpt::maps::CMetricMap* CHimmGridMap::internal_CreateFromMapDefinition(const mrpt::maps::TMetricMapInitializer& base)
{
  const auto& def = dynamic_cast<const CHimmGridMap::TMapDefinition&>(base);
  auto* map = new CHimmGridMap(def.geometry);
  map->insertionOptions = def.insertion;
  return map;
}

void CHimmGridMap::TInsertionOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& source,
                                                         const std::string& section)
{
  const std::string model = source.read_string(section, "sensor_model", "sonar");
  if (model == "sonar")
    sensor_model = SensorKind::kSonar;
  else if (model == "infrared")
    sensor_model = SensorKind::kInfrared;
  else
    throw std::invalid_argument("[" + section + "] sensor_model '" + model + "' is not one of: sonar, infrared");
  rules.hit_increment = source.read_int(section, "hit_increment", rules.hit_increment);
  rules.miss_decrement = source.read_int(section, "miss_decrement", rules.miss_decrement);
  rules.growth_rate_operator = source.read_bool(section, "growth_rate_operator", rules.growth_rate_operator);
  infrared.detection_increment = source.read_int(section, "ir_detection_increment", infrared.detection_increment);
  infrared.no_detection_decrement =
      source.read_int(section, "ir_no_detection_decrement", infrared.no_detection_decrement);
  ir_line_length = source.read_double(section, "ir_line_length", ir_line_length);
  rules.validate();
  infrared.validate();
  if (!(ir_line_length > 0.0))
    throw std::invalid_argument("[" + section + "] ir_line_length must be positive");
}

CHimmGridMap::CHimmGridMap(const GridGeometry& geometry) : grid_(geometry)
{
}

bool CHimmGridMap::isEmpty() const
{
  return grid_.countSensed() == 0;
}

void CHimmGridMap::internal_clear()
{
  grid_.clear();
}

bool CHimmGridMap::internal_insertObservation(const mrpt::obs::CObservation& obs,
                                              const std::optional<const mrpt::poses::CPose3D>& robotPose)
{
  const auto* ranges = dynamic_cast<const mrpt::obs::CObservationRange*>(&obs);
  if (ranges == nullptr)
    return false;
  const mrpt::poses::CPose3D robot = robotPose ? *robotPose : mrpt::poses::CPose3D();
  SensorGridSpec spec;
  spec.name = "himm";
  spec.model = insertionOptions.sensor_model == SensorKind::kSonar ? SensorModelKind::kRange : SensorModelKind::kProximity;
  spec.rules = insertionOptions.rules;
  spec.infrared = insertionOptions.infrared;
  spec.line_length = insertionOptions.ir_line_length;
  const SensorGridInserter inserter(spec);
  for (const auto& m : ranges->sensedData)
  {
    const mrpt::poses::CPose3D sensor = robot + mrpt::poses::CPose3D(m.sensorPose);
    const Pose2D pose{ sensor.x(), sensor.y(), sensor.yaw() };
    // MRPT's convention: 0 means no echo.
    const bool echo = m.sensedDistance > 0.0f && m.sensedDistance < ranges->maxSensorDistance;
    inserter.insert(pose,
                    spec.model == SensorModelKind::kRange ?
                        logRangeReading(echo ? m.sensedDistance : ranges->maxSensorDistance, ranges->maxSensorDistance) :
                        proximityReading(echo, ranges->minSensorDistance, insertionOptions.ir_line_length),
                    &grid_);
  }
  return true;
}

double CHimmGridMap::internal_computeObservationLikelihood(const mrpt::obs::CObservation&,
                                                           const mrpt::poses::CPose3D&) const
{
  return 0.0;  // HIMM grids are for recognition, not for scan matching.
}

bool CHimmGridMap::internal_canComputeObservationLikelihood(const mrpt::obs::CObservation&) const
{
  return false;
}

void CHimmGridMap::saveMetricMapRepresentationToFile(const std::string& prefix) const
{
  const std::filesystem::path p(prefix);
  saveLocaleMaps(p.parent_path().empty() ? "." : p.parent_path().string(), p.filename().string(),
                 { SensorGrid{ "himm", grid_ } });
}

void CHimmGridMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& out) const
{
  if (!genericMapParams.enableSaveAs3DObject)
    return;
  auto cloud = mrpt::opengl::CPointCloudColoured::Create();
  cloud->setPointSize(3.0f);
  for (int y = 0; y < grid_.height(); ++y)
    for (int x = 0; x < grid_.width(); ++x)
    {
      const uint8_t cv = grid_.at(x, y);
      if (cv == kNeverSensed)
        continue;
      double cx, cy;
      grid_.cellCentre(CellIndex{ x, y }, &cx, &cy);
      const float shade = 1.0f - static_cast<float>(cv) / kMaxCertainty;  // dark = likely occupied
      cloud->push_back(static_cast<float>(cx), static_cast<float>(cy), 0.0f, shade, shade, shade);
    }
  out.insert(cloud);
}

std::string CHimmGridMap::asString() const
{
  std::ostringstream s;
  s << "HIMM grid " << grid_.width() << "x" << grid_.height() << " @ " << grid_.geometry().resolution << " m, "
    << grid_.countSensed() << " cells sensed";
  return s.str();
}

uint8_t CHimmGridMap::serializeGetVersion() const
{
  return 0;
}

void CHimmGridMap::serializeTo(mrpt::serialization::CArchive& out) const
{
  const GridGeometry& g = grid_.geometry();
  out << static_cast<int32_t>(g.width) << static_cast<int32_t>(g.height) << g.resolution << g.origin_x << g.origin_y;
  out << grid_.cells();
  out << static_cast<uint8_t>(insertionOptions.sensor_model) << static_cast<int32_t>(insertionOptions.rules.hit_increment)
      << static_cast<int32_t>(insertionOptions.rules.miss_decrement) << insertionOptions.rules.growth_rate_operator
      << static_cast<int32_t>(insertionOptions.infrared.detection_increment)
      << static_cast<int32_t>(insertionOptions.infrared.no_detection_decrement) << insertionOptions.ir_line_length;
  out << genericMapParams;
}

void CHimmGridMap::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
  if (version != 0)
    MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
  GridGeometry g;
  int32_t w, h;
  in >> w >> h >> g.resolution >> g.origin_x >> g.origin_y;
  g.width = w;
  g.height = h;
  std::vector<uint8_t> cells;
  in >> cells;
  grid_ = HimmGrid(g);
  grid_.assign(cells);
  uint8_t kind;
  int32_t hit, miss, ir_inc, ir_dec;
  in >> kind >> hit >> miss >> insertionOptions.rules.growth_rate_operator >> ir_inc >> ir_dec >>
      insertionOptions.ir_line_length;
  insertionOptions.sensor_model = static_cast<SensorKind>(kind);
  insertionOptions.rules.hit_increment = hit;
  insertionOptions.rules.miss_decrement = miss;
  insertionOptions.infrared.detection_increment = ir_inc;
  insertionOptions.infrared.no_detection_decrement = ir_dec;
  in >> genericMapParams;
}

}  // namespace locale_core
