#include "network/Network.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace arbib {

bool operator==(const Neuron& a, const Neuron& b) {
    if (a.id != b.id || a.kind != b.kind || !(a.params == b.params) || a.diagramX != b.diagramX ||
        a.diagramY != b.diagramY || a.label != b.label) {
        return false;
    }
    if (a.kind == NeuronKind::Sensory &&
        (a.sensor != b.sensor || a.sensorPosition != b.sensorPosition || a.mode != b.mode)) {
        return false;
    }
    return a.kind != NeuronKind::Motor || a.motor == b.motor;
}

bool operator==(const Synapse& a, const Synapse& b) {
    return a.id == b.id && a.pre == b.pre && a.post == b.post && a.postSynapse == b.postSynapse &&
           a.weightMv == b.weightMv && a.delaySteps == b.delaySteps && a.plastic == b.plastic;
}

int Network::addNeuron(Neuron n) {
    if (n.id == 0) {
        n.id = nextNeuronId_;
        while (findNeuron(n.id) != nullptr) ++n.id;
    } else if (n.id < 0 || n.id > kMaxId) {
        throw std::invalid_argument("neuron id out of range");
    } else if (findNeuron(n.id) != nullptr) {
        throw std::invalid_argument("duplicate neuron id");
    }
    nextNeuronId_ = std::max(nextNeuronId_, n.id + 1);
    neurons_.push_back(std::move(n));
    return neurons_.back().id;
}

bool Network::removeNeuron(int id) {
    const auto it = std::find_if(neurons_.begin(), neurons_.end(),
                                 [id](const Neuron& n) { return n.id == id; });
    if (it == neurons_.end())
        return false;
    neurons_.erase(it);
    std::vector<int> attached;
    for (const Synapse& s : synapses_) {
        if (s.pre == id || s.post == id)
            attached.push_back(s.id);
    }
    for (int sid : attached) removeSynapse(sid);
    return true;
}

int Network::addSynapse(Synapse s) {
    if (s.delaySteps < 1)
        throw std::invalid_argument("synapse delay below one step");
    if (findNeuron(s.pre) == nullptr)
        throw std::invalid_argument("presynaptic neuron absent");
    if (s.postSynapse) {
        if (s.post != 0)
            throw std::invalid_argument("synapse-on-synapse with a post neuron");
        if (findSynapse(*s.postSynapse) == nullptr) {
            throw std::invalid_argument("target synapse absent");
        }
        if (s.plastic)
            throw std::invalid_argument("a facilitatory synapse cannot be plastic");
    } else if (findNeuron(s.post) == nullptr) {
        throw std::invalid_argument("postsynaptic neuron absent");
    }
    if (s.id == 0) {
        s.id = nextSynapseId_;
        while (findSynapse(s.id) != nullptr) ++s.id;
    } else if (s.id < 0 || s.id > kMaxId) {
        throw std::invalid_argument("synapse id out of range");
    } else if (findSynapse(s.id) != nullptr) {
        throw std::invalid_argument("duplicate synapse id");
    }
    nextSynapseId_ = std::max(nextSynapseId_, s.id + 1);
    synapses_.push_back(s);
    return s.id;
}

bool Network::removeSynapse(int id) {
    if (findSynapse(id) == nullptr)
        return false;
    // Collect the synapse and everything that (transitively) sits on it. Targets precede
    // their synapse-on-synapse connections in synapses_, so one forward pass suffices.
    std::set<int> doomed{id};
    for (const Synapse& s : synapses_) {
        if (s.postSynapse && doomed.count(*s.postSynapse) != 0)
            doomed.insert(s.id);
    }
    synapses_.erase(std::remove_if(synapses_.begin(), synapses_.end(),
                                   [&doomed](const Synapse& s) { return doomed.count(s.id) != 0; }),
                    synapses_.end());
    return true;
}

const Neuron* Network::findNeuron(int id) const {
    for (const Neuron& n : neurons_) {
        if (n.id == id)
            return &n;
    }
    return nullptr;
}

