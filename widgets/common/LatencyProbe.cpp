#include "common/LatencyProbe.h"

#include <algorithm>

namespace arbib {

LatencyProbe::LatencyProbe(int intervalMs, QObject* parent)
    : QObject(parent), intervalMs_(intervalMs) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(intervalMs_);
    connect(&timer_, &QTimer::timeout, this, &LatencyProbe::tick);
}

void LatencyProbe::start() {
    lateness_.clear();
    worst_ = 0;
    clock_.start();
    last_ = 0;
    timer_.start();
}

void LatencyProbe::stop() {
    timer_.stop();
}

void LatencyProbe::tick() {
    const qint64 now = clock_.elapsed();
    const qint64 late = std::max<qint64>(0, now - last_ - intervalMs_);
    last_ = now;
    lateness_.push_back(late);
    worst_ = std::max(worst_, late);
}

double LatencyProbe::percentileMs(double fraction) const {
    if (lateness_.empty())
        return 0.0;
    std::vector<qint64> sorted = lateness_;
    std::sort(sorted.begin(), sorted.end());
    const auto i = static_cast<std::size_t>(fraction * static_cast<double>(sorted.size() - 1));
    return static_cast<double>(sorted[i]);
}

}  // namespace arbib
