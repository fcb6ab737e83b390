#include "evolution/EvolutionConfig.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QStringList>
#include <cmath>
#include <initializer_list>

#include "util/AtomicFile.h"
#include "util/InputError.h"
#include "util/JsonReader.h"

namespace arbib {

namespace {

const QString kFormat = QStringLiteral("arbib-evolution-config");
constexpr int kVersion = 1;
constexpr double kMaxSeed = 9007199254740991.0;  // 2^53 - 1: exact in a JSON number
constexpr double kMaxCoefficient = 1.0e9;

/// Refuses members of `obj` not in `known`, so a misspelt key is an error, not a default.
void refuseUnknown(const JsonReader& reader, const QJsonObject& obj, const QString& path,
                   std::initializer_list<const char*> known) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool found = false;
        for (const char* k : known) found = found || it.key() == QLatin1String(k);
        if (!found)
            reader.fail(JsonReader::join(path, it.key()),
                        QCoreApplication::translate("arbib::EvolutionConfig", "unknown key"));
    }
}

}  // namespace

QString toString(StartPoses s) {
    switch (s) {
        case StartPoses::Random:
            return QStringLiteral("random");
        case StartPoses::AwayFromWall:
            return QStringLiteral("away");
        case StartPoses::WorldDefault:
            break;
    }
    return QStringLiteral("world");
}

QString toString(GenomeOperator op) {
    switch (op) {
        case GenomeOperator::AddNeuron:
            return QStringLiteral("add_neuron");
        case GenomeOperator::DeleteNeuron:
            return QStringLiteral("delete_neuron");
        case GenomeOperator::AddSynapse:
            return QStringLiteral("add_synapse");
        case GenomeOperator::DeleteSynapse:
            return QStringLiteral("delete_synapse");
        case GenomeOperator::AddSensorTo:
            return QStringLiteral("add_sensor_to");
        case GenomeOperator::AddTurn:
            return QStringLiteral("add_turn");
        case GenomeOperator::AddReflex:
            return QStringLiteral("add_reflex");
        case GenomeOperator::AddInterneuron:
            return QStringLiteral("add_interneuron");
        case GenomeOperator::AddForward:
            return QStringLiteral("add_forward");
    }
    return QString();
}

bool OperatorParams::operator==(const OperatorParams& o) const {
    return constraintProbability == o.constraintProbability && weightMinMv == o.weightMinMv &&
           weightMaxMv == o.weightMaxMv && excitatoryProbability == o.excitatoryProbability &&
           delayMinSteps == o.delayMinSteps && delayMaxSteps == o.delayMaxSteps &&
           maxNeurons == o.maxNeurons && maxSynapses == o.maxSynapses && weights == o.weights &&
           removeOrphans == o.removeOrphans;
}

std::array<double, 20> obstacleAvoidanceCoefficients() {
    std::array<double, 20> k{};
    // IR per raw unit, by sensor position (docs/evolution.md, "Default coefficients").
    k[0] = 0.002;   // left side (+90 deg): a wall alongside
    k[1] = -0.001;  // left diagonal (+45 deg)
    k[2] = -0.002;  // front left
    k[3] = -0.002;  // front right
    k[4] = -0.001;  // right diagonal (-45 deg)
    k[5] = 0.002;   // right side (-90 deg): a wall alongside
    k[6] = -0.002;  // back right
    k[7] = -0.002;  // back left
    k[16] = 1.0;    // left forward
    k[17] = -1.0;   // left reverse
    k[18] = 1.0;    // right forward
    k[19] = -1.0;   // right reverse
    return k;
}

EvaluationParams::EvaluationParams() : k(obstacleAvoidanceCoefficients()) {}

