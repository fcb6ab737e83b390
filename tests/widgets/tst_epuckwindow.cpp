// The workbench driving a real e-puck, played by the in-process virtual e-puck on a pty: the
// status names the e-puck, the arena draws its body, the robot panel gives the speed command in
// steps/s and shows the readings mapped onto the Khepera positions its labels name (what the
// network read), not the e-puck's raw values in its own order; back in simulation the labels
// follow the simulated body.
#include <QAction>
#include <QLabel>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <memory>

#include "arena/ArenaView.h"
#include "khepera/KheperaEmulator.h"
#include "khepera/VirtualEPuck.h"
#include "link/ConnectionDialog.h"
#include "link/RealRobotRunner.h"
#include "mainwindow/MainWindow.h"
#include "network/NetworkJson.h"
#include "robot/RobotPanel.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {
constexpr int kTimeoutMs = 20000;  // generous: the machine may be heavily loaded

QString labelText(const MainWindow& w, const char* name) {
    const auto* label = w.findChild<QLabel*>(QString::fromLatin1(name));
    return label ? label->text() : QString();
}
}  // namespace

class TestEPuckWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(settingsDir_.isValid());
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
        QCoreApplication::setOrganizationName(QStringLiteral("ARBIB-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_epuckwindow"));
    }

    void showsTheEPuckInItsUnitsAndPositions() {
        QTemporaryDir dir;
        EmulatorParams ep;
        ep.linkPath = dir.filePath(QStringLiteral("epuck"));
        const World world = builtinWorld(QStringLiteral("arena"));
        auto robot = std::make_unique<VirtualEPuck>(world);
        // Facing +y with the arena's right wall 15 mm from the body's right side: the e-puck's
        // right sensor (its IR2) sees the wall, the left ones see nothing.
        const double radius = 0.037;
        robot->setPose({world.width - radius - 0.015, world.height / 2.0, std::acos(0.0)});
        KheperaEmulator emu(std::move(robot), ep);
        QString error;
        QVERIFY2(emu.start(&error), qPrintable(error));

        MainWindow w(world, readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR
                                                          "/examples/networks/figure2.json")));
        w.resize(1400, 900);
        w.show();
        RobotConnectionSettings s;
        s.robot = RobotKind::EPuck;
        s.device = ep.linkPath;
        s.baudRate = 115200;
        s.maxSpeedUnits = 621;
        w.useRealRobot(s);
        QTRY_VERIFY_WITH_TIMEOUT(w.realRobot().isConnected(), kTimeoutMs);
        QTRY_VERIFY2_WITH_TIMEOUT(
            labelText(w, "robotLabel").startsWith(QStringLiteral("Real e-puck: connected")),
            qPrintable(labelText(w, "robotLabel")), kTimeoutMs);
        QCOMPARE(w.realRobot().robot(), RobotKind::EPuck);
        QCOMPARE(w.arenaView().robotBody(), RobotKind::EPuck);

        w.setRunning(true);
        QTRY_VERIFY_WITH_TIMEOUT(w.realRobot().stepCount() >= 5, kTimeoutMs);
        w.setRunning(false);
        QTRY_VERIFY_WITH_TIMEOUT(!w.realRobot().isRunning(), kTimeoutMs);
        // The panel shows the mapped frame of the last step: Khepera position 5 (right 90 deg)
        // reads the wall, position 0 (left 90 deg) nothing; the raw reading has the wall at the
        // e-puck's index 2 (its right sensor), which the Khepera's index 2 (left 10 deg) is not.
        // The panel pulls at a capped rate, so the last snapshot reaches it a little later (a
        // fixed 200 ms wait was once too short under load).
        const RobotStep& last = w.realRobot().loop().lastStep();
        auto panelShowsLastStep = [&] {
            for (int i = 0; i < kSensorCount; ++i) {
                if (w.robotPanel().irText(i) != QString::number(last.model.ir[i], 'f', 0))
                    return false;
            }
            return w.robotPanel().motorText() == QStringLiteral("Command: D,0,0 steps/s");
        };
        QTRY_VERIFY_WITH_TIMEOUT(panelShowsLastStep(), kTimeoutMs);
        for (int i = 0; i < kSensorCount; ++i)
            QCOMPARE(w.robotPanel().irText(i), QString::number(last.model.ir[i], 'f', 0));
        QVERIFY2(last.model.ir[5] > 500.0, qPrintable(w.robotPanel().irText(5)));
        QCOMPARE(last.model.ir[0], 0.0);
        QVERIFY(last.reading.raw.ir[2] > 500.0);
        QCOMPARE(w.robotPanel().motorText(), QStringLiteral("Command: D,0,0 steps/s"));

        w.findChild<QAction*>(QStringLiteral("simulatedModeAction"))->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(!w.isRealMode(), kTimeoutMs);
        QTRY_COMPARE_WITH_TIMEOUT(labelText(w, "robotLabel"), QStringLiteral("Simulated Khepera"),
                                  kTimeoutMs);
        QCOMPARE(w.arenaView().robotBody(), RobotKind::Khepera);
    }

private:
    QTemporaryDir settingsDir_;
};

QTEST_MAIN(TestEPuckWindow)
#include "tst_epuckwindow.moc"
