#include "world/WorldDocument.h"

#include <QUndoStack>

namespace arbib {

WorldDocument::WorldDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {}

void WorldDocument::reset(const World& world, const QString& filePath) {
    undo_->clear();
    world_ = world;
    filePath_ = filePath;
    undo_->setClean();
    emit replaced(world_);
}

void WorldDocument::markSaved() {
    undo_->setClean();
}

void WorldDocument::notifyChanged(bool robotStartMoved) {
    if (robotStartMoved)
        emit robotStartEdited(world_.robotStart);
    else
        emit objectsEdited(world_);
}

}  // namespace arbib
