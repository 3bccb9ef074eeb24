/**
 * @file geometry.h
 * @brief Planar geometry for the simulator: points, segments, rays, polygons.
 */
#pragma once

#include <cmath>
#include <vector>

namespace locale_sim
{
struct Vec2
{
  double x = 0.0;
  double y = 0.0;
  Vec2 operator+(const Vec2& o) const { return { x + o.x, y + o.y }; }
  Vec2 operator-(const Vec2& o) const { return { x - o.x, y - o.y }; }
  Vec2 operator*(double k) const { return { x * k, y * k }; }
  double dot(const Vec2& o) const { return x * o.x + y * o.y; }
  double cross(const Vec2& o) const { return x * o.y - y * o.x; }
  double norm() const { return std::hypot(x, y); }
};

inline Vec2 direction(double angle)
{
  return { std::cos(angle), std::sin(angle) };
}

/// A planar pose (REP-103).
struct Pose
{
  double x = 0.0, y = 0.0, theta = 0.0;
  Vec2 position() const { return { x, y }; }
  /// This pose composed with a pose expressed in it.
  Pose compose(const Pose& local) const
  {
    const double c = std::cos(theta), s = std::sin(theta);
    return { x + c * local.x - s * local.y, y + s * local.x + c * local.y, normalizeAngle(theta + local.theta) };
  }
  /// The pose that maps this one's frame to the parent: inverse().compose(*this) is the identity.
  Pose inverse() const
  {
    const double c = std::cos(theta), s = std::sin(theta);
    return { -c * x - s * y, s * x - c * y, normalizeAngle(-theta) };
  }
  static double normalizeAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }
};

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

/// Largest distance between two vertices: a polygon's extent.
inline double polygonDiameter(const std::vector<Vec2>& polygon)
{
  double d = 0.0;
  for (const Vec2& a : polygon)
    for (const Vec2& b : polygon)
      d = std::max(d, (a - b).norm());
  return d;
}

}  // namespace locale_sim
