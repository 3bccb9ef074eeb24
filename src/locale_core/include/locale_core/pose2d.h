/**
 * @file pose2d.h
 * @brief The stack's one planar point and pose type (REP-103: metres, radians, counter-clockwise from +x),
 * shared by the grids, the worlds, the logs and the locale graph.
 */
#pragma once

#include <cmath>

namespace locale_core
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

/// The unit vector at `angle` from +x.
inline Vec2 direction(double angle)
{
  return { std::cos(angle), std::sin(angle) };
}

/// An angle wrapped to (-pi, pi].
inline double normalizeAngle(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

/// A planar pose: a frame's origin and heading in its parent frame.
struct Pose2D
{
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return { x, y }; }

  /// This pose composed with `local`, a pose given in this pose's frame: `local` in the parent frame.
  Pose2D compose(const Pose2D& local) const
  {
    const double c = std::cos(theta), s = std::sin(theta);
    return { x + c * local.x - s * local.y, y + s * local.x + c * local.y, normalizeAngle(theta + local.theta) };
  }

  /// The parent frame seen from this pose: inverse().compose(*this) is the identity.
  Pose2D inverse() const
  {
    const double c = std::cos(theta), s = std::sin(theta);
    return { -c * x - s * y, s * x - c * y, normalizeAngle(-theta) };
  }

  /// `p`, a pose of the parent frame, in this pose's frame: inverse().compose(p).
  Pose2D relative(const Pose2D& p) const { return inverse().compose(p); }

  bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(theta); }
};

}  // namespace locale_core
