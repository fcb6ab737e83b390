#pragma once
#include <QString>

class QGraphicsScene;

namespace arbib {

/// Renders the whole diagram (the items' bounding box plus a margin) on white into a PNG at
/// `scale` pixels per diagram unit, or into an SVG file. Both write atomically; on failure
/// they return false and set `error` to a sentence naming the file.
bool exportDiagramPng(QGraphicsScene& scene, const QString& path, QString* error,
                      double scale = 2.0);
bool exportDiagramSvg(QGraphicsScene& scene, const QString& path, QString* error);

}  // namespace arbib
