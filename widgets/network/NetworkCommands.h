#pragma once
// The undo commands of the network editor. Each addresses neurons and synapses by their ids
// (never by diagram item) and changes the NetworkDocument's Network; redo() after undo()
// gives back exactly the same network (operator==), id counters included.
#include <QPointF>
#include <QUndoCommand>
#include <map>
#include <optional>
#include <vector>

#include "network/Network.h"

namespace arbib {

class NetworkDocument;

/// Adds one neuron (a fresh id on the first redo, the same id afterwards).
class AddNeuronCommand : public QUndoCommand {
public:
    AddNeuronCommand(NetworkDocument* doc, const Neuron& neuron);
    void redo() override;
    void undo() override;
    int neuronId() const { return neuron_.id; }

private:
    NetworkDocument* doc_;
    Neuron neuron_;
    int nextNeuron_ = 0, nextSynapse_ = 0;
};

/// Adds one synapse pre -> post.
class AddSynapseCommand : public QUndoCommand {
public:
    AddSynapseCommand(NetworkDocument* doc, const Synapse& synapse);
    void redo() override;
    void undo() override;
    int synapseId() const { return synapse_.id; }

private:
    NetworkDocument* doc_;
    Synapse synapse_;
    int nextNeuron_ = 0, nextSynapse_ = 0;
};

/// Deletes neurons (with their synapses) and synapses by id. Undo restores the network as it
/// was, order included.
class RemoveCommand : public QUndoCommand {
public:
    RemoveCommand(NetworkDocument* doc, std::vector<int> neuronIds, std::vector<int> synapseIds);
    void redo() override;
    void undo() override;

private:
    NetworkDocument* doc_;
    std::vector<int> neurons_;
    std::vector<int> synapses_;
    Network before_;
};

/// Replaces the values of neuron `id` (kind, sensor, mode, parameters, label). Consecutive
/// changes of the same neuron merge into one step.
class ChangeNeuronCommand : public QUndoCommand {
public:
    ChangeNeuronCommand(NetworkDocument* doc, const Neuron& before, const Neuron& after);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    NetworkDocument* doc_;
    Neuron before_, after_;
};

/// Replaces the weight and delay of synapse `id`; consecutive changes of one synapse merge.
class ChangeSynapseCommand : public QUndoCommand {
public:
    ChangeSynapseCommand(NetworkDocument* doc, const Synapse& before, const Synapse& after);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    NetworkDocument* doc_;
    Synapse before_, after_;
};

/// A neuron's diagram position; absent = automatic layout.
struct DiagramPosition {
    std::optional<double> x, y;
    bool operator==(const DiagramPosition& o) const { return x == o.x && y == o.y; }
};

/// Moves neurons in the diagram (diagramX/Y). The moves of one mouse drag (same non-zero
/// dragSerial, same neurons) merge into one undo step, as in Qt's Undo Framework example;
/// dragSerial 0 never merges.
class MoveNeuronsCommand : public QUndoCommand {
public:
    using Moves = std::map<int, std::pair<DiagramPosition, DiagramPosition>>;  ///< id -> from, to
    MoveNeuronsCommand(NetworkDocument* doc, Moves moves, int dragSerial = 0);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(bool forward);
    NetworkDocument* doc_;
    Moves moves_;
    int dragSerial_;
};

}  // namespace arbib
