// End to end, as a user runs it: `arbib emulate` on a pseudo-terminal in a temporary directory,
// `arbib run --robot serial:PATH` against it, both as processes. A good run, SIGINT, and each
// fault (silent robot, garbage, wrong replies, the device vanishing) must end with a clear
// message and the right exit status in bounded time, with D,0,0 sent whenever the line works.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "sim/TraceIO.h"
#include "support/EmulatorProcess.h"

namespace {
const QString kArbib = QStringLiteral(ARBIB_CLI);
const QString kNetwork = QStringLiteral(ARBIB_SOURCE_DIR "/examples/networks/figure2.json");

/// `arbib emulate` (a virtual Khepera) on dir/khepera, logging to dir/emulator.log.
class Emulator : public arbib::testsupport::EmulatorProcess {
public:
    Emulator(const QTemporaryDir& dir, const QStringList& extra = {})
        : EmulatorProcess(kArbib, dir, QStringLiteral("khepera"),
                          QStringList{QStringLiteral("--quiet")} + extra) {}
};

struct Run {
    int exitCode = -1;
    bool finished = false;
    QString stdErr;
    QString stdOut;
    qint64 ms = 0;
};

Run runArbib(const QStringList& args, int maxMs,
             const std::function<void(QProcess&)>& during = {}) {
    QProcess p;
    p.start(kArbib, args);
    QElapsedTimer clock;
    clock.start();
    Run r;
    if (!p.waitForStarted(5000))
        return r;
    if (during)
        during(p);
    r.finished = p.waitForFinished(maxMs);
    if (!r.finished) {
        p.kill();
        p.waitForFinished(3000);
    }
    r.ms = clock.elapsed();
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.stdErr = QString::fromUtf8(p.readAllStandardError());
    r.stdOut = QString::fromUtf8(p.readAllStandardOutput());
    return r;
}

QStringList runArgs(const QString& device, const QString& seconds, const QStringList& extra = {}) {
    return QStringList{QStringLiteral("run"),
                       QStringLiteral("--robot"),
                       QStringLiteral("serial:") + device,
                       QStringLiteral("--network"),
                       kNetwork,
                       QStringLiteral("--seconds"),
                       seconds} +
           extra;
}
}  // namespace

class TestSerialCli : public QObject {
    Q_OBJECT
private slots:
    void runDrivesTheEmulatorAndStopsTheRobot() {
        QTemporaryDir dir;
        Emulator emu(dir, {QStringLiteral("--baud-delay"), QStringLiteral("38400")});
        QVERIFY(emu.ready());
        const QString trace = dir.filePath(QStringLiteral("trace.csv"));
        const Run r = runArbib(
            runArgs(emu.link(), QStringLiteral("3"), {QStringLiteral("--trace"), trace}), 15000);
        QVERIFY2(r.finished && r.exitCode == 0, qPrintable(r.stdErr));
        QVERIFY2(r.stdOut.contains(QStringLiteral("loop rate")), qPrintable(r.stdOut));
        const arbib::TraceData t = arbib::readTraceFile(trace);
        QVERIFY2(t.rows.size() >= 60,
                 qPrintable(QString::number(t.rows.size())));  // >= 20 Hz over 3 s
        QVERIFY(t.rows.back().timeS < 3.2);
        // Raw ambient-light readings arrive (a Khepera never reads 0 everywhere in the dark).
        bool sawSomething = false;
        for (const auto& row : t.rows) {
            for (double v : row.sensors.light) sawSomething |= v > 0;
        }
        QVERIFY(sawSomething);
        const QStringList cmds = emu.commands();
        QCOMPARE(cmds.first(), QStringLiteral("B"));
        QCOMPARE(cmds.last(), QStringLiteral("D,0,0"));
        // Emulator exits cleanly on SIGTERM and removes its link.
        ::kill(static_cast<pid_t>(emu.process().processId()), SIGTERM);
        QVERIFY(emu.process().waitForFinished(5000));
        QCOMPARE(emu.process().exitCode(), 0);
        QVERIFY(!QFileInfo::exists(emu.link()));
    }

    void sigintStopsTheRobotAndExits() {
        QTemporaryDir dir;
        Emulator emu(dir);
        QVERIFY(emu.ready());
        const Run r = runArbib(runArgs(emu.link(), QStringLiteral("60")), 10000, [](QProcess& p) {
            QTest::qWait(1500);
            ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        });
        QVERIFY2(r.finished, "arbib run did not exit after SIGINT");
        QCOMPARE(r.exitCode, 128 + SIGINT);
        QVERIFY(r.ms < 6000);
        QVERIFY2(r.stdErr.contains(QStringLiteral("D,0,0")), qPrintable(r.stdErr));
        QTest::qWait(100);
        QCOMPARE(emu.commands().last(), QStringLiteral("D,0,0"));
    }

