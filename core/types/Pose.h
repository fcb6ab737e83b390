#pragma once
// Where a robot is: shared by worlds (their start pose), the body and the analysis
// (docs/architecture.md).

namespace arbib {

/// Position and heading of the robot in the world frame: metres from the arena's lower-left
/// corner, x right, y up; theta in radians counter-clockwise from +x.
struct Pose {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
};

}  // namespace arbib
