// The evolution configuration file: defaults, round trip, strict errors and the stable hash.
#include <QTest>

#include "evolution/EvolutionConfig.h"
#include "util/InputError.h"

using namespace arbib;

class TestEvolutionConfig : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreThePapers();
    void roundTripIsExact();
    void missingKeysTakeDefaults();
    void badInputNamesTheKey_data();
    void badInputNamesTheKey();
    void hashIsStableAndSensitive();
};

void TestEvolutionConfig::defaultsAreThePapers() {
    const EvolutionConfig c;
    QCOMPARE(c.populationSize, 100);
    QCOMPARE(c.generations, 100);
    QCOMPARE(c.runs, 10);
    QCOMPARE(c.weightPerturbationProbability, 0.0);  // perturbation off by default
    // IR: the side sensors 0 and 5 rewarded, all others penalised (docs/evolution.md).
    for (int i = 0; i < 8; ++i) {
        const double k = c.evaluation.k[static_cast<std::size_t>(i)];
        QVERIFY((i == 0 || i == 5) ? k > 0.0 : k < 0.0);
    }
    for (int i = 8; i < 16; ++i) QCOMPARE(c.evaluation.k[static_cast<std::size_t>(i)], 0.0);
    QVERIFY(c.evaluation.k[16] > 0.0 && c.evaluation.k[18] > 0.0);
    QVERIFY(c.evaluation.k[17] <= 0.0 && c.evaluation.k[19] <= 0.0);
}

void TestEvolutionConfig::roundTripIsExact() {
    EvolutionConfig c;
    c.seed = 9007199254740991ull;
    c.populationSize = 37;
    c.world = QStringLiteral("lamps");
    c.operators.weights[3] = 0.125;
    c.evaluation.k[9] = -0.1 / 3.0;
    c.evaluation.startPoses = StartPoses::Random;
    c.evaluation.motorNoise = false;
    const QByteArray bytes = evolutionConfigBytes(c);
    const EvolutionConfig back = parseEvolutionConfig(bytes, QStringLiteral("mem"));
    QVERIFY(back == c);
    QCOMPARE(evolutionConfigBytes(back), bytes);
}

void TestEvolutionConfig::missingKeysTakeDefaults() {
    const EvolutionConfig c = parseEvolutionConfig(
        R"({"format": "arbib-evolution-config", "version": 1, "population": 20})",
        QStringLiteral("m"));
    EvolutionConfig expected;
    expected.populationSize = 20;
    QVERIFY(c == expected);
}

void TestEvolutionConfig::badInputNamesTheKey_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");
    const QByteArray head = R"({"format": "arbib-evolution-config", "version": 1, )";
    QTest::newRow("unknown key") << head + R"("populaton": 5})" << QStringLiteral("populaton");
    QTest::newRow("out of range") << head + R"("population": 1})" << QStringLiteral("population");
    QTest::newRow("probability") << head + R"("crossover_probability": 1.5})"
                                 << QStringLiteral("crossover_probability");
    QTest::newRow("nested unknown")
        << head + R"("operators": {"max_neurone": 5}})" << QStringLiteral("operators.max_neurone");
    QTest::newRow("operator name") << head + R"("operators": {"weights": {"add_sensor": 1}}})"
                                   << QStringLiteral("operators.weights.add_sensor");
    QTest::newRow("coefficients") << head + R"("evaluation": {"coefficients": [1, 2]}})"
                                  << QStringLiteral("evaluation.coefficients");
    QTest::newRow("start poses") << head + R"("evaluation": {"start_poses": "anywhere"}})"
                                 << QStringLiteral("evaluation.start_poses");
    QTest::newRow("elites") << head + R"("population": 4, "elite_count": 4})"
                            << QStringLiteral("elite_count");
    QTest::newRow("fractional seed") << head + R"("seed": 1.5})" << QStringLiteral("seed");
    QTest::newRow("wrong format") << QByteArray(R"({"format": "arbib-network", "version": 1})")
                                  << QStringLiteral("format");
}

void TestEvolutionConfig::badInputNamesTheKey() {
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    try {
        parseEvolutionConfig(json, QStringLiteral("cfg.json"));
        QFAIL("no error");
    } catch (const InputError& e) {
        QVERIFY2(e.message().startsWith(QStringLiteral("cfg.json: ")), qPrintable(e.message()));
        QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
    }
}

void TestEvolutionConfig::hashIsStableAndSensitive() {
    const EvolutionConfig a;
    EvolutionConfig b;
    QCOMPARE(configHash(a), configHash(b));
    QCOMPARE(configHashString(a).size(), 16);
    b.evaluation.k[19] = -0.25;
    QVERIFY(configHash(a) != configHash(b));
    const EvolutionConfig c = parseEvolutionConfig(evolutionConfigBytes(a), QStringLiteral("m"));
    QCOMPARE(configHashString(c), configHashString(a));
}

QTEST_GUILESS_MAIN(TestEvolutionConfig)
#include "tst_evolutionconfig.moc"