bool EvaluationParams::operator==(const EvaluationParams& o) const {
    return steps == o.steps && trials == o.trials && startPoses == o.startPoses && k == o.k &&
           controlPeriodS == o.controlPeriodS && neuronSubsteps == o.neuronSubsteps &&
           maxWheelSpeed == o.maxWheelSpeed && sensorNoise == o.sensorNoise &&
           motorNoise == o.motorNoise && contact == o.contact &&
           contactCoefficient == o.contactCoefficient && ksimSaturation == o.ksimSaturation &&
           contactCount == o.contactCount && learning == o.learning &&
           trialIrModels == o.trialIrModels && robot == o.robot;
}

bool LearningOperatorParams::operator==(const LearningOperatorParams& o) const {
    return mutationProbability == o.mutationProbability &&
           makePlasticWeight == o.makePlasticWeight &&
           addFacilitatorWeight == o.addFacilitatorWeight && perturbWeight == o.perturbWeight &&
           facilitationMaxMv == o.facilitationMaxMv;
}

QString toString(LearningMode m) {
    switch (m) {
        case LearningMode::Off:
            return QStringLiteral("off");
        case LearningMode::Baldwinian:
            return QStringLiteral("baldwinian");
        case LearningMode::Lamarckian:
            return QStringLiteral("lamarckian");
    }
    return QString();
}

QString toString(ContactCount c) {
    switch (c) {
        case ContactCount::Bump:
            return QStringLiteral("bump");
        case ContactCount::SaturatedIr:
            return QStringLiteral("saturated_ir");
        case ContactCount::Forfeit:
            return QStringLiteral("forfeit");
        case ContactCount::SaturatedNoDrive:
            return QStringLiteral("saturated_no_drive");
    }
    return QString();
}

QString toString(SelectionScaling s) {
    switch (s) {
        case SelectionScaling::Rank:
            return QStringLiteral("rank");
        case SelectionScaling::Sigma:
            return QStringLiteral("sigma");
        case SelectionScaling::Shift:
            break;
    }
    return QStringLiteral("shift");
}

bool EvolutionConfig::operator==(const EvolutionConfig& o) const {
    return populationSize == o.populationSize && generations == o.generations && runs == o.runs &&
           seed == o.seed && world == o.world && eliteCount == o.eliteCount &&
           selection == o.selection && selectionPressure == o.selectionPressure &&
           sizePenalty == o.sizePenalty && redundancyPenalty == o.redundancyPenalty &&
           crossoverProbability == o.crossoverProbability &&
           mutationProbability == o.mutationProbability && mutationAttempts == o.mutationAttempts &&
           weightPerturbationProbability == o.weightPerturbationProbability &&
           weightPerturbationSdMv == o.weightPerturbationSdMv &&
           initialOperatorsMin == o.initialOperatorsMin &&
           initialOperatorsMax == o.initialOperatorsMax && operators == o.operators &&
           learningOperators == o.learningOperators && evaluation == o.evaluation;
}