    void workbenchStopsTheRobotOnSigterm() {
        // The workbench driving a robot is killed from its terminal: the robot must be left
        // standing, not driving on with its last D command.
        QTemporaryDir dir;
        Emulator emu(dir);
        QVERIFY(emu.ready());
        QProcess wb;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
        wb.setProcessEnvironment(env);
        wb.start(QStringLiteral(ARBIB_WORKBENCH),
                 {QStringLiteral("--robot"), QStringLiteral("serial:") + emu.link()});
        QVERIFY(wb.waitForStarted(5000));
        auto driving = [&emu] {
            for (const QString& c : emu.commands())
                if (c.startsWith(QStringLiteral("D,")) && c != QStringLiteral("D,0,0"))
                    return true;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(driving(), 15000);
        ::kill(static_cast<pid_t>(wb.processId()), SIGTERM);
        QVERIFY2(wb.waitForFinished(5000), "the workbench did not exit after SIGTERM");
        QCOMPARE(wb.exitStatus(), QProcess::NormalExit);
        QCOMPARE(wb.exitCode(), 128 + SIGTERM);
        QVERIFY2(QString::fromUtf8(wb.readAllStandardError()).contains(QStringLiteral("D,0,0")),
                 "no word of the robot being stopped");
        QTest::qWait(100);
        QCOMPARE(emu.commands().last(), QStringLiteral("D,0,0"));
    }

    void silentRobotFailsClearly() {
        QTemporaryDir dir;
        Emulator emu(dir, {QStringLiteral("--fault"), QStringLiteral("silent")});
        QVERIFY(emu.ready());
        const Run r = runArbib(runArgs(emu.link(), QStringLiteral("10")), 10000);
        QVERIFY2(r.finished, "arbib run hung on a silent robot");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stdErr.contains(QStringLiteral("no reply to B")), qPrintable(r.stdErr));
        QVERIFY(r.ms < 5000);  // 4 attempts of 0.5 s
    }

    void garbageFailsClearly() {
        QTemporaryDir dir;
        Emulator emu(dir, {QStringLiteral("--fault"), QStringLiteral("garbage"),
                           QStringLiteral("--fault-after"), QStringLiteral("30")});
        QVERIFY(emu.ready());
        const Run r = runArbib(runArgs(emu.link(), QStringLiteral("10")), 10000);
        QVERIFY2(r.finished, "arbib run hung on garbage");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stdErr.contains(QStringLiteral("garbage from")), qPrintable(r.stdErr));
        QTest::qWait(100);
        QCOMPARE(emu.commands().last(), QStringLiteral("D,0,0"));
    }

    void wrongReplyLetterFailsClearly() {
        QTemporaryDir dir;
        Emulator emu(dir, {QStringLiteral("--fault"), QStringLiteral("wrong-letter"),
                           QStringLiteral("--fault-after"), QStringLiteral("30")});
        QVERIFY(emu.ready());
        const Run r = runArbib(runArgs(emu.link(), QStringLiteral("10")), 10000);
        QVERIFY2(r.finished, "arbib run hung on wrong replies");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stdErr.contains(QStringLiteral("wrong reply from")), qPrintable(r.stdErr));
        QTest::qWait(100);
        QCOMPARE(emu.commands().last(), QStringLiteral("D,0,0"));
    }

    void vanishingDeviceFailsClearly() {
        QTemporaryDir dir;
        Emulator emu(dir);
        QVERIFY(emu.ready());
        const QString trace = dir.filePath(QStringLiteral("trace.csv"));
        const Run r =
            runArbib(runArgs(emu.link(), QStringLiteral("30"), {QStringLiteral("--trace"), trace}),
                     10000, [&emu](QProcess&) {
                         QTest::qWait(1500);
                         emu.process().kill();  // SIGKILL: no goodbye, the pty just goes
                     });
        QVERIFY2(r.finished, "arbib run hung when the device vanished");
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.stdErr.contains(QStringLiteral("went away")), qPrintable(r.stdErr));
        QVERIFY(r.ms < 6000);
        // The steps before the loss are kept.
        QVERIFY(arbib::readTraceFile(trace).rows.size() > 10);
    }

    void badRobotOptionsAreInputErrors() {
        const Run a = runArbib({QStringLiteral("run"), QStringLiteral("--robot"),
                                QStringLiteral("usb"), QStringLiteral("--network"), kNetwork},
                               5000);
        QCOMPARE(a.exitCode, 2);
        const Run b = runArbib(runArgs(QStringLiteral("/dev/null"), QStringLiteral("1"),
                                       {QStringLiteral("--baud"), QStringLiteral("12345")}),
                               5000);
        QCOMPARE(b.exitCode, 2);
        QVERIFY(b.stdErr.contains(QStringLiteral("--baud")));
        const Run c =
            runArbib(runArgs(QStringLiteral("/nonexistent/tty"), QStringLiteral("1")), 5000);
        QCOMPARE(c.exitCode, 1);
        QVERIFY2(c.stdErr.contains(QStringLiteral("cannot open /nonexistent/tty")),
                 qPrintable(c.stdErr));
    }

    void badWorkbenchRobotOptionsAreInputErrors() {
        // The workbench parses --robot as `arbib run` does (a bare device is a Khepera there):
        // exit 2 and the problem on stderr, before any window.
        const struct {
            QStringList args;
            const char* says;
        } cases[] = {
            {{QStringLiteral("--robot"), QStringLiteral("serial:")}, "serial:/dev/ttyUSB0"},
            {{QStringLiteral("--robot"), QStringLiteral("usb:/dev/x")}, "expected sim"},
            {{QStringLiteral("--robot"), QStringLiteral("epuck-serial:/tmp/x"),
              QStringLiteral("--baud"), QStringLiteral("38400")},
             "for the e-puck"},
            {{QStringLiteral("--robot"), QStringLiteral("/tmp/x"), QStringLiteral("--baud"),
              QStringLiteral("fast")},
             "expected a number"},
        };
        for (const auto& c : cases) {
            QProcess wb;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
            wb.setProcessEnvironment(env);
            wb.start(QStringLiteral(ARBIB_WORKBENCH), c.args);
            QVERIFY(wb.waitForFinished(10000));
            const QString err = QString::fromUtf8(wb.readAllStandardError());
            QCOMPARE(wb.exitCode(), 2);
            QVERIFY2(err.contains(QLatin1String(c.says)), qPrintable(err));
        }
    }
};

QTEST_GUILESS_MAIN(TestSerialCli)
#include "tst_serialcli.moc"
