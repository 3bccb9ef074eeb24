/**
 * @file himm_metric_map.h
 * @brief The HIMM grid as an MRPT metric map, so it can stand where an MRPT occupancy grid stood.
 *
 * Registered with MAP_DEFINITION_REGISTER under the names "locale_core::CHimmGridMap" and "himmGrid",
 * so a CMultiMetricMap built from an .ini file can hold it:
 * @code
 * [map]
 * himmGrid_count=1
 * [map_himmGrid_00_creationOpts]
 * width=100
 * height=100
 * resolution=0.2
 * origin_x=-10
 * origin_y=-10
 * [map_himmGrid_00_insertOpts]
 * sensor_model=sonar        ; sonar | infrared
 * hit_increment=3
 * miss_decrement=1
 * growth_rate_operator=false
 * ir_line_length=0.5
 * @endcode
 * It takes mrpt::obs::CObservationRange (sonar or IR, per sensor_model); other observations are
 * ignored (insertObservation returns false).
 */
#pragma once

#include <mrpt/maps/CMetricMap.h>

#include "locale_core/himm_grid.h"
#include "locale_core/sensor_models.h"

namespace locale_core
{
class CHimmGridMap : public mrpt::maps::CMetricMap
{
  DEFINE_SERIALIZABLE(CHimmGridMap, locale_core)

public:
  enum class SensorKind
  {
    kSonar,
    kInfrared
  };

  /// How observations update the grid.
  struct TInsertionOptions
  {
    SensorKind sensor_model = SensorKind::kSonar;
    HimmUpdateRules rules;
    InfraredModelOptions infrared;
    double ir_line_length = 0.5;  ///< metres, used when a CObservationRange reports a detection

    /// @throws std::invalid_argument naming the bad key.
    void loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section);
  };

  explicit CHimmGridMap(const GridGeometry& geometry = GridGeometry());

  const HimmGrid& grid() const { return grid_; }
  HimmGrid& grid() { return grid_; }

  TInsertionOptions insertionOptions;

  bool isEmpty() const override;
  void saveMetricMapRepresentationToFile(const std::string& prefix) const override;
  void getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const override;
  std::string asString() const override;

  MAP_DEFINITION_START(CHimmGridMap)
  GridGeometry geometry;
  CHimmGridMap::TInsertionOptions insertion;
  MAP_DEFINITION_END(CHimmGridMap)

protected:
  void internal_clear() override;
  bool internal_insertObservation(const mrpt::obs::CObservation& obs,
                                  const std::optional<const mrpt::poses::CPose3D>& robotPose) override;
  double internal_computeObservationLikelihood(const mrpt::obs::CObservation& obs,
                                               const mrpt::poses::CPose3D& takenFrom) const override;
  bool internal_canComputeObservationLikelihood(const mrpt::obs::CObservation& obs) const override;

private:
  HimmGrid grid_;
};

}  // namespace locale_core
