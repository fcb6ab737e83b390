#include "link/OdometryOverlay.h"

#include <QEvent>
#include <QPainter>
#include <QPainterPath>
#include <cmath>

#include "arena/ArenaView.h"

namespace arbib {

namespace {
constexpr double kRobotRadiusM = 0.0275;
}

OdometryOverlay::OdometryOverlay(ArenaView* arena) : QWidget(arena), arena_(arena) {
    setObjectName(QStringLiteral("odometryOverlay"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setGeometry(arena->rect());
    arena->installEventFilter(this);
}

QColor OdometryOverlay::pathColor() {
    return {205, 30, 160};
}

void OdometryOverlay::setEstimate(const QList<QPointF>& path, const Pose& pose, bool showRobot) {
    path_ = path;
    pose_ = pose;
    showRobot_ = showRobot;
    update();
}

void OdometryOverlay::clear() {
    path_.clear();
    showRobot_ = false;
    update();
}

bool OdometryOverlay::eventFilter(QObject* watched, QEvent* event) {
    if (watched == arena_ && event->type() == QEvent::Resize)
        setGeometry(arena_->rect());
    return QWidget::eventFilter(watched, event);
}

void OdometryOverlay::paintEvent(QPaintEvent*) {
    if (path_.size() < 2 && !showRobot_)
        return;
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QColor colour = pathColor();
    if (path_.size() >= 2) {
        QPolygonF line;
        line.reserve(path_.size());
        for (const QPointF& w : path_) line << arena_->mapToView(w);
        QColor faded = colour;
        faded.setAlpha(showRobot_ ? 220 : 140);
        p.setPen(QPen(faded, 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPolyline(line);
    }
    if (!showRobot_)
        return;
    const QPointF centre = arena_->mapToView(QPointF(pose_.x, pose_.y));
    const double r = std::max(6.0, kRobotRadiusM * arena_->pixelsPerMetre());
    p.setPen(QPen(colour, 2.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(centre, r + 3.0, r + 3.0);
    const QPointF ahead =
        arena_->mapToView(QPointF(pose_.x + 2.2 * kRobotRadiusM * std::cos(pose_.theta),
                                  pose_.y + 2.2 * kRobotRadiusM * std::sin(pose_.theta)));
    p.setPen(QPen(colour, 2.0));
    p.drawLine(centre, ahead);

    const QString label = tr("real robot, estimated (odometry)");
    QFont f = font();
    f.setPointSizeF(std::max(7.0, f.pointSizeF() * 0.85));
    f.setBold(true);
    p.setFont(f);
    const QFontMetricsF fm(f);
    QRectF box(0, 0, fm.horizontalAdvance(label) + 8.0, fm.height() + 2.0);
    // Below the robot and its sensor labels, kept inside the widget.
    box.moveCenter(centre + QPointF(0.0, r + 0.16 * arena_->pixelsPerMetre() * 0.5 + fm.height()));
    box.moveLeft(std::clamp(box.left(), 2.0, std::max(2.0, width() - box.width() - 2.0)));
    box.moveTop(std::clamp(box.top(), 2.0, std::max(2.0, height() - box.height() - 2.0)));
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 210));
    p.drawRoundedRect(box, 3.0, 3.0);
    p.setPen(colour.darker(130));
    p.drawText(box, Qt::AlignCenter, label);
}

}  // namespace arbib