Neuron* Network::findNeuron(int id) {
    return const_cast<Neuron*>(static_cast<const Network*>(this)->findNeuron(id));
}

const Synapse* Network::findSynapse(int id) const {
    for (const Synapse& s : synapses_) {
        if (s.id == id)
            return &s;
    }
    return nullptr;
}

Synapse* Network::findSynapse(int id) {
    return const_cast<Synapse*>(static_cast<const Network*>(this)->findSynapse(id));
}

void Network::setNextIds(int neuron, int synapse) {
    nextNeuronId_ = neuron;
    nextSynapseId_ = synapse;
}

namespace {
bool finite(double x) {
    return std::isfinite(x);
}

/// A validate() problem of neuron or synapse `id`: `text` ("neuron %1: ...") translated, with
/// the id filled in.
QString problemOf(int id, const char* text) {
    return QCoreApplication::translate("arbib::Network", text).arg(id);
}
}  // namespace

std::vector<QString> Network::validate() const {
    std::vector<QString> problems;
    auto report = [&problems](const QString& what) { problems.push_back(what); };

    if (static_cast<long long>(neurons_.size()) > kMaxNeurons) {
        report(
            QCoreApplication::translate("arbib::Network", "%1 neurons, more than the limit of %2")
                .arg(neurons_.size())
                .arg(kMaxNeurons));
    }
    if (static_cast<long long>(synapses_.size()) > kMaxSynapses) {
        report(
            QCoreApplication::translate("arbib::Network", "%1 synapses, more than the limit of %2")
                .arg(synapses_.size())
                .arg(kMaxSynapses));
    }

    std::set<int> neuronIds;
    int maxNeuronId = 0;
    for (const Neuron& n : neurons_) {
        const auto who = [&n](const char* text) { return problemOf(n.id, text); };
        if (n.id <= 0 || n.id > kMaxId)
            report(who(QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: id out of range")));
        if (!neuronIds.insert(n.id).second)
            report(who(QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: duplicate id")));
        maxNeuronId = std::max(maxNeuronId, n.id);
        const NeuronParams& p = n.params;
        for (double mv : {p.restingMv, p.thresholdMv, p.resetMv}) {
            if (!finite(mv) || std::abs(mv) > kMaxPotentialMv) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "neuron %1: potential not finite or beyond +-%2 mV"))
                           .arg(kMaxPotentialMv));
            }
        }
        if (!(p.thresholdMv > p.resetMv)) {
            report(who(QT_TRANSLATE_NOOP(
                "arbib::Network", "neuron %1: threshold must be above the reset potential")));
        }
        if (!finite(p.tauMs) || p.tauMs <= 0.0 || p.tauMs > kMaxTimeMs) {
            report(
                who(QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: tau_m must be in (0, %2] ms"))
                    .arg(kMaxTimeMs));
        }
        if (!finite(p.refractoryMs) || p.refractoryMs < 0.0 || p.refractoryMs > kMaxTimeMs) {
            report(
                who(QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: t_ref must be in [0, %2] ms"))
                    .arg(kMaxTimeMs));
        }
        if (!finite(p.sensorGainMv) || p.sensorGainMv < 0.0 || p.sensorGainMv > kMaxPotentialMv) {
            report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                         "neuron %1: sensor gain must be in [0, %2] mV"))
                       .arg(kMaxPotentialMv));
        }
        if (n.kind == NeuronKind::Sensory && (n.sensorPosition < 0 || n.sensorPosition > 7)) {
            report(who(
                QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: sensor position must be 0..7")));
        }
        if (n.kind == NeuronKind::Sensory && n.sensor == SensorType::Bump && n.sensorPosition != 0) {
            report(who(QT_TRANSLATE_NOOP(
                "arbib::Network", "neuron %1: a bump sensory neuron has sensor position 0")));
        }
        if ((n.diagramX && !finite(*n.diagramX)) || (n.diagramY && !finite(*n.diagramY))) {
            report(
                who(QT_TRANSLATE_NOOP("arbib::Network", "neuron %1: diagram position not finite")));
        }
    }

    std::set<int> synapseIds;
    int maxSynapseId = 0;
    for (const Synapse& s : synapses_) {
        const auto who = [&s](const char* text) { return problemOf(s.id, text); };
        if (s.id <= 0 || s.id > kMaxId)
            report(who(QT_TRANSLATE_NOOP("arbib::Network", "synapse %1: id out of range")));
        maxSynapseId = std::max(maxSynapseId, s.id);
        if (neuronIds.count(s.pre) == 0) {
            report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                         "synapse %1: presynaptic neuron %2 does not exist"))
                       .arg(s.pre));
        }
        if (s.postSynapse) {
            if (s.post != 0)
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: targets both a neuron and a synapse")));
            if (synapseIds.count(*s.postSynapse) == 0) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: target synapse %2 does not precede it"))
                           .arg(*s.postSynapse));
            }
        } else if (neuronIds.count(s.post) == 0) {
            report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                         "synapse %1: postsynaptic neuron %2 does not exist"))
                       .arg(s.post));
        }
        if (!synapseIds.insert(s.id).second)
            report(who(QT_TRANSLATE_NOOP("arbib::Network", "synapse %1: duplicate id")));
        if (!finite(s.weightMv) || std::abs(s.weightMv) > kMaxPotentialMv) {
            report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                         "synapse %1: weight not finite or beyond +-%2 mV"))
                       .arg(kMaxPotentialMv));
        }
        if (s.delaySteps < 1 || s.delaySteps > kMaxDelaySteps) {
            report(who(QT_TRANSLATE_NOOP("arbib::Network", "synapse %1: delay must be 1..%2 steps"))
                       .arg(kMaxDelaySteps));
        }
        if (s.plastic) {
            const PlasticParams& p = *s.plastic;
            if (s.postSynapse)
                report(who(QT_TRANSLATE_NOOP(
                    "arbib::Network", "synapse %1: a facilitatory synapse cannot be plastic")));
            if (!finite(p.habituation) || p.habituation < 0.0 || p.habituation > 1.0)
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: habituation must be in [0, 1]")));
            for (const auto& [value, name] :
                 {std::make_pair(p.recoveryMs, QT_TRANSLATE_NOOP("arbib::Network", "recovery")),
                  std::make_pair(p.associativeTauMs,
                                 QT_TRANSLATE_NOOP("arbib::Network", "associative tau"))}) {
                if (!finite(value) || value <= 0.0 || value > kMaxLearningTimeMs) {
                    report(
                        who(QT_TRANSLATE_NOOP("arbib::Network",
                                              "synapse %1: %2 time constant must be in (0, %3] ms"))
                            .arg(QCoreApplication::translate("arbib::Network", name))
                            .arg(kMaxLearningTimeMs));
                }
            }
            if (!finite(p.pairingWindowMs) || p.pairingWindowMs < 0.0 ||
                p.pairingWindowMs > kMaxLearningTimeMs) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: pairing window must be in [0, %2] ms"))
                           .arg(kMaxLearningTimeMs));
            }
            if (!finite(p.associativeGain) || p.associativeGain < 0.0 ||
                p.associativeGain > kMaxAssociativeGain) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: associative gain must be in [0, %2]"))
                           .arg(kMaxAssociativeGain));
            }
            if (!finite(p.minMv) || !finite(p.maxMv) || std::abs(p.minMv) > kMaxPotentialMv ||
                std::abs(p.maxMv) > kMaxPotentialMv || !(p.minMv <= s.weightMv) ||
                !(s.weightMv <= p.maxMv)) {
                report(
                    who(QT_TRANSLATE_NOOP("arbib::Network",
                                          "synapse %1: baseline %2 mV must lie within the efficacy "
                                          "bounds [%3, %4] mV (each within +-%5 mV)"))
                        .arg(s.weightMv)
                        .arg(p.minMv)
                        .arg(p.maxMv)
                        .arg(kMaxPotentialMv));
            }
        }
    }
    if (learns()) {
        for (const Synapse& s : synapses_) {
            if (!s.postSynapse)
                continue;
            const auto who = [&s](const char* text) { return problemOf(s.id, text); };
            const Synapse* target = findSynapse(*s.postSynapse);
            if (target == nullptr)
                continue;  // reported above
            if (target->postSynapse) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: target synapse %2 is itself facilitatory "
                                             "(facilitation of a facilitatory synapse is not "
                                             "supported)"))
                           .arg(target->id));
            } else if (!target->plastic) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: target synapse %2 is not plastic"))
                           .arg(target->id));
            }
            if (!(s.weightMv >= 0.0)) {
                report(who(QT_TRANSLATE_NOOP("arbib::Network",
                                             "synapse %1: a facilitatory weight must be >= 0 mV")));
            }
        }
    }

    if (!finite(motor_.tauMs) || motor_.tauMs <= 0.0 || motor_.tauMs > kMaxTimeMs) {
        report(
            QCoreApplication::translate("arbib::Network", "motor trace tau must be in (0, %1] ms")
                .arg(kMaxTimeMs));
    }
    if (!finite(motor_.gain) || motor_.gain < 0.0 || motor_.gain > kMaxMotorGain) {
        report(QCoreApplication::translate("arbib::Network", "motor gain must be in [0, %1]")
                   .arg(kMaxMotorGain));
    }
    if (nextNeuronId_ <= maxNeuronId || nextNeuronId_ > kMaxId + 1) {
        report(QCoreApplication::translate(
                   "arbib::Network", "next neuron id %1 must be above the largest neuron id %2")
                   .arg(nextNeuronId_)
                   .arg(maxNeuronId));
    }
    if (nextSynapseId_ <= maxSynapseId || nextSynapseId_ > kMaxId + 1) {
        report(QCoreApplication::translate(
                   "arbib::Network", "next synapse id %1 must be above the largest synapse id %2")
                   .arg(nextSynapseId_)
                   .arg(maxSynapseId));
    }
    return problems;
}

