#pragma once
// The simulated Khepera behind the RobotLink interface, for running the real-robot control path
// (ControlLoop, calibration, D units, odometry) without hardware. It advances in lock step with
// the loop: each setSpeeds() drives the robot for one control period (KheperaSim::move) at the
// commanded D speeds (8 mm/s per unit); requestSensors() reads the sensors at the current pose
// (KheperaSim::sense) and, for odometry, position counters accumulated from the commanded wheel
// travel (the wheels slip against walls, as a real robot's do). Results are delivered through
// the event loop, like a real link's.
#include <functional>
#include <memory>

#include "khepera/RobotLink.h"
#include "robot/Khepera.h"
#include "util/Rng.h"
#include "world/World.h"

namespace arbib {

class SimulatedLink : public RobotLink {
    Q_OBJECT
public:
    SimulatedLink(const World& world, const KheperaParams& robot = {},
                  double controlPeriodS = 0.030, std::uint64_t seed = 1, QObject* parent = nullptr);
    ~SimulatedLink() override;

    QString description() const override;
    bool isOpen() const override { return open_; }
    bool isBusy() const override { return busy_; }
    void open() override;
    void close() override;
    void requestSensors(bool odometry) override;
    void setSpeeds(int leftUnits, int rightUnits) override;
    void stopMotors() override;

    /// The simulated robot (its true pose, for comparison with odometry).
    const KheperaSim& robot() const { return *robot_; }
    void setPose(const Pose& pose);

private:
    void deliver(std::function<void()> emitter);
    std::unique_ptr<KheperaSim> robot_;
    Rng rng_;
    double periodS_;
    bool open_ = false;
    bool busy_ = false;
    std::uint64_t generation_ = 0;
    double leftPulses_ = 0.0;
    double rightPulses_ = 0.0;
};

}  // namespace arbib
