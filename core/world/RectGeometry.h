#pragma once
// Exact double-precision geometry of one oriented rectangle (a WorldObject), shared by world
// validation, the sensor models and anything that needs distances to obstacles. Metres and
// radians in the world frame. A value type precomputing its rotation, so queries are cheap.
#include <array>

#include "world/World.h"

namespace arbib {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
};

/// Axis-aligned bounding box (m).
struct Aabb {
    double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
    bool overlaps(const Aabb& o) const {
        return minX <= o.maxX && o.minX <= maxX && minY <= o.maxY && o.minY <= maxY;
    }
};

class OrientedRect {
public:
    OrientedRect() = default;
    explicit OrientedRect(const WorldObject& o);
    OrientedRect(double cx, double cy, double angle, double length, double width);

    /// The four corners, counter-clockwise starting at (-length/2, -width/2) in the local frame.
    std::array<Vec2, 4> corners() const;
    const Aabb& bounds() const { return aabb_; }
    Vec2 centre() const { return {cx_, cy_}; }

    /// True when (px, py) lies inside or on the boundary.
    bool contains(double px, double py) const;
    /// Euclidean distance from the point to the rectangle (0 inside).
    double distanceTo(double px, double py) const;
    /// Distance along the unit direction (dx, dy) from (ox, oy) to the first boundary point,
    /// 0 when the origin is inside, or a negative value when the ray misses within maxDist.
    double rayDistance(double ox, double oy, double dx, double dy, double maxDist) const;
    /// True when the closed segment a-b meets the rectangle.
    bool intersectsSegment(double ax, double ay, double bx, double by) const;

private:
    /// World point to the local frame (x along the length axis).
    Vec2 toLocal(double px, double py) const {
        const double rx = px - cx_, ry = py - cy_;
        return {c_ * rx + s_ * ry, -s_ * rx + c_ * ry};
    }
    /// Liang-Barsky clip of the local segment p + t d, t in [0, tMax]; returns the entry t or
    /// a negative value when it misses.
    double clipEntry(Vec2 p, Vec2 d, double tMax) const;

    double cx_ = 0.0, cy_ = 0.0, c_ = 1.0, s_ = 0.0, hl_ = 0.0, hw_ = 0.0;
    Aabb aabb_;
};

}  // namespace arbib