QJsonObject evolutionConfigToJson(const EvolutionConfig& c) {
    QJsonObject weights;
    for (int i = 0; i < kGenomeOperatorCount; ++i) {
        weights.insert(toString(static_cast<GenomeOperator>(i)),
                       c.operators.weights[static_cast<std::size_t>(i)]);
    }
    QJsonObject ops;
    ops.insert(QStringLiteral("constraint_probability"), c.operators.constraintProbability);
    ops.insert(QStringLiteral("weight_min_mv"), c.operators.weightMinMv);
    ops.insert(QStringLiteral("weight_max_mv"), c.operators.weightMaxMv);
    ops.insert(QStringLiteral("excitatory_probability"), c.operators.excitatoryProbability);
    ops.insert(QStringLiteral("delay_min_steps"), c.operators.delayMinSteps);
    ops.insert(QStringLiteral("delay_max_steps"), c.operators.delayMaxSteps);
    ops.insert(QStringLiteral("max_neurons"), c.operators.maxNeurons);
    ops.insert(QStringLiteral("max_synapses"), c.operators.maxSynapses);
    ops.insert(QStringLiteral("weights"), weights);
    if (c.operators.removeOrphans)
        ops.insert(QStringLiteral("remove_orphans"), true);

    QJsonArray k;
    for (double v : c.evaluation.k) k.append(v);
    const EvaluationParams& e = c.evaluation;
    QJsonObject eval;
    eval.insert(QStringLiteral("steps"), e.steps);
    eval.insert(QStringLiteral("trials"), e.trials);
    eval.insert(QStringLiteral("start_poses"), toString(e.startPoses));
    eval.insert(QStringLiteral("coefficients"), k);
    eval.insert(QStringLiteral("control_period_s"), e.controlPeriodS);
    eval.insert(QStringLiteral("neuron_substeps"), e.neuronSubsteps);
    eval.insert(QStringLiteral("max_wheel_speed_mps"), e.maxWheelSpeed);
    eval.insert(QStringLiteral("sensor_noise"), e.sensorNoise);
    eval.insert(QStringLiteral("motor_noise"), e.motorNoise);
    eval.insert(QStringLiteral("contact"), QString::fromLatin1(toString(e.contact)));
    eval.insert(QStringLiteral("contact_coefficient"), e.contactCoefficient);
    eval.insert(QStringLiteral("ir_saturation"),
                e.ksimSaturation ? QStringLiteral("ksim") : QStringLiteral("noisy"));
    // Written only when used, so that configurations without learning keep their bytes and
    // their hash (checkpoints of earlier releases still resume).
    if (e.learning != LearningMode::Off)
        eval.insert(QStringLiteral("learning"), toString(e.learning));
    if (e.contactCount != ContactCount::Bump)
        eval.insert(QStringLiteral("contact_count"), toString(e.contactCount));
    if (e.robot != RobotKind::Khepera)
        eval.insert(QStringLiteral("robot"), QString::fromLatin1(toString(e.robot)));
    if (!e.trialIrModels.empty()) {
        QJsonArray models;
        for (IrModel m : e.trialIrModels)
            models.append(m == IrModel::KheperaII ? QStringLiteral("khepera2")
                                                  : QStringLiteral("michel"));
        eval.insert(QStringLiteral("trial_ir_models"), models);
    }

    QJsonObject root;
    root.insert(QStringLiteral("format"), kFormat);
    root.insert(QStringLiteral("version"), kVersion);
    root.insert(QStringLiteral("population"), c.populationSize);
    root.insert(QStringLiteral("generations"), c.generations);
    root.insert(QStringLiteral("runs"), c.runs);
    root.insert(QStringLiteral("seed"), static_cast<double>(c.seed));
    root.insert(QStringLiteral("world"), c.world);
    root.insert(QStringLiteral("elite_count"), c.eliteCount);
    if (c.selection != SelectionScaling::Shift)
        root.insert(QStringLiteral("selection"), toString(c.selection));
    if (c.selection == SelectionScaling::Rank)
        root.insert(QStringLiteral("selection_pressure"), c.selectionPressure);
    if (c.sizePenalty != 0.0)
        root.insert(QStringLiteral("size_penalty"), c.sizePenalty);
    if (c.redundancyPenalty != 0.0)
        root.insert(QStringLiteral("redundancy_penalty"), c.redundancyPenalty);
    root.insert(QStringLiteral("crossover_probability"), c.crossoverProbability);
    root.insert(QStringLiteral("mutation_probability"), c.mutationProbability);
    root.insert(QStringLiteral("mutation_attempts"), c.mutationAttempts);
    root.insert(QStringLiteral("weight_perturbation_probability"), c.weightPerturbationProbability);
    root.insert(QStringLiteral("weight_perturbation_sd_mv"), c.weightPerturbationSdMv);
    root.insert(QStringLiteral("initial_operators_min"), c.initialOperatorsMin);
    root.insert(QStringLiteral("initial_operators_max"), c.initialOperatorsMax);
    root.insert(QStringLiteral("operators"), ops);
    root.insert(QStringLiteral("evaluation"), eval);
    if (e.learning != LearningMode::Off) {
        const LearningOperatorParams& l = c.learningOperators;
        QJsonObject lo;
        lo.insert(QStringLiteral("mutation_probability"), l.mutationProbability);
        lo.insert(QStringLiteral("make_plastic"), l.makePlasticWeight);
        lo.insert(QStringLiteral("add_facilitator"), l.addFacilitatorWeight);
        lo.insert(QStringLiteral("perturb_plasticity"), l.perturbWeight);
        lo.insert(QStringLiteral("facilitation_max_mv"), l.facilitationMaxMv);
        root.insert(QStringLiteral("learning_operators"), lo);
    }
    return root;
}

