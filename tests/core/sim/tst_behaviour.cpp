// The behaviour classifier makes the call a person makes when looking at a path.
#include <QtTest>
#include <cmath>

#include "sim/Behaviour.h"

using namespace arbib;

namespace {
World square() {
    World w;
    w.width = 1.0;
    w.height = 1.0;
    w.solidBorder = true;
    return w;
}

std::vector<StepRecord> path(int n, const std::function<Pose(double)>& at) {
    std::vector<StepRecord> rows;
    for (int i = 0; i < n; ++i) {
        StepRecord r;
        r.step = i;
        r.timeS = 0.03 * i;
        r.pose = at(r.timeS);
        rows.push_back(r);
    }
    return rows;
}
}  // namespace

class TestBehaviour : public QObject {
    Q_OBJECT
private slots:
    void stationary() {
        const auto rows = path(1000, [](double) { return Pose{0.5, 0.5, 0.0}; });
        QCOMPARE(toString(classifyBehaviour(rows, square()).behaviour),
                 toString(Behaviour::Stationary));
    }
    void circlingInTheMiddle() {
        // 8 cm radius circle, one turn every 6 s, for 60 s.
        const auto rows = path(2000, [](double t) {
            const double a = 2 * M_PI * t / 6.0;
            return Pose{0.5 + 0.08 * std::cos(a), 0.5 + 0.08 * std::sin(a), a + M_PI / 2};
        });
        const auto r = classifyBehaviour(rows, square());
        QCOMPARE(toString(r.behaviour), toString(Behaviour::Circling));
        QVERIFY(r.measures.totalTurnRad > 8 * M_PI);
    }
    void circlingBesideAWallIsCircling() {
        // A loop of 10 cm radius in the lower right corner, grazing both walls (what four of
        // the evolved "followers" did): near a wall half the time and metres "along" it, but
        // it never goes anywhere.
        const auto rows = path(10000, [](double t) {
            const double a = 2 * M_PI * t / 6.0;
            return Pose{0.87 + 0.1 * std::cos(a), 0.13 + 0.1 * std::sin(a), a + M_PI / 2};
        });
        const auto r = classifyBehaviour(rows, square());
        QVERIFY2(r.measures.nearWallFraction >= 0.45,
                 qPrintable(QString::number(r.measures.nearWallFraction)));
        QVERIFY(r.measures.alongWallM >= 1.0);
        QCOMPARE(toString(r.behaviour), toString(Behaviour::Circling));
    }
    void wallFollowingAlongTheBorder() {
        // Round the square 4 cm from the border (body gap 12.5 mm) at 5 cm/s.
        const double inset = 0.04, side = 1.0 - 2 * inset, perimeter = 4 * side;
        const auto rows = path(5000, [&](double t) {
            double s = std::fmod(0.05 * t, perimeter);
            if (s < side)
                return Pose{inset + s, inset, 0.0};
            s -= side;
            if (s < side)
                return Pose{1 - inset, inset + s, M_PI / 2};
            s -= side;
            if (s < side)
                return Pose{1 - inset - s, 1 - inset, M_PI};
            s -= side;
            return Pose{inset, 1 - inset - s, -M_PI / 2};
        });
        const auto r = classifyBehaviour(rows, square());
        QCOMPARE(toString(r.behaviour), toString(Behaviour::WallFollowing));
        QVERIFY(r.measures.nearWallFraction > 0.99);
    }
    void crossingTheMiddleIsNotWallFollowing() {
        // Back and forth along the diagonal.
        const auto rows = path(5000, [](double t) {
            const double s = std::fmod(0.05 * t, 1.6);
            const double u = s < 0.8 ? s : 1.6 - s;
            return Pose{0.1 + u, 0.1 + u, M_PI / 4};
        });
        const auto r = classifyBehaviour(rows, square());
        QVERIFY(r.behaviour != Behaviour::WallFollowing);
        QCOMPARE(toString(r.behaviour), toString(Behaviour::Other));
    }
    void phototaxisEndsAtTheLamp() {
        World w = square();
        WorldObject lamp;
        lamp.kind = ObjectKind::Lamp;
        lamp.x = 0.3;
        lamp.y = 0.7;
        lamp.length = lamp.width = 0.034;
        w.objects.push_back(lamp);
        const auto rows = path(2000, [](double t) {
            const double u = std::min(1.0, t / 30.0);  // reaches 6 cm from the lamp after 30 s
            return Pose{0.8 - u * 0.46, 0.2 + u * 0.46, 2.35};
        });
        const auto r = classifyBehaviour(rows, w);
        QCOMPARE(toString(r.behaviour), toString(Behaviour::Phototaxis));
        // The same path with the lamp switched off is not phototaxis.
        w.objects[0].lampOn = false;
        QVERIFY(classifyBehaviour(rows, w).behaviour != Behaviour::Phototaxis);
    }
    void distanceToObstacles() {
        World w = square();
        WorldObject brick;
        brick.kind = ObjectKind::Brick;
        brick.x = 0.5;
        brick.y = 0.5;
        brick.length = 0.05;
        brick.width = 0.02;
        brick.angle = M_PI / 2;  // long axis along y
        w.objects.push_back(brick);
        QCOMPARE(arbib::distanceToObstacles(w, 0.6, 0.5), 0.09);
        QVERIFY(std::abs(arbib::distanceToObstacles(w, 0.5, 0.6) - 0.075) < 1e-12);
        QVERIFY(arbib::distanceToObstacles(w, 0.5, 0.5) < 0);
        QVERIFY(std::abs(arbib::distanceToObstacles(w, 0.02, 0.3) - 0.02) < 1e-12);
        // A marker (non-solid) is no obstacle: the same distances with one over the brick.
        WorldObject marker = brick;
        marker.length = 0.3;
        marker.solid = false;
        w.objects.push_back(marker);
        QCOMPARE(arbib::distanceToObstacles(w, 0.6, 0.5), 0.09);
        QVERIFY(std::abs(arbib::distanceToObstacles(w, 0.5, 0.6) - 0.075) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestBehaviour)
#include "tst_behaviour.moc"
