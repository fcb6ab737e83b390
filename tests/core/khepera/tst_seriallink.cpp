// The serial link and the control loop against the in-process virtual Khepera on a
// pseudo-terminal: a working robot, and each way a robot can fail (silent, garbage, wrong
// replies, vanishing), which must end in a typed error within bounded time and, while the line
// still works, a final D,0,0.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "khepera/ControlLoop.h"
#include "khepera/KheperaEmulator.h"
#include "khepera/SerialLink.h"
#include "khepera/SimulatedLink.h"
#include "network/NetworkJson.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {
Network figure2() {
    return readNetworkFile(QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json"));
}

/// An emulator and a link to it, with every command the emulator received.
struct Rig {
    explicit Rig(EmulatorFault fault = EmulatorFault::None, int faultAfter = 0,
                 int timeoutMs = 100) {
        EmulatorParams ep;
        ep.fault = fault;
        ep.faultAfter = faultAfter;
        emulator = std::make_unique<KheperaEmulator>(builtinWorld(QStringLiteral("arena")),
                                                     VirtualKheperaParams{}, ep);
        QString error;
        ok = emulator->start(&error);
        QObject::connect(emulator.get(), &KheperaEmulator::commandReceived,
                         [this](const QByteArray& line) { commands << line; });
        SerialLinkParams lp;
        lp.device = emulator->slavePath();
        lp.timeoutMs = timeoutMs;
        link = std::make_unique<SerialLink>(lp);
    }
    bool openLink() {
        QSignalSpy opened(link.get(), &RobotLink::opened);
        link->open();
        return opened.wait(3000);
    }
    std::unique_ptr<KheperaEmulator> emulator;
    std::unique_ptr<SerialLink> link;
    QList<QByteArray> commands;
    bool ok = false;
};

/// Runs a control loop on `link` until it finishes or `maxMs` passes; returns the failure.
struct LoopResult {
    bool finished = false;
    LinkError error = LinkError::None;
    QString message;
    qint64 elapsedMs = 0;
    std::int64_t steps = 0;
};
LoopResult runLoop(RobotLink* link, int maxMs, int stopAfterSteps = -1) {
    ControlLoop loop(link, figure2());
    LoopResult r;
    QObject::connect(&loop, &ControlLoop::failed, [&](LinkError e, const QString& m) {
        r.error = e;
        r.message = m;
    });
    QObject::connect(&loop, &ControlLoop::stepped, [&](const RobotStep& s) {
        if (stopAfterSteps > 0 && s.step + 1 >= stopAfterSteps)
            loop.stop();
    });
    QSignalSpy finished(&loop, &ControlLoop::finished);
    QElapsedTimer clock;
    clock.start();
    loop.start();
    r.finished = finished.count() > 0 || finished.wait(maxMs);
    r.elapsedMs = clock.elapsed();
    r.steps = loop.stepCount();
    return r;
}

/// Lets queued bytes reach the emulator.
void settle() {
    QTest::qWait(100);
}
}  // namespace

class TestSerialLink : public QObject {
    Q_OBJECT
private slots:
    void opensAndIdentifiesTheRobot() {
        Rig rig;
        QVERIFY(rig.ok);
        QSignalSpy opened(rig.link.get(), &RobotLink::opened);
        rig.link->open();
        QVERIFY(opened.wait(3000));
        QCOMPARE(opened.first().first().toString(), QStringLiteral("BIOS 5.02, protocol 5.01"));
        QVERIFY(rig.link->isOpen());
        QCOMPARE(rig.commands.first(), QByteArray("B"));
    }

    void controlLoopDrivesTheRobotAndStopsIt() {
        Rig rig;
        QVERIFY(rig.openLink());
        const Pose before = rig.emulator->robot().pose();
        const LoopResult r = runLoop(rig.link.get(), 10000, 40);
        QVERIFY(r.finished);
        QCOMPARE(static_cast<int>(r.error), static_cast<int>(LinkError::None));
        QCOMPARE(r.steps, std::int64_t{40});
        settle();
        const Pose after = rig.emulator->robot().pose();
        QVERIFY2(std::hypot(after.x - before.x, after.y - before.y) > 0.005,
                 "the robot did not move");
        QCOMPARE(rig.commands.last(), QByteArray("D,0,0"));
        QCOMPARE(rig.emulator->robot().speeds(), (std::array<int, 2>{0, 0}));
        QCOMPARE(rig.commands.count(QByteArray("N")), 40);
        QCOMPARE(rig.commands.count(QByteArray("H")), 40);
    }

    void odometryFollowsTheRobot() {
        Rig rig;
        QVERIFY(rig.openLink());
        ControlLoopParams params;
        params.start = rig.emulator->robot().pose();
        ControlLoop loop(rig.link.get(), figure2(), params);
        QSignalSpy finished(&loop, &ControlLoop::finished);
        connect(&loop, &ControlLoop::stepped, [&](const RobotStep& s) {
            if (s.step == 30)
                loop.stop();
        });
        loop.start();
        QVERIFY(finished.wait(10000));
        const Pose truth = rig.emulator->robot().pose();
        const Pose est = loop.odometry().pose();
        // Motor noise (+-10 %) and the 10 ms real-time steps separate the two a little.
        QVERIFY2(std::hypot(truth.x - est.x, truth.y - est.y) < 0.02,
                 qPrintable(QStringLiteral("odometry (%1, %2), true (%3, %4)")
                                .arg(est.x)
                                .arg(est.y)
                                .arg(truth.x)
                                .arg(truth.y)));
    }

