#include "network/DiagramExport.h"

#include <QCoreApplication>
#include <QGraphicsScene>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

namespace arbib {

namespace {
constexpr double kMargin = 20.0;

QRectF exportRect(QGraphicsScene& scene) {
    return scene.itemsBoundingRect().adjusted(-kMargin, -kMargin, kMargin, kMargin);
}

QString message(const QString& path, const QString& why) {
    return QCoreApplication::translate("arbib::DiagramExport", "Cannot write %1: %2").arg(path, why);
}
}  // namespace

bool exportDiagramPng(QGraphicsScene& scene, const QString& path, QString* error, double scale) {
    const QRectF source = exportRect(scene);
    QImage image((source.size() * scale).toSize(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter p(&image);
        p.setRenderHint(QPainter::Antialiasing);
        p.setRenderHint(QPainter::TextAntialiasing);
        scene.render(&p, QRectF(QPointF(0, 0), source.size() * scale), source);
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
        if (error)
            *error = message(path, file.errorString());
        return false;
    }
    return true;
}

bool exportDiagramSvg(QGraphicsScene& scene, const QString& path, QString* error) {
    const QRectF source = exportRect(scene);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = message(path, file.errorString());
        return false;
    }
    {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(source.size().toSize());
        svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
        svg.setTitle(QCoreApplication::translate("arbib::DiagramExport", "Network diagram"));
        svg.setDescription(QCoreApplication::translate("arbib::DiagramExport",
                                                       "Written by ARBIB Workbench"));
        QPainter p(&svg);
        p.fillRect(QRectF(QPointF(0, 0), source.size()), Qt::white);
        scene.render(&p, QRectF(QPointF(0, 0), source.size()), source);
    }
    if (!file.commit()) {
        if (error)
            *error = message(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace arbib
