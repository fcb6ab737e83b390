#pragma once
// The simulated Khepera I: a 55 mm disc with two wheels, 8 IR proximity sensors and 8 ambient
// light sensors (khepera.md). Sensor models: Michel 1996 (the paper's simulator, default) or the
// real Khepera II calibration curve for IR; Michel 1996 light with optional occlusion by
// obstacles. Motion: differential drive with Michel's motor noise; contacts with obstacles are
// resolved with Box2D's collision routines so the body never overlaps an obstacle.
// SI units throughout (m, s, rad); the Box2D scale conversion lives in one place (BoxScale.h).
// All randomness comes from the Rng passed in, so one seeded generator drives a whole run.
#include <memory>

#include "robot/SensorFrame.h"
#include "util/Rng.h"
#include "world/World.h"

namespace arbib {

enum class IrModel { Michel1996, KheperaII };

struct KheperaParams {
    double radius = 0.0275;        ///< body radius (m), 55 mm diameter
    double wheelBase = 0.053;      ///< distance between the wheels (m), real robot
    IrModel irModel = IrModel::Michel1996;
    bool sensorNoise = true;       ///< Michel's IR x U[0.9,1.1) and light x U[0.95,1.05) factors
    bool motorNoise = true;        ///< translation x U[0.9,1.1), rotation x U[0.95,1.05)
    double translationNoise = 0.10;
    double rotationNoise = 0.05;
    bool lightOcclusion = true;    ///< obstacles between a lamp and a sensor block its light
};

/// Pose of sensor i in the robot frame (x forward, y left; metres) and its axis (rad).
struct SensorPose {
    double x, y, heading;
};
SensorPose sensorPose(int index);

class KheperaSim {
public:
    KheperaSim(const World& world, const KheperaParams& params = {});
    ~KheperaSim();
    KheperaSim(const KheperaSim&);
    KheperaSim& operator=(const KheperaSim&);

    /// Replaces the world (rebuilds the obstacle raster and collision shapes); keeps the pose.
    void setWorld(const World& world);
    const World& world() const;
    const KheperaParams& params() const;
    void setParams(const KheperaParams& params);

    const Pose& pose() const;
    /// Places the robot; if that overlaps an obstacle it is pushed out to the nearest free pose.
    void setPose(const Pose& pose);

    /// Reads all 16 sensors at the current pose (raw robot units, see SensorFrame).
    SensorFrame sense(Rng& rng) const;
    /// Drives for `dt` seconds at the commanded wheel speeds (m/s) with motor noise, then
    /// resolves contacts. Returns the number of obstacles (and border sides) in contact after
    /// the move; 0 means the robot moved freely.
    int move(const WheelSpeeds& command, double dt, Rng& rng);

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace arbib
