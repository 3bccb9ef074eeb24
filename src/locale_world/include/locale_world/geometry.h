/**
 * @file geometry.h
 * @brief Planar geometry of worlds: rays, segments, polygons (points and poses are locale_core's).
 */
#pragma once

#include <cmath>
#include <vector>

#include "locale_core/pose2d.h"

namespace locale_world
{
using locale_core::direction;
using locale_core::normalizeAngle;
using locale_core::Pose2D;
using locale_core::Vec2;

/**
 * @brief Where a ray from `origin` along the unit vector `dir` meets segment a-b.
 * @return the distance along the ray, or a negative value if it misses.
 */
inline double raySegment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b)
{
  const Vec2 e = b - a;
  const double denom = dir.cross(e);
  if (std::abs(denom) < 1e-12)
    return -1.0;
  const Vec2 w = a - origin;
  const double t = w.cross(e) / denom;
  const double s = w.cross(dir) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0)
    return -1.0;
  return t;
}

/// Distance from point p to segment a-b.
inline double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const Vec2 e = b - a;
  const double len2 = e.dot(e);
  double t = len2 > 0.0 ? (p - a).dot(e) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (p - (a + e * t)).norm();
}

/// Even-odd rule; points on the border count either way.
inline bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& polygon)
{
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

/// Area enclosed by a simple polygon (the shoelace formula), either winding.
inline double polygonArea(const std::vector<Vec2>& polygon)
{
  double twice = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2.0;
}

/// Largest distance between two vertices: a polygon's extent.
inline double polygonDiameter(const std::vector<Vec2>& polygon)
{
  double d = 0.0;
  for (const Vec2& a : polygon)
    for (const Vec2& b : polygon)
      d = std::max(d, (a - b).norm());
  return d;
}

}  // namespace locale_world
