// The evolution configuration file: defaults (as documented), round trip, strict errors and the
// stable hash.
#include <QFile>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QTest>

#include "evolution/EvolutionConfig.h"
#include "evolution/Fitness.h"
#include "util/InputError.h"

using namespace arbib;

class TestEvolutionConfig : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreThePapers();
    void documentedConfigurationIsTheDefault();
    void defaultConfigurationHash();
    void roundTripIsExact();
    void missingKeysTakeDefaults();
    void badInputNamesTheKey_data();
    void badInputNamesTheKey();
    void hashIsStableAndSensitive();
    void robotKeySelectsTheBody();
};

void TestEvolutionConfig::defaultsAreThePapers() {
    // Every default as docs/evolution.md documents it (its "Configuration file" block is checked
    // against the code by documentedConfigurationIsTheDefault).
    const EvolutionConfig c;
    QCOMPARE(c.populationSize, 100);  // the paper's run size
    QCOMPARE(c.generations, 100);
    QCOMPARE(c.runs, 10);
    QCOMPARE(c.seed, std::uint64_t(1));
    QCOMPARE(c.world, QStringLiteral("arena"));
    QCOMPARE(c.eliteCount, 2);
    QCOMPARE(c.crossoverProbability, 0.7);
    QCOMPARE(c.mutationProbability, 0.5);
    QCOMPARE(c.mutationAttempts, 2);
    QCOMPARE(c.weightPerturbationProbability, 0.0);  // perturbation off by default
    QCOMPARE(c.weightPerturbationSdMv, 3.0);
    QCOMPARE(c.initialOperatorsMin, 3);
    QCOMPARE(c.initialOperatorsMax, 8);

    const OperatorParams& o = c.operators;
    QCOMPARE(o.constraintProbability, 0.7);
    QCOMPARE(o.weightMinMv, 8.0);
    QCOMPARE(o.weightMaxMv, 30.0);
    QCOMPARE(o.excitatoryProbability, 0.75);
    QCOMPARE(o.delayMinSteps, 1);
    QCOMPARE(o.delayMaxSteps, 3);
    QCOMPARE(o.maxNeurons, 40);
    QCOMPARE(o.maxSynapses, 120);
    // add_neuron, delete_neuron, add_synapse, delete_synapse, add_sensor_to, add_turn,
    // add_reflex, add_interneuron, add_forward
    QCOMPARE(o.weights, (std::array<double, kGenomeOperatorCount>{0.5, 9.0, 1.0, 2.0, 2.0, 1.0, 1.0,
                                                                  1.0, 1.0}));

    const EvaluationParams& e = c.evaluation;
    QCOMPARE(e.steps, 2000);
    QCOMPARE(e.trials, 1);
    QVERIFY(e.startPoses == StartPoses::WorldDefault);
    // IR: the sides (0, 5) +0.002, front (2, 3) and back (6, 7) -0.002, diagonals (1, 4)
    // -0.001; light 0; forward spikes +1, reverse -1.
    QCOMPARE(e.k, (std::array<double, 20>{0.002,  -0.001, -0.002, -0.002, -0.001, 0.002, -0.002,
                                          -0.002, 0,      0,      0,      0,      0,     0,
                                          0,      0,      1,      -1,     1,      -1}));
    QCOMPARE(e.k, obstacleAvoidanceCoefficients());
    QCOMPARE(e.controlPeriodS, 0.030);
    QCOMPARE(e.neuronSubsteps, 3);
    QCOMPARE(e.maxWheelSpeed, 0.08);
    QVERIFY(e.sensorNoise);
    QVERIFY(e.motorNoise);
    QCOMPARE(e.contact, ContactModel::KSim);  // Michel's KSim rule (docs/robot-model.md)
    QCOMPARE(e.contactCoefficient, -5.0);     // k_c per step in contact
    QVERIFY(!e.ksimSaturation);
    QVERIFY(e.contactCount == ContactCount::Bump);  // C counts the steps that bumped
}

