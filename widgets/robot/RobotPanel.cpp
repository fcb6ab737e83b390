#include "robot/RobotPanel.h"

#include <QCoreApplication>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "common/ValueBar.h"

namespace arbib {

namespace {
constexpr double kIrMax = 1023.0;
constexpr double kLightBright = 50.0;
constexpr double kLightDark = 500.0;
constexpr double kMaxWheelMmS = 80.0;  // SimulationParams::maxWheelSpeed default, mm/s
constexpr double kPi = 3.14159265358979323846;
}  // namespace

QString sensorPositionName(int index) {
    static const char* const names[kSensorCount] = {
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "left 90°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "left 45°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "left 10°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "right 10°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "right 45°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "right 90°"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "back right"),
        QT_TRANSLATE_NOOP("arbib::RobotPanel", "back left"),
    };
    if (index < 0 || index >= kSensorCount)
        return {};
    return QCoreApplication::translate("arbib::RobotPanel", names[index]);
}

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);

    auto makeGroup = [this, layout](const QString& title, std::array<ValueBar*, kSensorCount>& bars,
                                    double maximum, const QColor& color, const QString& tip) {
        auto* box = new QGroupBox(title, this);
        auto* grid = new QGridLayout(box);
        grid->setVerticalSpacing(2);
        for (int i = 0; i < kSensorCount; ++i) {
            auto* name =
                new QLabel(QStringLiteral("%1  %2").arg(i).arg(sensorPositionName(i)), box);
            bars[i] = new ValueBar(box);
            bars[i]->setRange(0.0, maximum);
            bars[i]->setColor(color);
            bars[i]->setToolTip(tip);
            grid->addWidget(name, i, 0);
            grid->addWidget(bars[i], i, 1);
        }
        grid->setColumnStretch(1, 1);
        layout->addWidget(box);
    };
    makeGroup(tr("IR proximity"), ir_, kIrMax, QColor(230, 120, 60),
              tr("Raw IR value, 0 (nothing) to 1023 (touching)"));
    makeGroup(tr("Ambient light"), light_, 1.0, QColor(240, 200, 40),
              tr("Raw light value, ~50 (bright) to ~500 (dark); the bar shows brightness"));

    auto* wheelBox = new QGroupBox(tr("Wheel speeds (mm/s)"), this);
    auto* wheelGrid = new QGridLayout(wheelBox);
    const QString sides[2] = {tr("left"), tr("right")};
    for (int s = 0; s < 2; ++s) {
        wheels_[s] = new ValueBar(wheelBox);
        wheels_[s]->setRange(-kMaxWheelMmS, kMaxWheelMmS);
        wheels_[s]->setColor(QColor(90, 170, 90));
        wheelGrid->addWidget(new QLabel(sides[s], wheelBox), s, 0);
        wheelGrid->addWidget(wheels_[s], s, 1);
    }
    wheelGrid->setColumnStretch(1, 1);
    layout->addWidget(wheelBox);

    pose_ = new QLabel(this);
    pose_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(pose_);
    layout->addStretch(1);

    setSnapshot(ArenaSnapshot{});
}

void RobotPanel::setSnapshot(const ArenaSnapshot& s) {
    for (int i = 0; i < kSensorCount; ++i) {
        ir_[i]->setValue(s.sensors.ir[i], QString::number(s.sensors.ir[i], 'f', 0));
        const double raw = s.sensors.light[i];
        const double bright = (kLightDark - raw) / (kLightDark - kLightBright);
        light_[i]->setValue(bright, QString::number(raw, 'f', 0));
    }
    const double speeds[2] = {s.speeds.left, s.speeds.right};
    for (int side = 0; side < 2; ++side) {
        const double mmS = speeds[side] * 1000.0;
        wheels_[side]->setValue(mmS, QString::number(mmS, 'f', 1));
    }
    pose_->setText(tr("x %1 mm, y %2 mm, heading %3°")
                       .arg(s.pose.x * 1000.0, 0, 'f', 1)
                       .arg(s.pose.y * 1000.0, 0, 'f', 1)
                       .arg(std::remainder(s.pose.theta, 2.0 * kPi) * 180.0 / kPi, 0, 'f', 1));
}

QString RobotPanel::irText(int i) const {
    return ir_.at(i)->text();
}
QString RobotPanel::lightText(int i) const {
    return light_.at(i)->text();
}
QString RobotPanel::wheelText(int side) const {
    return wheels_.at(side)->text();
}

}  // namespace arbib
