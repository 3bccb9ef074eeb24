#include "locale_mapping/msg_conversion.h"

#include <tf2/utils.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "locale_core/occupancy_values.h"

namespace locale_mapping
{
nav_msgs::OccupancyGrid toOccupancyGrid(const locale_core::HimmGrid& grid, const std::string& frame_id,
                                        const ros::Time& stamp)
{
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(grid.geometry().resolution);
  msg.info.width = static_cast<uint32_t>(grid.width());
  msg.info.height = static_cast<uint32_t>(grid.height());
  msg.info.origin.position.x = grid.geometry().origin_x;
  msg.info.origin.position.y = grid.geometry().origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(grid.cells().size());
  for (size_t i = 0; i < grid.cells().size(); ++i)
    msg.data[i] = locale_core::occupancyFromCertainty(grid.cells()[i]);
  return msg;
}

locale_core::HimmGrid fromOccupancyGrid(const nav_msgs::OccupancyGrid& msg)
{
  const auto& q = msg.info.origin.orientation;
  if (std::abs(q.x) > 1e-9 || std::abs(q.y) > 1e-9 || std::abs(q.z) > 1e-9)
    throw std::invalid_argument("OccupancyGrid origin is rotated; HIMM grids are axis-aligned in their frame");
  locale_core::GridGeometry geometry;
  geometry.width = static_cast<int>(msg.info.width);
  geometry.height = static_cast<int>(msg.info.height);
  // The message stores a float: 0.2f becomes 0.2, not 0.20000000298, by keeping its 7 digits.
  char digits[32];
  std::snprintf(digits, sizeof(digits), "%.7g", static_cast<double>(msg.info.resolution));
  geometry.resolution = std::strtod(digits, nullptr);
  geometry.origin_x = msg.info.origin.position.x;
  geometry.origin_y = msg.info.origin.position.y;
  locale_core::HimmGrid grid(geometry);
  if (msg.data.size() != grid.cells().size())
    throw std::invalid_argument("OccupancyGrid holds " + std::to_string(msg.data.size()) + " cells, its info says " +
                                std::to_string(grid.cells().size()));
  std::vector<uint8_t> cells(msg.data.size());
  for (size_t i = 0; i < msg.data.size(); ++i)
    cells[i] = locale_core::certaintyFromOccupancy(msg.data[i]);
  grid.assign(cells);
  return grid;
}

locale_core::Pose2D toPose2D(const geometry_msgs::Transform& transform)
{
  const tf2::Quaternion q(transform.rotation.x, transform.rotation.y, transform.rotation.z, transform.rotation.w);
  return locale_core::Pose2D{ transform.translation.x, transform.translation.y, tf2::getYaw(q) };
}

}  // namespace locale_mapping

namespace locale_mapping
{
locale_core::Pose2D toOpticalPose2D(const geometry_msgs::Transform& transform)
{
  const auto& q = transform.rotation;
  // The rotated z axis: R * (0, 0, 1).
  const double zx = 2.0 * (q.x * q.z + q.w * q.y), zy = 2.0 * (q.y * q.z - q.w * q.x);
  return locale_core::Pose2D{ transform.translation.x, transform.translation.y, std::atan2(zy, zx) };
}
}  // namespace locale_mapping
