#pragma once
#include <QColor>
#include <QWidget>

namespace arbib {

/// A compact horizontal bar with its value written on it. The fill runs from the origin
/// (0, or the nearer end of the range when 0 is outside it) to the value, so signed values such
/// as wheel speeds grow left or right from the middle. Display only.
class ValueBar : public QWidget {
    Q_OBJECT
public:
    explicit ValueBar(QWidget* parent = nullptr);

    void setRange(double minimum, double maximum);
    /// `value` sets the fill; `text` is what is written on the bar.
    void setValue(double value, const QString& text);
    void setColor(const QColor& color);
    double value() const { return value_; }
    QString text() const { return text_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    double min_ = 0.0;
    double max_ = 1.0;
    double value_ = 0.0;
    QString text_;
    QColor color_{70, 140, 220};
};

}  // namespace arbib
