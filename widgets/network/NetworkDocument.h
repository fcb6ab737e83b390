#pragma once
#include <QObject>
#include <QString>

#include "network/Network.h"

class QUndoStack;

namespace arbib {

/// The network being edited: one arbib::Network value (the document, never kept in diagram
/// items), the undo stack whose commands change it, and the file it came from. Every change
/// goes through a NetworkCommand pushed on undoStack(); the command calls one of the
/// mutators below, which emit networkChanged() so the diagram rebuilds and the simulation
/// runs the edited network at once. GUI thread only.
class NetworkDocument : public QObject {
    Q_OBJECT
public:
    explicit NetworkDocument(QObject* parent = nullptr);
    ~NetworkDocument() override;

    const Network& network() const { return network_; }
    QUndoStack* undoStack() const { return undo_; }

    /// Replaces the whole network (open, new, load from evolution): clears the undo history.
    void reset(const Network& network, const QString& filePath = QString());
    QString filePath() const { return filePath_; }
    void setFilePath(const QString& path);
    /// True when the network differs from what was last opened or saved.
    bool isModified() const;
    void markSaved();

    /// What an edit changed: neurons or synapses added or removed, values of existing ones
    /// (weights, parameters: the simulation must recompile), or only diagram positions.
    enum class Change { Structure, Values, Layout };

    /// For the undo commands only: the network to change, then notifyChanged() once.
    Network& edit() { return network_; }
    void notifyChanged(Change change);

signals:
    /// Structure and Values changes: what the robot runs has changed.
    void networkChanged(arbib::NetworkDocument::Change change);
    void filePathChanged(const QString& path);
    void modifiedChanged(bool modified);

private:
    Network network_;
    QUndoStack* undo_;
    QString filePath_;
};

}  // namespace arbib
