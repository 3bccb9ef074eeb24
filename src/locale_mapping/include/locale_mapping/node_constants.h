/**
 * @file node_constants.h
 * @brief Default names of the mapper's topics and services, meant to be remapped.
 */
#pragma once

namespace locale_mapping
{
/// Private topics and services of the himm_mapper node (under ~).
constexpr char kStatusTopic[] = "status";
constexpr char kGridTopicSuffix[] = "grid";  ///< one per plugin: ~<plugin name>/grid
constexpr char kResetService[] = "reset";
constexpr char kSetScanningService[] = "set_scanning";
constexpr char kSaveLocaleMapsService[] = "save_locale_maps";
constexpr char kLocaleFeaturesService[] = "locale_features";
}  // namespace locale_mapping
