/**
 * @file msg_conversion.h
 * @brief The only place where ROS messages meet locale_core types.
 */
#pragma once

#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>

#include <string>

#include "locale_core/himm_grid.h"

namespace locale_mapping
{
/**
 * @brief A HIMM grid as an OccupancyGrid: CV 0 -> -1, CV 1..15 -> round((CV - 1) * 100 / 14).
 * Row-major with row 0 at the origin, as both use.
 */
nav_msgs::OccupancyGrid toOccupancyGrid(const locale_core::HimmGrid& grid, const std::string& frame_id,
                                        const ros::Time& stamp);

/**
 * @brief The inverse, exact for grids made by toOccupancyGrid.
 * @throws std::invalid_argument for a rotated origin, a size mismatch or a value outside -1..100.
 */
locale_core::HimmGrid fromOccupancyGrid(const nav_msgs::OccupancyGrid& msg);

/// The planar part of a transform: translation x, y and yaw (the sensor axis is its frame's +x, REP-103).
locale_core::Pose2D toPose2D(const geometry_msgs::Transform& transform);

/// The same for an optical frame (REP-103: z forward, x right, y down): the heading of its z axis.
locale_core::Pose2D toOpticalPose2D(const geometry_msgs::Transform& transform);

}  // namespace locale_mapping