EvolutionConfig evolutionConfigFromJson(const QJsonObject& root, const QString& source) {
    JsonReader r(source);
    const EvolutionConfig d;
    EvolutionConfig c;
    refuseUnknown(
        r, root, QString(),
        {"format", "version", "population", "generations", "runs", "seed", "world", "elite_count",
         "selection", "selection_pressure", "size_penalty", "redundancy_penalty",
         "crossover_probability", "mutation_probability", "mutation_attempts",
         "weight_perturbation_probability", "weight_perturbation_sd_mv", "initial_operators_min",
         "initial_operators_max", "operators", "evaluation", "learning_operators"});
    const QString p;
    c.populationSize =
        r.integer(root, p, QStringLiteral("population"), 2, 100000, d.populationSize);
    c.generations = r.integer(root, p, QStringLiteral("generations"), 1, 1000000, d.generations);
    c.runs = r.integer(root, p, QStringLiteral("runs"), 1, 1000, d.runs);
    const double seed =
        r.number(root, p, QStringLiteral("seed"), 0.0, kMaxSeed, static_cast<double>(d.seed));
    if (seed != std::floor(seed))
        r.fail(QStringLiteral("seed"),
               QCoreApplication::translate("arbib::EvolutionConfig", "expected a whole number"));
    c.seed = static_cast<std::uint64_t>(seed);
    c.world = r.string(root, p, QStringLiteral("world"), d.world);
    if (c.world.isEmpty())
        r.fail(
            QStringLiteral("world"),
            QCoreApplication::translate("arbib::EvolutionConfig", "expected a world name or file"));
    c.eliteCount = r.integer(root, p, QStringLiteral("elite_count"), 0, 100000, d.eliteCount);
    const QString sel = r.string(root, p, QStringLiteral("selection"), toString(d.selection));
    bool knownSelection = false;
    for (SelectionScaling m :
         {SelectionScaling::Shift, SelectionScaling::Rank, SelectionScaling::Sigma}) {
        if (sel == toString(m)) {
            c.selection = m;
            knownSelection = true;
        }
    }
    if (!knownSelection) {
        r.fail(QStringLiteral("selection"),
               QCoreApplication::translate("arbib::EvolutionConfig",
                                           "expected \"shift\", \"rank\" or \"sigma\", found \"%1\"")
                   .arg(sel));
    }
    c.selectionPressure = r.number(root, p, QStringLiteral("selection_pressure"), 1.0, 2.0,
                                   d.selectionPressure);
    if (root.contains(QStringLiteral("selection_pressure")) && c.selection != SelectionScaling::Rank)
        r.fail(QStringLiteral("selection_pressure"),
               QCoreApplication::translate("arbib::EvolutionConfig",
                                           "used only with \"selection\": \"rank\""));
    c.sizePenalty = r.number(root, p, QStringLiteral("size_penalty"), 0.0, 1.0, d.sizePenalty);
    c.redundancyPenalty = r.number(root, p, QStringLiteral("redundancy_penalty"), 0.0, 1.0,
                                   d.redundancyPenalty);
    c.crossoverProbability = r.number(root, p, QStringLiteral("crossover_probability"), 0.0, 1.0,
                                      d.crossoverProbability);
    c.mutationProbability =
        r.number(root, p, QStringLiteral("mutation_probability"), 0.0, 1.0, d.mutationProbability);
    c.mutationAttempts =
        r.integer(root, p, QStringLiteral("mutation_attempts"), 0, 1000, d.mutationAttempts);
    c.weightPerturbationProbability =
        r.number(root, p, QStringLiteral("weight_perturbation_probability"), 0.0, 1.0,
                 d.weightPerturbationProbability);
    c.weightPerturbationSdMv = r.number(root, p, QStringLiteral("weight_perturbation_sd_mv"), 0.0,
                                        1000.0, d.weightPerturbationSdMv);
    c.initialOperatorsMin = r.integer(root, p, QStringLiteral("initial_operators_min"), 0, 10000,
                                      d.initialOperatorsMin);
    c.initialOperatorsMax = r.integer(root, p, QStringLiteral("initial_operators_max"), 0, 10000,
                                      d.initialOperatorsMax);

    if (root.contains(QStringLiteral("operators"))) {
        const QString op = QStringLiteral("operators");
        const QJsonObject o = r.object(root, p, op);
        refuseUnknown(
            r, o, op,
            {"constraint_probability", "weight_min_mv", "weight_max_mv", "excitatory_probability",
             "delay_min_steps", "delay_max_steps", "max_neurons", "max_synapses", "weights",
             "remove_orphans"});
        OperatorParams& x = c.operators;
        x.constraintProbability = r.number(o, op, QStringLiteral("constraint_probability"), 0.0,
                                           1.0, x.constraintProbability);
        x.weightMinMv =
            r.number(o, op, QStringLiteral("weight_min_mv"), 0.0, 1000.0, x.weightMinMv);
        x.weightMaxMv =
            r.number(o, op, QStringLiteral("weight_max_mv"), 0.0, 1000.0, x.weightMaxMv);
        x.excitatoryProbability = r.number(o, op, QStringLiteral("excitatory_probability"), 0.0,
                                           1.0, x.excitatoryProbability);
        x.delayMinSteps =
            r.integer(o, op, QStringLiteral("delay_min_steps"), 1, 1000, x.delayMinSteps);
        x.delayMaxSteps =
            r.integer(o, op, QStringLiteral("delay_max_steps"), 1, 1000, x.delayMaxSteps);
        x.maxNeurons = r.integer(o, op, QStringLiteral("max_neurons"), 4, 100000, x.maxNeurons);
        x.maxSynapses = r.integer(o, op, QStringLiteral("max_synapses"), 0, 1000000, x.maxSynapses);
        x.removeOrphans = r.boolean(o, op, QStringLiteral("remove_orphans"), x.removeOrphans);
        if (o.contains(QStringLiteral("weights"))) {
            const QString wp = JsonReader::join(op, QStringLiteral("weights"));
            const QJsonObject w = r.object(o, op, QStringLiteral("weights"));
            for (auto it = w.begin(); it != w.end(); ++it) {
                bool known = false;
                for (int i = 0; i < kGenomeOperatorCount; ++i) {
                    known = known || it.key() == toString(static_cast<GenomeOperator>(i));
                }
                if (!known) {
                    r.fail(JsonReader::join(wp, it.key()),
                           QCoreApplication::translate("arbib::EvolutionConfig",
                                                       "unknown constructive function"));
                }
            }
            for (int i = 0; i < kGenomeOperatorCount; ++i) {
                auto& slot = x.weights[static_cast<std::size_t>(i)];
                slot = r.number(w, wp, toString(static_cast<GenomeOperator>(i)), 0.0, 1.0e6, slot);
            }
        }
    }

    if (root.contains(QStringLiteral("evaluation"))) {
        const QString ep = QStringLiteral("evaluation");
        const QJsonObject o = r.object(root, p, ep);
        refuseUnknown(r, o, ep,
                      {"steps", "trials", "start_poses", "coefficients", "control_period_s",
                       "neuron_substeps", "max_wheel_speed_mps", "sensor_noise", "motor_noise",
                       "contact", "contact_coefficient", "contact_count", "ir_saturation",
                       "learning", "trial_ir_models", "robot"});
        EvaluationParams& e = c.evaluation;
        e.steps = r.integer(o, ep, QStringLiteral("steps"), 1, 100000000, e.steps);
        e.trials = r.integer(o, ep, QStringLiteral("trials"), 1, 1000, e.trials);
        const QString sp = r.string(o, ep, QStringLiteral("start_poses"), toString(e.startPoses));
        if (sp == QLatin1String("random")) {
            e.startPoses = StartPoses::Random;
        } else if (sp == QLatin1String("world")) {
            e.startPoses = StartPoses::WorldDefault;
        } else if (sp == QLatin1String("away")) {
            e.startPoses = StartPoses::AwayFromWall;
        } else {
            r.fail(JsonReader::join(ep, QStringLiteral("start_poses")),
                   QCoreApplication::translate(
                       "arbib::EvolutionConfig",
                       "expected \"world\", \"random\" or \"away\", found \"%1\"")
                       .arg(sp));
        }
        if (o.contains(QStringLiteral("coefficients"))) {
            const QString kp = JsonReader::join(ep, QStringLiteral("coefficients"));
            const QJsonArray k = r.array(o, ep, QStringLiteral("coefficients"), 20);
            if (k.size() != 20) {
                r.fail(kp, QCoreApplication::translate("arbib::EvolutionConfig",
                                                       "expected 20 numbers k0..k19, found %1")
                               .arg(k.size()));
            }
            for (int i = 0; i < 20; ++i) {
                const QJsonValue v = k.at(i);
                const QString ip = kp + QStringLiteral("[%1]").arg(i);
                if (!v.isDouble() || !std::isfinite(v.toDouble()) ||
                    std::abs(v.toDouble()) > kMaxCoefficient) {
                    r.fail(ip, QCoreApplication::translate("arbib::EvolutionConfig",
                                                           "expected a finite number within +-%1")
                                   .arg(kMaxCoefficient));
                }
                e.k[static_cast<std::size_t>(i)] = v.toDouble();
            }
        }
        e.controlPeriodS =
            r.number(o, ep, QStringLiteral("control_period_s"), 1.0e-4, 10.0, e.controlPeriodS);
        e.neuronSubsteps =
            r.integer(o, ep, QStringLiteral("neuron_substeps"), 1, 1000, e.neuronSubsteps);
        e.maxWheelSpeed =
            r.number(o, ep, QStringLiteral("max_wheel_speed_mps"), 0.0, 10.0, e.maxWheelSpeed);
        e.sensorNoise = r.boolean(o, ep, QStringLiteral("sensor_noise"), e.sensorNoise);
        e.motorNoise = r.boolean(o, ep, QStringLiteral("motor_noise"), e.motorNoise);
        const QString cm =
            r.string(o, ep, QStringLiteral("contact"), QString::fromLatin1(toString(e.contact)));
        if (!contactModelFromString(cm.toLatin1().constData(), e.contact)) {
            r.fail(JsonReader::join(ep, QStringLiteral("contact")),
                   QCoreApplication::translate(
                       "arbib::EvolutionConfig",
                       "expected \"ksim\", \"friction\" or \"slide\", found \"%1\"")
                       .arg(cm));
        }
        e.contactCoefficient = r.number(o, ep, QStringLiteral("contact_coefficient"),
                                        -kMaxCoefficient, kMaxCoefficient, e.contactCoefficient);
        const QString sat =
            r.string(o, ep, QStringLiteral("ir_saturation"),
                     e.ksimSaturation ? QStringLiteral("ksim") : QStringLiteral("noisy"));
        if (sat == QLatin1String("ksim")) {
            e.ksimSaturation = true;
        } else if (sat == QLatin1String("noisy")) {
            e.ksimSaturation = false;
        } else {
            r.fail(JsonReader::join(ep, QStringLiteral("ir_saturation")),
                   QCoreApplication::translate("arbib::EvolutionConfig",
                                               "expected \"noisy\" or \"ksim\", found \"%1\"")
                       .arg(sat));
        }
        const QString cc =
            r.string(o, ep, QStringLiteral("contact_count"), toString(e.contactCount));
        bool knownCount = false;
        for (ContactCount m :
             {ContactCount::Bump, ContactCount::SaturatedIr, ContactCount::Forfeit,
              ContactCount::SaturatedNoDrive}) {
            if (cc == toString(m)) {
                e.contactCount = m;
                knownCount = true;
            }
        }
        if (!knownCount) {
            r.fail(JsonReader::join(ep, QStringLiteral("contact_count")),
                   QCoreApplication::translate(
                       "arbib::EvolutionConfig",
                       "expected \"bump\", \"saturated_ir\", \"forfeit\" or "
                       "\"saturated_no_drive\", found \"%1\"")
                       .arg(cc));
        }
        const QString lm = r.string(o, ep, QStringLiteral("learning"), toString(e.learning));
        bool knownMode = false;
        for (LearningMode m :
             {LearningMode::Off, LearningMode::Baldwinian, LearningMode::Lamarckian}) {
            if (lm == toString(m)) {
                e.learning = m;
                knownMode = true;
            }
        }
        if (!knownMode) {
            r.fail(JsonReader::join(ep, QStringLiteral("learning")),
                   QCoreApplication::translate(
                       "arbib::EvolutionConfig",
                       "expected \"off\", \"baldwinian\" or \"lamarckian\", found "
                       "\"%1\"")
                       .arg(lm));
        }
        const QString body =
            r.string(o, ep, QStringLiteral("robot"), QString::fromLatin1(toString(e.robot)));
        if (!robotKindFromString(body.toLatin1().constData(), e.robot)) {
            r.fail(JsonReader::join(ep, QStringLiteral("robot")),
                   QCoreApplication::translate("arbib::EvolutionConfig",
                                               "expected \"khepera\" or \"epuck\", found \"%1\"")
                       .arg(body));
        }
        if (o.contains(QStringLiteral("trial_ir_models"))) {
            const QString tp = JsonReader::join(ep, QStringLiteral("trial_ir_models"));
            const QJsonArray models = r.array(o, ep, QStringLiteral("trial_ir_models"), 1000);
            e.trialIrModels.clear();
            for (int i = 0; i < models.size(); ++i) {
                const QString m = models.at(i).toString();
                if (m == QLatin1String("michel")) {
                    e.trialIrModels.push_back(IrModel::Michel1996);
                } else if (m == QLatin1String("khepera2")) {
                    e.trialIrModels.push_back(IrModel::KheperaII);
                } else {
                    r.fail(tp + QStringLiteral("[%1]").arg(i),
                           QCoreApplication::translate("arbib::EvolutionConfig",
                                                       "expected \"michel\" or \"khepera2\""));
                }
            }
        }
    }
    if (root.contains(QStringLiteral("learning_operators"))) {
        const QString lp = QStringLiteral("learning_operators");
        const QJsonObject o = r.object(root, p, lp);
        refuseUnknown(r, o, lp,
                      {"mutation_probability", "make_plastic", "add_facilitator",
                       "perturb_plasticity", "facilitation_max_mv"});
        LearningOperatorParams& l = c.learningOperators;
        l.mutationProbability = r.number(o, lp, QStringLiteral("mutation_probability"), 0.0, 1.0,
                                         l.mutationProbability);
        l.makePlasticWeight =
            r.number(o, lp, QStringLiteral("make_plastic"), 0.0, 1.0e6, l.makePlasticWeight);
        l.addFacilitatorWeight = r.number(o, lp, QStringLiteral("add_facilitator"), 0.0, 1.0e6,
                                          l.addFacilitatorWeight);
        l.perturbWeight =
            r.number(o, lp, QStringLiteral("perturb_plasticity"), 0.0, 1.0e6, l.perturbWeight);
        l.facilitationMaxMv = r.number(o, lp, QStringLiteral("facilitation_max_mv"), 0.0,
                                       1000.0, l.facilitationMaxMv);
    }
    checkEvolutionConfig(c, source);
    return c;
}

