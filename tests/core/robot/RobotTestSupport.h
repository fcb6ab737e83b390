#pragma once
// Independent geometry for the robot tests: an empty arena and the body's gap computed the
// plain way, without the simulator's broad phase or certificates.
#include <algorithm>

#include "world/RectGeometry.h"
#include "world/World.h"

namespace arbib::test {

/// A 1 m x 1 m arena with nothing in it but its solid border; start in the middle facing +x.
inline World emptyArena() {
    World w;
    w.robotStart = {0.5, 0.5, 0.0};
    return w;
}

/// Smallest gap (m) between a disc of `radius` at `p` and any obstacle or arena side;
/// negative when they overlap.
inline double gap(const World& w, const Pose& p, double radius) {
    double g = std::min(std::min(p.x, w.width - p.x), std::min(p.y, w.height - p.y)) - radius;
    for (const WorldObject& o : w.objects)
        g = std::min(g, OrientedRect(o).distanceTo(p.x, p.y) - radius);
    return g;
}

}  // namespace arbib::test
