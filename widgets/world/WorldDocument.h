#pragma once
#include <QObject>
#include <QString>

#include "world/World.h"

class QUndoStack;

namespace arbib {

/// The world being edited: one arbib::World value, its undo stack and its file. Changes go
/// through the WorldCommands, which call edit() then notifyChanged(). GUI thread only.
class WorldDocument : public QObject {
    Q_OBJECT
public:
    explicit WorldDocument(QObject* parent = nullptr);

    const World& world() const { return world_; }
    QUndoStack* undoStack() const { return undo_; }
    /// Replaces the world (new, open, import): clears the undo history.
    void reset(const World& world, const QString& filePath = QString());
    QString filePath() const { return filePath_; }
    void setFilePath(const QString& path) { filePath_ = path; }
    void markSaved();

    World& edit() { return world_; }
    /// robotStartMoved: only the robot's start pose changed.
    void notifyChanged(bool robotStartMoved);

signals:
    /// An edit changed the obstacles (the run goes on in the edited world).
    void objectsEdited(const arbib::World& world);
    /// An edit moved the robot's start pose (the robot is put there).
    void robotStartEdited(const arbib::Pose& start);
    /// reset() replaced the whole world (the run restarts).
    void replaced(const arbib::World& world);

private:
    World world_;
    QUndoStack* undo_;
    QString filePath_;
};

}  // namespace arbib
