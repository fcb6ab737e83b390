#include "world/RectGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arbib {

OrientedRect::OrientedRect(const WorldObject& o)
    : OrientedRect(o.x, o.y, o.angle, o.length, o.width) {}

OrientedRect::OrientedRect(double cx, double cy, double angle, double length, double width)
    : cx_(cx),
      cy_(cy),
      c_(std::cos(angle)),
      s_(std::sin(angle)),
      hl_(0.5 * length),
      hw_(0.5 * width) {
    const double ex = std::abs(c_) * hl_ + std::abs(s_) * hw_;
    const double ey = std::abs(s_) * hl_ + std::abs(c_) * hw_;
    aabb_ = {cx_ - ex, cy_ - ey, cx_ + ex, cy_ + ey};
}

std::array<Vec2, 4> OrientedRect::corners() const {
    const double lx[4] = {-hl_, hl_, hl_, -hl_};
    const double ly[4] = {-hw_, -hw_, hw_, hw_};
    std::array<Vec2, 4> out;
    for (int i = 0; i < 4; ++i) {
        out[i] = {cx_ + c_ * lx[i] - s_ * ly[i], cy_ + s_ * lx[i] + c_ * ly[i]};
    }
    return out;
}

bool OrientedRect::contains(double px, double py) const {
    const Vec2 l = toLocal(px, py);
    return std::abs(l.x) <= hl_ && std::abs(l.y) <= hw_;
}

double OrientedRect::distanceTo(double px, double py) const {
    const Vec2 l = toLocal(px, py);
    const double dx = std::max(std::abs(l.x) - hl_, 0.0);
    const double dy = std::max(std::abs(l.y) - hw_, 0.0);
    return std::hypot(dx, dy);
}

double OrientedRect::clipEntry(Vec2 p, Vec2 d, double tMax) const {
    double t0 = 0.0, t1 = tMax;
    const double pc[2] = {p.x, p.y};
    const double dc[2] = {d.x, d.y};
    const double h[2] = {hl_, hw_};
    for (int k = 0; k < 2; ++k) {
        if (dc[k] == 0.0) {
            if (std::abs(pc[k]) > h[k])
                return -1.0;
            continue;
        }
        double ta = (-h[k] - pc[k]) / dc[k];
        double tb = (h[k] - pc[k]) / dc[k];
        if (ta > tb)
            std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1)
            return -1.0;
    }
    return t0;
}

double OrientedRect::rayDistance(double ox, double oy, double dx, double dy, double maxDist) const {
    const Vec2 p = toLocal(ox, oy);
    const Vec2 d{c_ * dx + s_ * dy, -s_ * dx + c_ * dy};
    return clipEntry(p, d, maxDist);
}

bool OrientedRect::intersectsSegment(double ax, double ay, double bx, double by) const {
    const Vec2 p = toLocal(ax, ay);
    const Vec2 q = toLocal(bx, by);
    return clipEntry(p, {q.x - p.x, q.y - p.y}, 1.0) >= 0.0;
}

}  // namespace arbib
