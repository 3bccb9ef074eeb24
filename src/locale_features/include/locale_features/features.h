/**
 * @file features.h
 * @brief The locale feature vector of Table 4.1: mu00 and phi1..phi7 per sensor map.
 *
 * Order and names: sonar 1-8 (`mu00_S`, `phi1_S` ... `phi7_S`), vision 9-16 (`_V`), IR 17-24 (`_I`).
 */
#pragma once

#include <map>
#include <string>
#include <vector>

#include "locale_core/himm_grid.h"
#include "locale_features/moments.h"

namespace locale_features
{
struct FeatureOptions
{
  /// Sensor maps in Table 4.1 order; leave one out (the thesis's rooms used no IR) by removing it.
  std::vector<std::string> sensors{ "sonar", "vision", "infrared" };
  bool log_scale = false;        ///< each feature v -> sign(v) log10(|v|) (0 stays 0)
  bool keep_phi7_sign = true;    ///< false: |phi7|, for maps whose handedness should not matter
  Centroid centroid = Centroid::kSensedMask;
  /// Extra descriptors appended after the Table 4.1 block, per sensor in the same order:
  bool standard_moments = false;  ///< N20 N11 N02 N30 N21 N12 N03 (names `N20_S` ...)
  int fourier_descriptors = 0;    ///< |X(1)| .. |X(n)| of the free space's boundary (names `fd1_S` ...)
};

/// A feature vector with its names, and the sensors whose maps were empty.
struct FeatureVector
{
  std::vector<std::string> names;
  std::vector<double> values;
  /// Sensors whose map was empty (mu00 = 0) or missing: their features are 0, never NaN.
  std::vector<std::string> empty_sensors;
};

/// The one-letter suffix of a sensor's features: sonar S, vision V, infrared I (others: their name).
std::string sensorSuffix(const std::string& sensor);

/// The names of the vector for these options, in order.
std::vector<std::string> featureNames(const FeatureOptions& options = FeatureOptions());

/// The values alone, in featureNames(options) order (no strings built: the hot path).
std::vector<double> computeFeatureValues(const std::map<std::string, locale_core::HimmGrid>& maps,
                                         const FeatureOptions& options, std::vector<std::string>* empty_sensors);

/// The feature vector of one locale map set (sensor name -> grid), with its names.
FeatureVector computeFeatures(const std::map<std::string, locale_core::HimmGrid>& maps,
                              const FeatureOptions& options = FeatureOptions());

}  // namespace locale_features
