// The first workbench window runs a network in a built-in world: stepping advances the step
// counter the user sees, the timer drives the run, Reset returns to step 0, and a new world
// resets the run.
#include <QComboBox>
#include <QImage>
#include <QLabel>
#include <QRegularExpression>
#include <QSet>
#include <QTest>

#include "arena/ArenaView.h"
#include "mainwindow/MainWindow.h"
#include "robot/RobotPanel.h"
#include "sim/SimulationRunner.h"
#include "world/BuiltinWorlds.h"

using namespace arbib;

namespace {

/// A small obstacle avoider: IR sensors in inverse mode (firing when nothing is near) drive
/// both wheels forward; near-obstacle sensors on one side reverse the other wheel.
Network avoider() {
    Network net;
    auto sensor = [&](int position, SensorMode mode) {
        Neuron n;
        n.kind = NeuronKind::Sensory;
        n.sensor = SensorType::Ir;
        n.sensorPosition = position;
        n.mode = mode;
        return net.addNeuron(n);
    };
    auto motor = [&](MotorRole role) {
        Neuron n;
        n.kind = NeuronKind::Motor;
        n.motor = role;
        return net.addNeuron(n);
    };
    auto connect = [&](int pre, int post, double weightMv) {
        Synapse s;
        s.pre = pre;
        s.post = post;
        s.weightMv = weightMv;
        net.addSynapse(s);
    };
    const int clearLeft = sensor(2, SensorMode::Inverse);
    const int clearRight = sensor(3, SensorMode::Inverse);
    const int nearLeft = sensor(1, SensorMode::Direct);
    const int nearRight = sensor(4, SensorMode::Direct);
    connect(clearLeft, motor(MotorRole::LeftForward), 20.0);
    connect(clearRight, motor(MotorRole::RightForward), 20.0);
    connect(nearLeft, motor(MotorRole::RightReverse), 30.0);
    connect(nearRight, motor(MotorRole::LeftReverse), 30.0);
    return net;
}

/// The step number the status bar shows, -1 if there is none.
int shownStep(const MainWindow& w) {
    const auto* label = w.findChild<QLabel*>(QStringLiteral("stepLabel"));
    if (!label)
        return -1;
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("(\\d+)")).match(label->text());
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

}  // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void startsAtStepZero();
    void stepsAdvanceTheCounterAndMoveTheRobot();
    void timerRunsAndResetReturnsToZero();
    void choosingAWorldResets();
    void grabIsNotBlank();
};

void TestMainWindow::startsAtStepZero() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), avoider());
    QCOMPARE(shownStep(w), 0);
    QVERIFY(!w.runner().isRunning());
    QCOMPARE(w.findChild<QComboBox*>(QStringLiteral("worldBox"))->currentText(),
             QStringLiteral("arena"));
}

void TestMainWindow::stepsAdvanceTheCounterAndMoveTheRobot() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), avoider());
    const Pose start = w.runner().simulation().robot().pose();
    for (int i = 0; i < 40; ++i) w.stepOnce();
    QCOMPARE(shownStep(w), 40);
    QCOMPARE(w.runner().simulation().stepCount(), 40);
    // What the view and the panel show is the robot's current state.
    const Pose now = w.runner().simulation().robot().pose();
    QVERIFY2(std::hypot(now.x - start.x, now.y - start.y) > 0.01, "the network did not drive");
    QCOMPARE(w.arenaView().snapshot().step, 40);
    QCOMPARE(w.arenaView().snapshot().pose.x, now.x);
    QVERIFY(w.arenaView().snapshot().trail.size() > 2);
    QCOMPARE(w.robotPanel().irText(0),
             QString::number(w.runner().simulation().lastRecord().sensors.ir[0], 'f', 0));
}

void TestMainWindow::timerRunsAndResetReturnsToZero() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), avoider());
    w.runner().setSpeed(SimulationRunner::kAsFastAsPossible);
    w.setRunning(true);
    QVERIFY(w.runner().isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(shownStep(w) > 200, 10000);
    w.setRunning(false);
    QVERIFY(!w.runner().isRunning());
    QCOMPARE(shownStep(w), static_cast<int>(w.runner().simulation().stepCount()));

    w.reset();
    QCOMPARE(shownStep(w), 0);
    QCOMPARE(w.runner().simulation().stepCount(), 0);
    QCOMPARE(w.arenaView().snapshot().trail.size(), 1);
    const Pose start = builtinWorld(QStringLiteral("arena")).robotStart;
    QCOMPARE(w.arenaView().snapshot().pose.x, start.x);
    QCOMPARE(w.arenaView().snapshot().pose.y, start.y);
}

void TestMainWindow::choosingAWorldResets() {
    MainWindow w(builtinWorld(QStringLiteral("arena")), avoider());
    for (int i = 0; i < 10; ++i) w.stepOnce();
    QVERIFY(w.openWorld(QStringLiteral("lamps")));
    QCOMPARE(shownStep(w), 0);
    QCOMPARE(w.runner().simulation().world().name, builtinWorld(QStringLiteral("lamps")).name);
    QCOMPARE(w.findChild<QComboBox*>(QStringLiteral("worldBox"))->currentText(),
             QStringLiteral("lamps"));
}

void TestMainWindow::grabIsNotBlank() {
    MainWindow w(builtinWorld(QStringLiteral("lamps")), avoider());
    w.resize(1400, 900);  // the default size: four docks around the arena
    w.show();
    for (int i = 0; i < 5; ++i) w.stepOnce();
    const QImage image = w.grab().toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3) colours.insert(image.pixel(x, y));
    QVERIFY2(colours.size() > 20, "the window looks blank");
    // The arena view has a real share of the window.
    QVERIFY(w.arenaView().width() > 400 && w.arenaView().height() > 400);
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
