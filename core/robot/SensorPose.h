#pragma once
// The poses of the Khepera's 8 sensors in its own frame (x forward, y left; metres).
#include <algorithm>

#include "types/SensorFrame.h"

namespace arbib {

namespace robotframe {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
}  // namespace robotframe

/// Pose of sensor i in the robot frame (x forward, y left; metres) and its axis (rad).
struct SensorPose {
    double x, y, heading;
};

/// The 8 sensors in the real robot's read-out order (docs/robot-model.md, "Geometry").
inline constexpr SensorPose kSensorPoses[kSensorCount] = {
    {0.0095, 0.023, 90.0 * robotframe::kDeg},
    {0.018, 0.0175, 45.0 * robotframe::kDeg},
    {0.0245, 0.0055, 0.0},
    {0.0245, -0.0055, 0.0},
    {0.018, -0.0175, -45.0 * robotframe::kDeg},
    {0.0095, -0.023, -90.0 * robotframe::kDeg},
    {-0.023, -0.0095, 180.0 * robotframe::kDeg},
    {-0.023, 0.0095, 180.0 * robotframe::kDeg},
};

/// Pose of sensor `index` (clamped to 0..7).
inline SensorPose sensorPose(int index) {
    return kSensorPoses[std::clamp(index, 0, kSensorCount - 1)];
}

}  // namespace arbib
