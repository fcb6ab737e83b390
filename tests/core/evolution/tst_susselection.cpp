// Stochastic universal sampling (Baker 1987) as used for selection in French & Damper 2001.
#include <QTest>
#include <algorithm>

#include "evolution/SusSelection.h"
#include "util/Rng.h"

using namespace arbib;

class TestSusSelection : public QObject {
    Q_OBJECT
private slots:
    void copyCountsAreExact_data();
    void copyCountsAreExact();
    void copyCountsForRandomOffsets();
    void zeroTotalFallsBackToUniform();
    void zeroFitnessIsNeverSelected();
    void shiftedFitnessAddsAbsoluteMinimum_data();
    void shiftedFitnessAddsAbsoluteMinimum();
    void selectShufflesThePool();
};

namespace {
std::vector<int> counts(const std::vector<int>& chosen, int n) {
    std::vector<int> c(static_cast<std::size_t>(n), 0);
    for (int j : chosen) ++c[static_cast<std::size_t>(j)];
    return c;
}
}  // namespace

void TestSusSelection::copyCountsAreExact_data() {
    QTest::addColumn<double>("offset");
    QTest::addColumn<QList<double>>("fitness");
    // Shares 0.7/0.2/0.1 as exact integers: 7/2/1 copies for every offset, edges included.
    // As decimals, 0.7 / (0.7 + 0.2 + 0.1) is a hair above 0.7 in binary, so only an offset
    // of exactly 0 may legitimately give an 8th copy; every other offset gives 7/2/1.
    const QList<double> exact{7.0, 2.0, 1.0}, decimal{0.7, 0.2, 0.1};
    for (double o : {0.0, 1e-12, 0.25, 0.5, 0.75, 0.999999, std::nextafter(1.0, 0.0)}) {
        QTest::newRow(qPrintable(QStringLiteral("7/2/1 at %1").arg(o, 0, 'g', 17))) << o << exact;
        if (o > 0.0) {
            QTest::newRow(qPrintable(QStringLiteral(".7/.2/.1 at %1").arg(o, 0, 'g', 17)))
                << o << decimal;
        }
    }
}

void TestSusSelection::copyCountsAreExact() {
    QFETCH(double, offset);
    QFETCH(QList<double>, fitness);
    const std::vector<double> f(fitness.begin(), fitness.end());
    QCOMPARE(counts(SusSelection::sample(f, 10, offset), 3), (std::vector<int>{7, 2, 1}));
}

void TestSusSelection::copyCountsForRandomOffsets() {
    Rng rng(42);
    for (int trial = 0; trial < 10000; ++trial) {
        const auto chosen = SusSelection::select({0.7, 0.2, 0.1}, 10, rng);
        QCOMPARE(chosen.size(), std::size_t(10));
        QCOMPARE(counts(chosen, 3), (std::vector<int>{7, 2, 1}));
    }
    // Unnormalised shares and a larger population: each count is floor or ceil of its share.
    const std::vector<double> f{3.0, 0.5, 1.5, 0.0, 5.0};
    for (int trial = 0; trial < 1000; ++trial) {
        const auto c = counts(SusSelection::select(f, 20, rng), 5);
        for (std::size_t j = 0; j < f.size(); ++j) {
            const double expected = 20.0 * f[j] / 10.0;
            QVERIFY(c[j] >= std::floor(expected) && c[j] <= std::ceil(expected));
        }
    }
}

void TestSusSelection::zeroTotalFallsBackToUniform() {
    const auto c = counts(SusSelection::sample({0.0, 0.0, 0.0, 0.0}, 8, 0.3), 4);
    QCOMPARE(c, (std::vector<int>{2, 2, 2, 2}));
}

void TestSusSelection::zeroFitnessIsNeverSelected() {
    Rng rng(7);
    for (int trial = 0; trial < 1000; ++trial) {
        const auto c = counts(SusSelection::select({0.0, 1.0, 0.0, 1.0, 0.0}, 6, rng), 5);
        QCOMPARE(c, (std::vector<int>{0, 3, 0, 3, 0}));
    }
}

void TestSusSelection::shiftedFitnessAddsAbsoluteMinimum_data() {
    QTest::addColumn<QList<double>>("a");
    QTest::addColumn<QList<double>>("f");
    QTest::newRow("negative minimum")
        << QList<double>{-2.0, 1.0, 3.0} << QList<double>{0.0, 3.0, 5.0};
    // The paper's formula adds |min a| also when the minimum is positive.
    QTest::newRow("positive minimum") << QList<double>{1.0, 2.0} << QList<double>{2.0, 3.0};
}

void TestSusSelection::shiftedFitnessAddsAbsoluteMinimum() {
    QFETCH(QList<double>, a);
    QFETCH(QList<double>, f);
    const auto shifted = SusSelection::shiftedFitness(std::vector<double>(a.begin(), a.end()));
    QCOMPARE(QList<double>(shifted.begin(), shifted.end()), f);
}

void TestSusSelection::selectShufflesThePool() {
    Rng rng(3);
    const std::vector<double> f{1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    const auto pool = SusSelection::select(f, 10, rng);
    auto sorted = pool;
    std::sort(sorted.begin(), sorted.end());
    QCOMPARE(sorted, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
    QVERIFY(pool != sorted);
}

QTEST_GUILESS_MAIN(TestSusSelection)
#include "tst_susselection.moc"
