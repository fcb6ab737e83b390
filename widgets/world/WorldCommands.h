#pragma once
// Undo commands of the world editor, addressing obstacles by their ids; undo restores the
// world exactly (World::operator==).
#include <QUndoCommand>

#include "world/World.h"

namespace arbib {

class WorldDocument;

class AddObjectCommand : public QUndoCommand {
public:
    AddObjectCommand(WorldDocument* doc, const WorldObject& object);
    void redo() override;
    void undo() override;
    int objectId() const { return object_.id; }

private:
    WorldDocument* doc_;
    WorldObject object_;
};

/// Deletes an object; undo puts it back in its place in the list.
class RemoveObjectCommand : public QUndoCommand {
public:
    RemoveObjectCommand(WorldDocument* doc, int id);
    void redo() override;
    void undo() override;

private:
    WorldDocument* doc_;
    int id_;
    World before_;
};

/// Changes an object (move, rotate, resize, lamp on/off). Steps of one drag (same non-zero
/// dragSerial, same object) merge into one undo step.
class ChangeObjectCommand : public QUndoCommand {
public:
    ChangeObjectCommand(WorldDocument* doc, const WorldObject& before, const WorldObject& after,
                        int dragSerial = 0);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    WorldDocument* doc_;
    WorldObject before_, after_;
    int dragSerial_;
};

/// Moves or turns the robot's start pose; drags merge like ChangeObjectCommand.
class SetRobotStartCommand : public QUndoCommand {
public:
    SetRobotStartCommand(WorldDocument* doc, const Pose& before, const Pose& after,
                         int dragSerial = 0);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    WorldDocument* doc_;
    Pose before_, after_;
    int dragSerial_;
};

}  // namespace arbib
