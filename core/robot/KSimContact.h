#pragma once
// The KSim 2.0 contact model (ContactModel::KSim, the default; docs/robot-model.md, "Contacts").
#include "robot/BodyContacts.h"
#include "robot/KheperaParams.h"

namespace arbib {

/// Michel's KSim 2.0 rule for a step from `start` whose attempted move hit `touch` (the deepest
/// overlap; read from KSim's source, TestCollision in robot.c). With the new heading
/// theta' = `newTheta` (rad) and the contact normal n (obstacle -> body), the hit lies towards
/// -n and a = -(n_x cos theta' + n_y sin theta') is the cosine of its angle from the heading:
/// - front or back, |a| >= cos(ksimFrontHalfAngle) (KSim's octant, 22.5 deg): the step is
///   cancelled, pose = start (position and heading);
/// - side: the translation is discarded, the body is put ksimPushBack (m, 1 mm) away from the
///   obstacle, (x, y) = start + ksimPushBack n, heading theta'; if that still overlaps, it is
///   pushed out (BodyContacts::resolve) or, failing that, left at the start position.
/// Draws nothing; allocates nothing.
void ksimBump(BodyContacts& body, const KheperaWorldModel& w, const KheperaParams& params,
              Pose& pose, const Pose& start, double newTheta, const BodyContacts::Touch& touch);

}  // namespace arbib
