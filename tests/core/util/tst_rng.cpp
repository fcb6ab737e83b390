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
    // Golden values, printed from this generator as it produced the golden traces of
    // tst_fastpath. A change of engine, seeding, derivation or distribution silently changes
    // every result (those traces and every evolution), so it must fail here, where it happens.
    void knownFirstValues_data() {
        QTest::addColumn<quint64>("seed");
        QTest::addColumn<QList<quint64>>("outputs");
        QTest::newRow("seed 0") << quint64(0)
                                << QList<quint64>{0x99EC5F36CB75F2B4ull, 0xBF6E1F784956452Aull};
        QTest::newRow("seed 1") << quint64(1)
                                << QList<quint64>{0xB3F2AF6D0FC710C5ull, 0x853B559647364CEAull,
                                                  0x92F89756082A4514ull, 0x642E1C7BC266A3A7ull};
    }
    void knownFirstValues() {
        QFETCH(quint64, seed);
        QFETCH(QList<quint64>, outputs);
        Rng r(seed);
        for (const quint64 expected : outputs) QCOMPARE(quint64(r.next()), expected);
        std::uint64_t s = 0;
        QCOMPARE(Rng::splitMix64(s), 0xE220A8397B1DCDAFull);
    }
    void knownDerivedSeeds_data() {
        QTest::addColumn<quint64>("seed");
        QTest::addColumn<quint64>("a");
        QTest::addColumn<quint64>("b");
        QTest::addColumn<quint64>("c");
        QTest::addColumn<quint64>("derived");
        // (master seed 1, run 0) is the default job's first run seed.
        QTest::newRow("run 0 of seed 1") << quint64(1) << quint64(0) << quint64(0) << quint64(0)
                                         << quint64(0xE28195DDD9EE4956ull);
        QTest::newRow("run 1 of seed 1") << quint64(1) << quint64(1) << quint64(0) << quint64(0)
                                         << quint64(0xC965D6348C188782ull);
        QTest::newRow("(5, 1, 2, 3)") << quint64(5) << quint64(1) << quint64(2) << quint64(3)
                                      << quint64(0xD0C6E3ACF6CD753Cull);
    }
    void knownDerivedSeeds() {
        QFETCH(quint64, seed);
        QFETCH(quint64, a);
        QFETCH(quint64, b);
        QFETCH(quint64, c);
        QFETCH(quint64, derived);
        QCOMPARE(quint64(Rng::derive(seed, a, b, c)), derived);
    }
    void knownDistributionValues() {
        // Exact doubles (QCOMPARE of doubles would be fuzzy): 17 digits read back exactly.
        const auto exact = [](double x) { return QString::number(x, 'g', 17); };
        Rng r(1);
        QCOMPARE(exact(r.uniform01()), QStringLiteral("0.70292183315885048"));
        QCOMPARE(r.uniformInt(0, 99), 22);
        QCOMPARE(exact(r.normal(0.0, 1.0)), QStringLiteral("1.302090250702661"));
        QCOMPARE(Rng(Rng::derive(1, 0)).next(), 0x63F29FB80C6411E4ull);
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
