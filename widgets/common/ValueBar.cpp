#include "common/ValueBar.h"

#include <QPainter>
#include <algorithm>

namespace arbib {

ValueBar::ValueBar(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ValueBar::setRange(double minimum, double maximum) {
    min_ = std::min(minimum, maximum);
    max_ = std::max(minimum, maximum);
    if (max_ == min_)
        max_ = min_ + 1.0;
    update();
}

void ValueBar::setValue(double value, const QString& text) {
    if (value == value_ && text == text_)
        return;
    value_ = value;
    text_ = text;
    update();
}

void ValueBar::setColor(const QColor& color) {
    color_ = color;
    update();
}

QSize ValueBar::sizeHint() const {
    return {120, fontMetrics().height() + 4};
}
QSize ValueBar::minimumSizeHint() const {
    return {50, fontMetrics().height() + 2};
}

void ValueBar::paintEvent(QPaintEvent*) {
    QPainter p(this);
    const QRectF r = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
    p.setPen(palette().color(QPalette::Mid));
    p.setBrush(palette().color(QPalette::Base));
    p.drawRect(r);

    auto xOf = [&](double v) {
        const double f = (std::clamp(v, min_, max_) - min_) / (max_ - min_);
        return r.left() + f * r.width();
    };
    const double x0 = xOf(std::clamp(0.0, min_, max_));
    const double x1 = xOf(value_);
    p.setPen(Qt::NoPen);
    p.setBrush(color_);
    p.drawRect(QRectF(QPointF(std::min(x0, x1), r.top() + 1.0),
                      QPointF(std::max(x0, x1), r.bottom() - 1.0)));
    if (min_ < 0.0 && max_ > 0.0) {
        p.setPen(palette().color(QPalette::Dark));
        p.drawLine(QPointF(x0, r.top()), QPointF(x0, r.bottom()));
    }
    p.setPen(palette().color(QPalette::Text));
    p.drawText(r.adjusted(4.0, 0.0, -4.0, 0.0), Qt::AlignVCenter | Qt::AlignRight, text_);
}

}  // namespace arbib