int Network::nonMotorNeuronCount() const {
    return static_cast<int>(std::count_if(neurons_.begin(), neurons_.end(), [](const Neuron& n) {
        return n.kind != NeuronKind::Motor;
    }));
}

bool Network::learns() const {
    return std::any_of(synapses_.begin(), synapses_.end(),
                       [](const Synapse& s) { return s.plastic.has_value(); });
}

bool Network::operator==(const Network& other) const {
    return neurons_ == other.neurons_ && synapses_ == other.synapses_ && motor_ == other.motor_ &&
           nextNeuronId_ == other.nextNeuronId_ && nextSynapseId_ == other.nextSynapseId_;
}

QString toString(NeuronKind k) {
    switch (k) {
        case NeuronKind::Sensory:
            return QStringLiteral("sensory");
        case NeuronKind::Inter:
            return QStringLiteral("inter");
        case NeuronKind::Reflex:
            return QStringLiteral("reflex");
        case NeuronKind::Motor:
            return QStringLiteral("motor");
    }
    return QString();
}

QString toString(SensorType t) {
    switch (t) {
        case SensorType::Ir:
            return QStringLiteral("ir");
        case SensorType::Light:
            return QStringLiteral("light");
        case SensorType::Bump:
            return QStringLiteral("bump");
    }
    return QString();
}

QString toString(SensorMode m) {
    switch (m) {
        case SensorMode::Direct:
            return QStringLiteral("direct");
        case SensorMode::Inverse:
            return QStringLiteral("inverse");
    }
    return QString();
}

QString toString(MotorRole r) {
    switch (r) {
        case MotorRole::LeftForward:
            return QStringLiteral("left_forward");
        case MotorRole::LeftReverse:
            return QStringLiteral("left_reverse");
        case MotorRole::RightForward:
            return QStringLiteral("right_forward");
        case MotorRole::RightReverse:
            return QStringLiteral("right_reverse");
    }
    return QString();
}

}  // namespace arbib
