// The --robot values every program that drives a real robot accepts (khepera/RobotLinkSpec.h):
// what each names, the errors for the rest, and the baud rates each robot takes.
#include <QTest>

#include "khepera/RobotLinkSpec.h"
#include "util/InputError.h"

using namespace arbib;

namespace {
/// The message of the InputError that `f` throws, or an empty string when it throws none.
template <typename F>
QString errorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.message();
    }
    return {};
}
}  // namespace

class TestRobotLinkSpec : public QObject {
    Q_OBJECT
private slots:
    void namedRobots_data() {
        QTest::addColumn<QString>("value");
        QTest::addColumn<bool>("bare");
        QTest::addColumn<bool>("serial");
        QTest::addColumn<int>("robot");
        QTest::addColumn<QString>("device");
        const int k = static_cast<int>(RobotKind::Khepera);
        const int e = static_cast<int>(RobotKind::EPuck);
        QTest::newRow("sim") << "sim" << false << false << k << QString();
        QTest::newRow("khepera") << "serial:/dev/ttyUSB0" << false << true << k << "/dev/ttyUSB0";
        QTest::newRow("e-puck") << "epuck-serial:/dev/rfcomm0" << false << true << e
                                << "/dev/rfcomm0";
        QTest::newRow("pty path with a colon")
            << "serial:/tmp/a:b" << false << true << k << "/tmp/a:b";
        QTest::newRow("bare device, workbench") << "/tmp/khepera" << true << true << k
                                                << "/tmp/khepera";
        QTest::newRow("sim, workbench") << "sim" << true << false << k << QString();
    }
    void namedRobots() {
        QFETCH(QString, value);
        QFETCH(bool, bare);
        QFETCH(bool, serial);
        QFETCH(int, robot);
        QFETCH(QString, device);
        const RobotLinkSpec spec = parseRobotLinkSpec(value, bare);
        QCOMPARE(spec.serial, serial);
        QCOMPARE(static_cast<int>(spec.robot), robot);
        QCOMPARE(spec.device, device);
    }

    void badValuesNameWhatWasExpected_data() {
        QTest::addColumn<QString>("value");
        QTest::addColumn<bool>("bare");
        QTest::addColumn<QString>("says");
        QTest::newRow("no device") << "serial:" << false << "serial:/dev/ttyUSB0";
        QTest::newRow("no e-puck device") << "epuck-serial:" << true << "epuck-serial:/dev/rfcomm0";
        QTest::newRow("unknown prefix") << "usb:/dev/x" << true << "got 'usb:/dev/x'";
        QTest::newRow("bare device, CLI") << "/dev/ttyUSB0" << false << "expected sim";
        QTest::newRow("empty") << "" << true << "expected sim";
    }
    void badValuesNameWhatWasExpected() {
        QFETCH(QString, value);
        QFETCH(bool, bare);
        QFETCH(QString, says);
        const QString error = errorOf([&] { parseRobotLinkSpec(value, bare); });
        QVERIFY2(error.startsWith(QStringLiteral("--robot: ")), qPrintable(error));
        QVERIFY2(error.contains(says), qPrintable(error));
    }

    void baudRatesPerRobot() {
        QVERIFY(errorOf([] { checkBaudRate(38400, RobotKind::Khepera); }).isEmpty());
        QVERIFY(errorOf([] { checkBaudRate(115200, RobotKind::EPuck); }).isEmpty());
        const QString khepera = errorOf([] { checkBaudRate(12345, RobotKind::Khepera); });
        QVERIFY2(khepera.startsWith(QStringLiteral("--baud: ")), qPrintable(khepera));
        QVERIFY2(khepera.contains(QStringLiteral("9600")) && khepera.contains(QStringLiteral("12345")),
                 qPrintable(khepera));
        const QString epuck = errorOf([] { checkBaudRate(38400, RobotKind::EPuck); });
        QVERIFY2(epuck.contains(QStringLiteral("e-puck")) && epuck.contains(QStringLiteral("115200")),
                 qPrintable(epuck));
    }
};

QTEST_GUILESS_MAIN(TestRobotLinkSpec)
#include "tst_robotlinkspec.moc"
