#pragma once
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

namespace arbib {

/// Measures how responsive the thread's event loop is: a timer fires every intervalMs and
/// records how late each tick arrived. A tick more than 50 ms late means the window froze
/// for that long. GUI thread only; the cost is one timer event per interval.
class LatencyProbe : public QObject {
    Q_OBJECT
public:
    explicit LatencyProbe(int intervalMs = 5, QObject* parent = nullptr);
    void start();
    void stop();
    /// Largest lateness (ms) since start().
    qint64 maxLatenessMs() const { return worst_; }
    /// The lateness (ms) below which `fraction` of the ticks arrived (0.99 = 99th percentile).
    double percentileMs(double fraction) const;
    std::size_t ticks() const { return lateness_.size(); }
    bool isRunning() const { return timer_.isActive(); }

private:
    void tick();
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ = 0;
    qint64 worst_ = 0;
    std::vector<qint64> lateness_;
    int intervalMs_;
};

}  // namespace arbib