    void silentRobotIsReportedNotWaitedFor() {
        Rig rig(EmulatorFault::Silent, 1);  // answers B, then nothing
        QVERIFY(rig.openLink());
        const LoopResult r = runLoop(rig.link.get(), 5000);
        QVERIFY(r.finished);
        QCOMPARE(static_cast<int>(r.error), static_cast<int>(LinkError::Timeout));
        QVERIFY2(r.message.contains(QStringLiteral("no reply to N")), qPrintable(r.message));
        QVERIFY(r.elapsedMs < 2000);  // 4 attempts of 0.1 s
        QCOMPARE(rig.commands.count(QByteArray("N")), 4);
        settle();
        QCOMPARE(rig.commands.last(), QByteArray("D,0,0"));
    }

    void garbageIsReported() {
        Rig rig(EmulatorFault::Garbage, 20);
        QVERIFY(rig.openLink());
        const LoopResult r = runLoop(rig.link.get(), 5000);
        QVERIFY(r.finished);
        QCOMPARE(static_cast<int>(r.error), static_cast<int>(LinkError::Garbage));
        QVERIFY2(r.message.contains(QStringLiteral("garbage")) &&
                     r.message.contains(QStringLiteral("baud")),
                 qPrintable(r.message));
        QVERIFY(r.steps >= 3);
        settle();
        QCOMPARE(rig.commands.last(), QByteArray("D,0,0"));
    }

    void wrongRepliesAreReported() {
        Rig rig(EmulatorFault::WrongLetter, 20);
        QVERIFY(rig.openLink());
        const LoopResult r = runLoop(rig.link.get(), 5000);
        QVERIFY(r.finished);
        QCOMPARE(static_cast<int>(r.error), static_cast<int>(LinkError::WrongReply));
        QVERIFY2(r.message.contains(QStringLiteral("wrong reply")), qPrintable(r.message));
    }

    void vanishedDeviceIsReported() {
        Rig rig;
        QVERIFY(rig.openLink());
        ControlLoop loop(rig.link.get(), figure2());
        LinkError error = LinkError::None;
        QString message;
        connect(&loop, &ControlLoop::failed, [&](LinkError e, const QString& m) {
            error = e;
            message = m;
        });
        connect(&loop, &ControlLoop::stepped, [&](const RobotStep& s) {
            if (s.step == 10)
                rig.emulator->stop();
        });
        QSignalSpy finished(&loop, &ControlLoop::finished);
        QSignalSpy closed(rig.link.get(), &RobotLink::closed);
        loop.start();
        QVERIFY(finished.wait(5000));
        QCOMPARE(static_cast<int>(error), static_cast<int>(LinkError::DeviceLost));
        QVERIFY2(message.contains(rig.link->params().device), qPrintable(message));
        QVERIFY(!rig.link->isOpen());
        QCOMPARE(closed.count(), 1);
    }

    void missingDeviceFailsToOpen() {
        SerialLinkParams p;
        p.device = QStringLiteral("/nonexistent/ttyKhepera");
        SerialLink link(p);
        QSignalSpy failed(&link, &RobotLink::failed);
        link.open();
        QVERIFY(failed.wait(2000));
        QCOMPARE(static_cast<int>(failed.first().at(0).value<LinkError>()),
                 static_cast<int>(LinkError::OpenFailed));
        QVERIFY(failed.first().at(1).toString().contains(p.device));
        p.device = QStringLiteral("/dev/null");
        p.baudRate = 12345;
        link.setParams(p);
        link.open();
        QVERIFY(failed.wait(2000));
        QVERIFY(failed.last().at(1).toString().contains(QStringLiteral("12345")));
    }

    void simulatedLinkRunsTheSameLoop() {
        KheperaParams robot;
        robot.motorNoise = false;
        robot.sensorNoise = false;
        SimulatedLink link(builtinWorld(QStringLiteral("arena")), robot);
        QSignalSpy opened(&link, &RobotLink::opened);
        link.open();
        QVERIFY(opened.wait(1000));
        ControlLoopParams params;
        params.calibration = RobotCalibration::identity();  // the simulator speaks model units
        params.start = link.robot().pose();
        ControlLoop loop(&link, figure2(), params);
        QSignalSpy finished(&loop, &ControlLoop::finished);
        connect(&loop, &ControlLoop::stepped, [&](const RobotStep& s) {
            if (s.step == 50)
                loop.stop();
        });
        loop.start();
        QVERIFY(finished.wait(10000));
        QCOMPARE(loop.stepCount(), std::int64_t{51});
        const Pose truth = link.robot().pose();
        const Pose est = loop.odometry().pose();
        QVERIFY(std::hypot(truth.x - params.start.x, truth.y - params.start.y) > 0.01);
        QVERIFY(std::hypot(truth.x - est.x, truth.y - est.y) < 0.01);
    }
};

QTEST_GUILESS_MAIN(TestSerialLink)
#include "tst_seriallink.moc"
