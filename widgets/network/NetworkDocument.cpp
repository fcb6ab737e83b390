#include "network/NetworkDocument.h"

#include <QUndoStack>

namespace arbib {

NetworkDocument::NetworkDocument(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
    connect(undo_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

NetworkDocument::~NetworkDocument() = default;

void NetworkDocument::reset(const Network& network, const QString& filePath) {
    undo_->clear();
    network_ = network;
    undo_->setClean();
    setFilePath(filePath);
    emit networkChanged(Change::Structure);
    emit modifiedChanged(false);
}

void NetworkDocument::setFilePath(const QString& path) {
    if (path == filePath_)
        return;
    filePath_ = path;
    emit filePathChanged(path);
}

bool NetworkDocument::isModified() const {
    return !undo_->isClean();
}

void NetworkDocument::markSaved() {
    undo_->setClean();
}

void NetworkDocument::notifyChanged(Change change) {
    emit networkChanged(change);
}

}  // namespace arbib
