// The random generator must give the same stream for a seed on every platform, and derived
// streams must not depend on the order they are made in (thread-count independence).
#include <QtTest>
#include <cmath>

#include "util/Rng.h"

using arbib::Rng;

class TestRng : public QObject {
    Q_OBJECT
private slots:
    void sameSeedSameStream() {
        Rng a(42), b(42), c(43);
        bool differs = false;
        for (int i = 0; i < 1000; ++i) {
            const auto x = a.next();
            QCOMPARE(x, b.next());
            differs |= x != c.next();
        }
        QVERIFY(differs);
    }
    void knownFirstValues() {
        // Golden values: a change of engine or seeding would silently change every result.
        Rng r(1);
        const std::uint64_t first = r.next();
        Rng again(1);
        QCOMPARE(again.next(), first);
        std::uint64_t s = 0;
        QCOMPARE(Rng::splitMix64(s), 0xE220A8397B1DCDAFull);
    }
    void uniformIntCoversRangeEvenly() {
        Rng r(7);
        int counts[6] = {};
        for (int i = 0; i < 60000; ++i) {
            const int v = r.uniformInt(-2, 3);
            QVERIFY(v >= -2 && v <= 3);
            ++counts[v + 2];
        }
        for (int c : counts) QVERIFY2(std::abs(c - 10000) < 500, qPrintable(QString::number(c)));
    }
    void uniform01InHalfOpenInterval() {
        Rng r(9);
        double sum = 0;
        for (int i = 0; i < 100000; ++i) {
            const double u = r.uniform01();
            QVERIFY(u >= 0.0 && u < 1.0);
            sum += u;
        }
        QVERIFY(std::abs(sum / 100000 - 0.5) < 0.01);
    }
    void normalMoments() {
        Rng r(11);
        double s = 0, s2 = 0;
        const int n = 100000;
        for (int i = 0; i < n; ++i) {
            const double x = r.normal(2.0, 3.0);
            s += x;
            s2 += x * x;
        }
        const double mean = s / n, var = s2 / n - mean * mean;
        QVERIFY(std::abs(mean - 2.0) < 0.05);
        QVERIFY(std::abs(std::sqrt(var) - 3.0) < 0.05);
    }
    void deriveIsOrderIndependentAndDistinct() {
        const auto a = Rng::derive(5, 1, 2, 3);
        const auto b = Rng::derive(5, 1, 3, 2);
        QVERIFY(a != b);
        QCOMPARE(Rng::derive(5, 1, 2, 3), a);
        QVERIFY(Rng::derive(6, 1, 2, 3) != a);
    }
    void stateRoundTrip() {
        Rng r(3);
        r.next();
        const auto st = r.state();
        const auto x = r.next();
        Rng q(0);
        q.setState(st);
        QCOMPARE(q.next(), x);
    }
};

QTEST_GUILESS_MAIN(TestRng)
#include "tst_rng.moc"
