#include "robot/KSimContact.h"

#include <cmath>

namespace arbib {

void ksimBump(BodyContacts& body, const KheperaWorldModel& w, const KheperaParams& params,
              Pose& pose, const Pose& start, double newTheta, const BodyContacts::Touch& touch) {
    const double c = std::cos(newTheta), s = std::sin(newTheta);
    // The hit lies towards -normal; its angle from the heading axis decides the class.
    const double along = -(touch.nx * c + touch.ny * s);
    if (std::abs(along) >= std::cos(params.ksimFrontHalfAngle)) {
        pose = start;
        return;
    }
    pose.x = start.x + params.ksimPushBack * touch.nx;
    pose.y = start.y + params.ksimPushBack * touch.ny;
    pose.theta = newTheta;
    BodyContacts::Touch other;
    if (body.overlaps(w, params.radius, pose, other) > 0 &&
        !body.resolve(w, params.radius, pose, BodyContacts::kContactIterations)) {
        pose.x = start.x;
        pose.y = start.y;
    }
}

}  // namespace arbib
