#include "robot/BodyContacts.h"

#include <algorithm>
#include <cmath>

namespace arbib {

using namespace robotframe;

void BodyContacts::reset(const KheperaWorldModel& w) {
    stamp_.assign(w.rects.size(), 0);
    stampGen_ = 0;
    certGap_ = -1.0;
}

template <typename F>
void BodyContacts::forNear(const KheperaWorldModel& w, double x, double y, double reach, F&& f) {
    if (++stampGen_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0u);
        stampGen_ = 1;
    }
    const int c0 = w.cellCol(x - reach), c1 = w.cellCol(x + reach);
    const int r0 = w.cellRow(y - reach), r1 = w.cellRow(y + reach);
    for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
            const int cell = r * w.gridCols + c;
            for (int k = w.cellStart[cell]; k < w.cellStart[cell + 1]; ++k) {
                const int idx = w.cellItems[k];
                if (stamp_[idx] == stampGen_)
                    continue;
                stamp_[idx] = stampGen_;
                f(idx);
            }
        }
    }
}

void BodyContacts::renewCertificate(const KheperaWorldModel& w, const Pose& pose) {
    if (certGap_ >= 0.0 && std::abs(pose.x - certX_) + std::abs(pose.y - certY_) < 0.001)
        return;
    // Objects outside the grid cells of the square of half-size kWindow are farther than
    // kWindow (Chebyshev): the window's objects and the edge decide the rest.
    constexpr double kWindow = KheperaWorldModel::kGridCell;
    const World& world = w.world;
    double gap = std::min({kWindow, pose.x, world.width - pose.x, pose.y, world.height - pose.y});
    forNear(w, pose.x, pose.y, kWindow, [&](int idx) {
        const Aabb& b = w.rects[idx].bounds();
        const double gx = std::max(b.minX - pose.x, pose.x - b.maxX);
        const double gy = std::max(b.minY - pose.y, pose.y - b.maxY);
        gap = std::min(gap, std::max(gx, gy));
    });
    certX_ = pose.x;
    certY_ = pose.y;
    certGap_ = std::max(gap, 0.0);
}

