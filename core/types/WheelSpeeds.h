#pragma once
// The command from the nervous system to the body (docs/architecture.md).

namespace arbib {

/// Wheel speeds in metres per second (SI), positive = forward.
struct WheelSpeeds {
    double left = 0.0;
    double right = 0.0;
};

}  // namespace arbib