void checkEvolutionConfig(const EvolutionConfig& c, const QString& source) {
    auto fail = [&source](const QString& what) { throw InputError(source, what); };
    if (c.populationSize < 2)
        fail(
            QCoreApplication::translate("arbib::EvolutionConfig", "population must be at least 2"));
    if (c.generations < 1)
        fail(QCoreApplication::translate("arbib::EvolutionConfig",
                                         "generations must be at least 1"));
    if (c.runs < 1)
        fail(QCoreApplication::translate("arbib::EvolutionConfig", "runs must be at least 1"));
    if (c.eliteCount < 0 || c.eliteCount >= c.populationSize) {
        fail(QCoreApplication::translate("arbib::EvolutionConfig",
                                         "elite_count (%1) must be below the population (%2)")
                 .arg(c.eliteCount)
                 .arg(c.populationSize));
    }
    if (c.seed > static_cast<std::uint64_t>(kMaxSeed))
        fail(QCoreApplication::translate("arbib::EvolutionConfig", "seed must be below 2^53"));
    if (c.initialOperatorsMin > c.initialOperatorsMax) {
        fail(QCoreApplication::translate(
            "arbib::EvolutionConfig",
            "initial_operators_min must not exceed initial_operators_max"));
    }
    if (c.operators.weightMinMv > c.operators.weightMaxMv) {
        fail(QCoreApplication::translate(
            "arbib::EvolutionConfig",
            "operators.weight_min_mv must not exceed operators.weight_max_mv"));
    }
    if (c.operators.delayMinSteps > c.operators.delayMaxSteps) {
        fail(QCoreApplication::translate(
            "arbib::EvolutionConfig",
            "operators.delay_min_steps must not exceed operators.delay_max_steps"));
    }
    double total = 0.0;
    for (double w : c.operators.weights) total += w;
    if (!(total > 0.0))
        fail(QCoreApplication::translate(
            "arbib::EvolutionConfig", "operators.weights: at least one weight must be positive"));
}

EvolutionConfig parseEvolutionConfig(const QByteArray& data, const QString& source) {
    JsonReader r(source);
    const QJsonObject root = r.parseRoot(data, kFormat, kVersion);
    return evolutionConfigFromJson(root, source);
}

EvolutionConfig readEvolutionConfigFile(const QString& path) {
    return parseEvolutionConfig(readWholeFile(path, 4 * 1024 * 1024), path);
}

QByteArray evolutionConfigBytes(const EvolutionConfig& config) {
    return toJsonBytes(evolutionConfigToJson(config));
}

void writeEvolutionConfigFile(const QString& path, const EvolutionConfig& config) {
    writeFileAtomically(path, evolutionConfigBytes(config));
}

std::uint64_t configHash(const EvolutionConfig& config) {
    const QByteArray bytes =
        QJsonDocument(evolutionConfigToJson(config)).toJson(QJsonDocument::Compact);
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (char ch : bytes) {
        h ^= static_cast<std::uint8_t>(ch);
        h *= 0x100000001b3ull;
    }
    return h;
}

QString configHashString(const EvolutionConfig& config) {
    return QStringLiteral("%1").arg(configHash(config), 16, 16, QLatin1Char('0'));
}

}  // namespace arbib
