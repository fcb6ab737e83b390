#pragma once
// The little geometry every model of the simulated Khepera shares: the rotation of a robot-frame
// point into the world frame, the wrapping of headings and the margin of the skip tests. Written
// once, inline, so that every model rounds alike. Internal to robot/ (not included by Khepera.h).
#include <cmath>

#include "robot/SensorPose.h"

namespace arbib::robotframe {

/// `a` (rad) wrapped into [-pi, pi].
inline double wrapAngle(double a) {
    // remainder(a, 2 pi) returns a itself whenever |a| <= pi (the nearest multiple is 0, and pi
    // is exactly half the double 2 pi), so only the rare wrap pays for the library call.
    if (std::abs(a) <= kPi)
        return a;
    return std::remainder(a, 2.0 * kPi);
}

/// The point (ox, oy) + rotation(c, s) (qx, qy), written once so that every caller rounds alike.
inline double rotatedX(double ox, double c, double s, double qx, double qy) {
    return ox + c * qx - s * qy;
}
inline double rotatedY(double oy, double c, double s, double qx, double qy) {
    return oy + s * qx + c * qy;
}

/// Margin (m) on every conservative skip test: far above the rounding of the positions
/// (< 1e-15 m) and of Box2D's float arithmetic (< 1e-7 m at our scale).
constexpr double kSkipMargin = 1e-5;

}  // namespace arbib::robotframe
