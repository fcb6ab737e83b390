#pragma once
#include <QList>
#include <QPointF>
#include <QWidget>

#include "types/Pose.h"
#include "types/SensorFrame.h"

namespace arbib {

class ArenaView;

/// The real robot's path estimated from odometry (H), drawn over the arena view: a magenta
/// line from the start pose (distinct from the simulated trail's blue), and, while the real
/// robot is shown, a ring at the estimated pose labelled "estimated (odometry)". A transparent
/// child of the ArenaView that follows its zoom and pan through ArenaView::mapToView; it never
/// takes mouse input and paints whenever the arena does.
class OdometryOverlay : public QWidget {
    Q_OBJECT
public:
    explicit OdometryOverlay(ArenaView* arena);

    /// The path (world frame, m) and the estimated pose; `showRobot` draws the pose marker.
    void setEstimate(const QList<QPointF>& path, const Pose& pose, bool showRobot);
    void clear();

    const QList<QPointF>& path() const { return path_; }
    bool showsRobot() const { return showRobot_; }
    /// The colour of the estimated path (tests look for it).
    static QColor pathColor();

protected:
    void paintEvent(QPaintEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    ArenaView* arena_;
    QList<QPointF> path_;
    Pose pose_;
    bool showRobot_ = false;
};

}  // namespace arbib
