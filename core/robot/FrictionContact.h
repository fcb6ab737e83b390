#pragma once
// The Coulomb friction contact model (ContactModel::Friction; docs/robot-model.md, "Contacts").
#include "robot/BodyContacts.h"

namespace arbib {

/// Coulomb friction between the body's shell and an obstacle, coefficient mu
/// (`frictionCoefficient`, dimensionless; 0.5 by default), for a substep of move() that started
/// at `before` and ended at `pose`. For each obstacle overlapped (deepest first, at most four
/// passes), with the displacement d = pose - before (m), the contact normal n and the
/// penetration p = -separation (m):
///   into = d . n (< 0 when approaching), stopped = min(p, -into), t = d - into n,
///   kept = max(0, |t| - mu stopped) / |t|, pose = before + kept t + (into + stopped) n:
/// the body is moved back out along n by the part of the displacement the contact stops and the
/// part along the obstacle is shortened by mu times that part, the impulse a rigid-body contact
/// solver applies for one contact with restitution 0. What overlap remains is left to
/// BodyContacts::resolve(). A robot sticks when tan(angle into the wall) > 1 / mu. Draws
/// nothing; allocates nothing.
void applyFriction(BodyContacts& body, const KheperaWorldModel& w, double radius,
                   double frictionCoefficient, const Pose& before, Pose& pose);

}  // namespace arbib
