#include "locale_features/features.h"

#include <cmath>

#include "locale_features/shape.h"

namespace locale_features
{
std::string sensorSuffix(const std::string& sensor)
{
  if (sensor == "sonar")
    return "S";
  if (sensor == "vision")
    return "V";
  if (sensor == "infrared")
    return "I";
  return sensor;
}

std::vector<std::string> featureNames(const FeatureOptions& options)
{
  std::vector<std::string> names;
  for (const std::string& sensor : options.sensors)
  {
    const std::string s = "_" + sensorSuffix(sensor);
    names.push_back("mu00" + s);
    for (int k = 1; k <= 7; ++k)
      names.push_back("phi" + std::to_string(k) + s);
  }
  for (const std::string& sensor : options.sensors)
  {
    const std::string s = "_" + sensorSuffix(sensor);
    if (options.standard_moments)
      for (const char* n : { "N20", "N11", "N02", "N30", "N21", "N12", "N03" })
        names.push_back(n + s);
    for (int k = 1; k <= options.fourier_descriptors; ++k)
      names.push_back("fd" + std::to_string(k) + s);
  }
  return names;
}

std::vector<double> computeFeatureValues(const std::map<std::string, locale_core::HimmGrid>& maps,
                                         const FeatureOptions& options, std::vector<std::string>* empty_sensors)
{
  std::vector<double> values;
  values.reserve(8 * options.sensors.size());
  auto scale = [&](double v) {
    if (!options.log_scale || v == 0.0)
      return v;
    return std::copysign(std::log10(std::abs(v)), v);
  };
  for (const std::string& sensor : options.sensors)
  {
    const auto it = maps.find(sensor);
    const Moments moments = it == maps.end() ? Moments() : computeMoments(it->second, options.centroid);
    if (moments.empty() && empty_sensors)
      empty_sensors->push_back(sensor);
    std::array<double, 7> phi = huInvariants(moments);
    if (!options.keep_phi7_sign)
      phi[6] = std::abs(phi[6]);
    values.push_back(scale(moments.mu[0][0]));
    for (double v : phi)
      values.push_back(scale(v));
  }
  for (const std::string& sensor : options.sensors)
  {
    const auto it = maps.find(sensor);
    const locale_core::HimmGrid empty;
    const locale_core::HimmGrid& grid = it == maps.end() ? empty : it->second;
    if (options.standard_moments)
      for (double v : standardMoments(grid))
        values.push_back(scale(v));
    if (options.fourier_descriptors > 0)
      for (double v : fourierDescriptors(preprocess(grid), options.fourier_descriptors))
        values.push_back(scale(v));
  }
  return values;
}

FeatureVector computeFeatures(const std::map<std::string, locale_core::HimmGrid>& maps,
                              const FeatureOptions& options)
{
  FeatureVector out;
  out.names = featureNames(options);
  out.values = computeFeatureValues(maps, options, &out.empty_sensors);
  return out;
}

}  // namespace locale_features