void TestEvolutionConfig::documentedConfigurationIsTheDefault() {
    // The JSON block of docs/evolution.md ("Configuration file") is what --print-config writes.
    QFile doc(QStringLiteral(ARBIB_SOURCE_DIR "/docs/evolution.md"));
    QVERIFY(doc.open(QIODevice::ReadOnly | QIODevice::Text));
    const QString text = QString::fromUtf8(doc.readAll());
    const qsizetype section = text.indexOf(QStringLiteral("## Configuration file"));
    QVERIFY(section >= 0);
    const qsizetype start = text.indexOf(QStringLiteral("```json\n"), section);
    QVERIFY(start >= 0);
    const qsizetype end = text.indexOf(QStringLiteral("```"), start + 8);
    QVERIFY(end > start);
    QJsonParseError error{};
    const QJsonDocument documented =
        QJsonDocument::fromJson(text.mid(start + 8, end - start - 8).toUtf8(), &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    QCOMPARE(documented.object(), evolutionConfigToJson(EvolutionConfig{}));
}

void TestEvolutionConfig::defaultConfigurationHash() {
    // The hash of today's defaults, as the stats.csv preamble and summary.md of a default job
    // print it (docs/reproduction.md quotes it). An intentional change of the defaults must
    // update this literal, docs/evolution.md and docs/reproduction.md in the same commit; an
    // unintended one fails here.
    QCOMPARE(configHashString(EvolutionConfig{}), QStringLiteral("22b3d94cc7d58b00"));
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
    c.evaluation.contactCount = ContactCount::Forfeit;
    c.selection = SelectionScaling::Rank;
    c.selectionPressure = 1.75;
    c.sizePenalty = 0.0125;
    c.redundancyPenalty = 0.03;
    c.operators.removeOrphans = true;
    c.evaluation.robot = RobotKind::EPuck;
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
    QTest::newRow("contact count") << head + R"("evaluation": {"contact_count": "touch"}})"
                                   << QStringLiteral("evaluation.contact_count");
    QTest::newRow("contact count saturated") << head + R"("evaluation": {"contact_count": "saturated"}})"
                                             << QStringLiteral("evaluation.contact_count");
    QTest::newRow("selection") << head + R"("selection": "tournament"})"
                               << QStringLiteral("selection");
    QTest::newRow("pressure range") << head + R"("selection": "rank", "selection_pressure": 3})"
                                    << QStringLiteral("selection_pressure");
    QTest::newRow("pressure without rank") << head + R"("selection_pressure": 1.5})"
                                           << QStringLiteral("selection_pressure");
    QTest::newRow("size penalty") << head + R"("size_penalty": -0.01})"
                                  << QStringLiteral("size_penalty");
    QTest::newRow("redundancy penalty") << head + R"("redundancy_penalty": 2})"
                                        << QStringLiteral("redundancy_penalty");
    QTest::newRow("robot") << head + R"("evaluation": {"robot": "thymio"}})"
                           << QStringLiteral("evaluation.robot");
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
    // The paper's shift is the default and is not written, so earlier files keep their hash.
    QVERIFY(!evolutionConfigBytes(a).contains("selection"));
    EvolutionConfig s;
    s.selection = SelectionScaling::Sigma;
    QVERIFY(configHash(s) != configHash(a));
    QVERIFY(evolutionConfigBytes(s).contains("\"selection\": \"sigma\""));
    QVERIFY(!evolutionConfigBytes(s).contains("selection_pressure"));
    // No parsimony pressure is the default and is not written either.
    QVERIFY(!evolutionConfigBytes(a).contains("size_penalty"));
    QVERIFY(!evolutionConfigBytes(a).contains("redundancy_penalty"));
    QVERIFY(!evolutionConfigBytes(a).contains("remove_orphans"));
    EvolutionConfig sp;
    sp.sizePenalty = 0.01;
    QVERIFY(configHash(sp) != configHash(a));
    QVERIFY(evolutionConfigBytes(sp).contains("\"size_penalty\": 0.01"));
}

void TestEvolutionConfig::robotKeySelectsTheBody() {
    // The Khepera, the default, is not written: files and hashes of earlier releases hold.
    const EvolutionConfig khepera;
    QVERIFY(!evolutionConfigBytes(khepera).contains("\"robot\""));
    EvolutionConfig epuck;
    epuck.evaluation.robot = RobotKind::EPuck;
    QVERIFY(evolutionConfigBytes(epuck).contains("\"robot\": \"epuck\""));
    QVERIFY(configHash(epuck) != configHash(khepera));
    // And the evaluation simulates that body: the e-puck's 37 mm radius, the Khepera's 27.5 mm.
    const SimulationParams pe = evaluationSimulationParams(epuck.evaluation, 1);
    QCOMPARE(pe.robot.body, RobotKind::EPuck);
    QCOMPARE(pe.robot.radius, 0.037);
    const SimulationParams pk = evaluationSimulationParams(khepera.evaluation, 1);
    QCOMPARE(pk.robot.body, RobotKind::Khepera);
    QCOMPARE(pk.robot.radius, 0.0275);
}

QTEST_GUILESS_MAIN(TestEvolutionConfig)
#include "tst_evolutionconfig.moc"
