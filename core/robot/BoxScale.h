#pragma once
// The one place where SI metres meet Box2D units. Box2D 2.4 is tuned for objects of 0.1-10
// units and works in float; its slop constants (b2_linearSlop = 0.005 units) would leave a
// 55 mm robot ~10 mm short of walls at 1 unit = 1 m. We use 1 Box2D unit = 0.1 m (1 dm): the
// robot's radius is 0.275 units, the 1 m arena 10 units. Only the collision module is used
// (shapes and b2Collide* on shapes placed relative to the robot, so float rounding stays below
// 1e-7 m); the robot's pose itself is kept in double-precision metres.
#include <box2d/box2d.h>

namespace arbib {

/// Metres per Box2D unit.
constexpr double kMetresPerBoxUnit = 0.1;

/// Metres to Box2D units.
inline float toBox(double metres) {
    return static_cast<float>(metres / kMetresPerBoxUnit);
}
inline b2Vec2 toBox(double xMetres, double yMetres) {
    return {toBox(xMetres), toBox(yMetres)};
}
/// Box2D units to metres.
inline double fromBox(float units) {
    return static_cast<double>(units) * kMetresPerBoxUnit;
}

}  // namespace arbib