bool BodyContacts::collide(const KheperaWorldModel& w, const Pose& pose, int idx, double radius,
                           double& separation, b2Vec2& normal) {
    const Vec2 c = w.rects[idx].centre();
    const b2Transform xfA(toBox(c.x - pose.x, c.y - pose.y), b2Rot(w.shapeAngles[idx]));
    const b2Transform xfB(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
    b2CircleShape circle;
    circle.m_p.SetZero();
    circle.m_radius = toBox(radius);
    b2Manifold m;
    b2CollidePolygonAndCircle(&m, &w.shapes[idx], xfA, &circle, xfB);
    if (m.pointCount == 0)
        return false;
    b2WorldManifold wm;
    wm.Initialize(&m, xfA, w.shapes[idx].m_radius, xfB, circle.m_radius);
    separation = fromBox(wm.separations[0]);
    normal = wm.normal;
    return true;
}

bool BodyContacts::clampToArena(const World& w, double r, Pose& pose) {
    const double nx = std::clamp(pose.x, r, w.width - r);
    const double ny = std::clamp(pose.y, r, w.height - r);
    const bool moved = nx != pose.x || ny != pose.y;
    pose.x = nx;
    pose.y = ny;
    return moved;
}

bool BodyContacts::resolve(const KheperaWorldModel& w, double r, Pose& pose, int iterations) {
    for (int it = 0; it < iterations; ++it) {
        bool moved = clampToArena(w.world, r, pose);
        renewCertificate(w, pose);
        if (!moved && certainlyClear(pose, r + kContactGap))
            return true;  // every object below would be certainlyApart()
        forNear(w, pose.x, pose.y, r + kContactGap, [&](int idx) {
            // Apart means no manifold or a positive separation: nothing to push.
            if (certainlyApart(w, pose, idx, r))
                return;
            double sep = 0.0;
            b2Vec2 n;
            if (collide(w, pose, idx, r, sep, n) && sep < -kPenetrationSlop) {
                pose.x -= sep * static_cast<double>(n.x);
                pose.y -= sep * static_cast<double>(n.y);
                moved = true;
            }
        });
        if (!moved)
            return true;
    }
    clampToArena(w.world, r, pose);
    return clearanceAt(w, r, pose.x, pose.y) >= -10.0 * kPenetrationSlop;
}

int BodyContacts::overlaps(const KheperaWorldModel& w, double r, const Pose& pose, Touch& deepest) {
    const World& world = w.world;
    int n = 0;
    auto take = [&](double nx, double ny, double sep) {
        if (!(sep < -kPenetrationSlop))
            return;
        if (n == 0 || sep < deepest.separation)
            deepest = {nx, ny, sep};
        ++n;
    };
    take(1.0, 0.0, pose.x - r);
    take(-1.0, 0.0, world.width - pose.x - r);
    take(0.0, 1.0, pose.y - r);
    take(0.0, -1.0, world.height - pose.y - r);
    renewCertificate(w, pose);
    if (certainlyClear(pose, r + kContactGap))
        return n;
    forNear(w, pose.x, pose.y, r + kContactGap, [&](int idx) {
        if (certainlyApart(w, pose, idx, r))
            return;
        double sep = 0.0;
        b2Vec2 nrm;
        if (collide(w, pose, idx, r, sep, nrm))
            take(static_cast<double>(nrm.x), static_cast<double>(nrm.y), sep);
    });
    return n;
}

double BodyContacts::clearanceAt(const KheperaWorldModel& w, double r, double x, double y) {
    const World& world = w.world;
    double gap = std::min(std::min(x, world.width - x), std::min(y, world.height - y)) - r;
    for (const OrientedRect& rect : w.rects) {
        const Aabb& b = rect.bounds();
        if (b.maxX < x - r - gap || b.minX > x + r + gap || b.maxY < y - r - gap ||
            b.minY > y + r + gap) {
            continue;
        }
        gap = std::min(gap, rect.distanceTo(x, y) - r);
    }
    return gap;
}

int BodyContacts::countContacts(const KheperaWorldModel& w, double r, const Pose& pose) const {
    if (certainlyClear(pose, r + kContactGap))
        return 0;  // no side within reach, every object certainlyApart()
    int n = 0;
    if (pose.x - r <= kContactGap)
        ++n;
    if (w.world.width - pose.x - r <= kContactGap)
        ++n;
    if (pose.y - r <= kContactGap)
        ++n;
    if (w.world.height - pose.y - r <= kContactGap)
        ++n;
    const double reach = r + kContactGap;
    const int c0 = w.cellCol(pose.x - reach), c1 = w.cellCol(pose.x + reach);
    const int r0 = w.cellRow(pose.y - reach), r1 = w.cellRow(pose.y + reach);
    // Without the mutable stamp (const): count an object in the first cell that holds it.
    for (int row = r0; row <= r1; ++row) {
        for (int col = c0; col <= c1; ++col) {
            const int cell = row * w.gridCols + col;
            for (int k = w.cellStart[cell]; k < w.cellStart[cell + 1]; ++k) {
                const int idx = w.cellItems[k];
                if (certainlyApart(w, pose, idx, reach))
                    continue;
                const Aabb& b = w.rects[idx].bounds();
                const int firstCol = std::max(c0, w.cellCol(b.minX));
                const int firstRow = std::max(r0, w.cellRow(b.minY));
                if (firstCol != col || firstRow != row)
                    continue;
                double sep = 0.0;
                b2Vec2 nrm;
                if (collide(w, pose, idx, reach, sep, nrm))
                    ++n;
            }
        }
    }
    return n;
}

void BodyContacts::place(const KheperaWorldModel& w, double r, Pose& pose, const Pose& p) {
    const World& world = w.world;
    pose = p;
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y)) {
        pose.x = 0.5 * world.width;
        pose.y = 0.5 * world.height;
    }
    if (!std::isfinite(pose.theta))
        pose.theta = 0.0;
    pose.theta = wrapAngle(pose.theta);
    if (resolve(w, r, pose, 64) && clearanceAt(w, r, pose.x, pose.y) >= -kPenetrationSlop)
        return;
    const Pose origin = pose;
    const double maxR = std::max(world.width, world.height);
    for (double ring = 0.005; ring <= maxR; ring += 0.005) {
        const int steps = std::max(8, static_cast<int>(2.0 * kPi * ring / 0.005));
        for (int k = 0; k < steps; ++k) {
            const double a = 2.0 * kPi * k / steps;
            pose.x = origin.x + ring * std::cos(a);
            pose.y = origin.y + ring * std::sin(a);
            clampToArena(world, r, pose);
            if (clearanceAt(w, r, pose.x, pose.y) >= 0.0)
                return;
        }
    }
    pose = origin;  // nowhere free: leave it where the push-out put it
}

}  // namespace arbib
