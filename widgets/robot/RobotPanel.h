#pragma once
#include <QWidget>
#include <array>

#include "arena/ArenaSnapshot.h"

class QLabel;

namespace arbib {

class ValueBar;

/// The robot's instruments as numbers and bars: the 8 IR proximity values (0..1023, high =
/// near), the 8 ambient light values (raw, low = bright; the bar shows brightness) and the two
/// wheel speeds (mm/s, signed). Reads snapshots only. Meant to sit in the "Robot" dock.
class RobotPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobotPanel(QWidget* parent = nullptr);

    void setSnapshot(const ArenaSnapshot& snapshot);

    /// The text shown for IR sensor i, light sensor i and the wheels (for tests).
    QString irText(int i) const;
    QString lightText(int i) const;
    QString wheelText(int side) const;  ///< 0 = left, 1 = right

private:
    std::array<ValueBar*, kSensorCount> ir_{};
    std::array<ValueBar*, kSensorCount> light_{};
    std::array<ValueBar*, 2> wheels_{};
    QLabel* pose_ = nullptr;
};

/// Short names of the sensor positions in the robot's read-out order ("left 90°" ...).
QString sensorPositionName(int index);

}  // namespace arbib
