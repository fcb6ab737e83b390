#include "robot/FrictionContact.h"

#include <algorithm>
#include <cmath>

namespace arbib {

void applyFriction(BodyContacts& body, const KheperaWorldModel& w, double radius,
                   double frictionCoefficient, const Pose& before, Pose& pose) {
    for (int pass = 0; pass < 4; ++pass) {
        BodyContacts::Touch t;
        if (body.overlaps(w, radius, pose, t) == 0)
            return;
        const double dx = pose.x - before.x, dy = pose.y - before.y;
        const double into = dx * t.nx + dy * t.ny;
        if (!(into < 0.0))
            return;
        const double stopped = std::min(-t.separation, -into);
        const double tx = dx - into * t.nx, ty = dy - into * t.ny;
        const double slide = std::hypot(tx, ty);
        const double kept =
            slide > 0.0 ? std::max(0.0, slide - frictionCoefficient * stopped) / slide : 0.0;
        const double normal = into + stopped;  // what remains of the approach
        pose.x = before.x + tx * kept + normal * t.nx;
        pose.y = before.y + ty * kept + normal * t.ny;
    }
}

}  // namespace arbib
