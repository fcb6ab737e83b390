#include "robot/KheperaIIIrSensor.h"

#include <algorithm>
#include <cmath>

#include "robot/KheperaWorldModel.h"
#include "robot/RobotFrame.h"

namespace arbib {

using namespace robotframe;

namespace {
constexpr double kIrMax = 1023.0;
}  // namespace

double kheperaIIProximity(double distance) {
    static constexpr double kMm[] = {8, 10, 20, 30, 40, 50, 60, 80, 100, 150};
    static constexpr double kValue[] = {1023, 1000, 450, 275, 190, 150, 125, 100, 80, 0};
    const double mm = distance * 1000.0;
    if (!(mm > kMm[0]))
        return kValue[0];
    constexpr int n = static_cast<int>(sizeof(kMm) / sizeof(kMm[0]));
    for (int i = 1; i < n; ++i) {
        if (mm <= kMm[i]) {
            const double t = (mm - kMm[i - 1]) / (kMm[i] - kMm[i - 1]);
            return kValue[i - 1] + t * (kValue[i] - kValue[i - 1]);
        }
    }
    return 0.0;
}

double KheperaIIIrSensor::rayDistance(const KheperaWorldModel& w, double ox, double oy, double dx,
                                      double dy, const int* near, int nearCount) {
    double best = kKheperaIIRange;
    const World& world = w.world;
    if (world.solidBorder) {
        if (dx > 0.0)
            best = std::min(best, (world.width - ox) / dx);
        if (dx < 0.0)
            best = std::min(best, -ox / dx);
        if (dy > 0.0)
            best = std::min(best, (world.height - oy) / dy);
        if (dy < 0.0)
            best = std::min(best, -oy / dy);
        best = std::max(best, 0.0);
    }
    const double ex = ox + dx * best, ey = oy + dy * best;
    const Aabb ray{std::min(ox, ex), std::min(oy, ey), std::max(ox, ex), std::max(oy, ey)};
    for (int k = 0; k < nearCount; ++k) {
        const OrientedRect& rect = w.rects[static_cast<std::size_t>(near[k])];
        if (!rect.bounds().overlaps(ray))
            continue;
        const double t = rect.rayDistance(ox, oy, dx, dy, best);
        if (t >= 0.0 && t < best)
            best = t;
    }
    return best;
}

void KheperaIIIrSensor::read(const KheperaWorldModel& w, const Pose& pose, double c, double s,
                             const KheperaParams& p, Rng& rng,
                             std::array<double, kSensorCount>& ir) {
    // The obstacles whose box comes within range of any sensor: every ray's candidates.
    std::array<int, 256> nearBuf;
    const int* near = nullptr;
    int nearCount = 0;
    const double reach = p.radius + kKheperaIIRange + kSkipMargin;
    if (w.rects.size() <= nearBuf.size()) {
        for (std::size_t k = 0; k < w.rects.size(); ++k) {
            const Aabb& b = w.rects[k].bounds();
            if (b.minX - pose.x > reach || pose.x - b.maxX > reach || b.minY - pose.y > reach ||
                pose.y - b.maxY > reach) {
                continue;
            }
            nearBuf[static_cast<std::size_t>(nearCount++)] = static_cast<int>(k);
        }
        near = nearBuf.data();
    } else {
        near = w.allIndices.data();
        nearCount = static_cast<int>(w.rects.size());
    }
    for (int i = 0; i < kSensorCount; ++i) {
        const SensorPose& sp = kSensorPoses[i];
        const double sx = rotatedX(pose.x, c, s, sp.x, sp.y);
        const double sy = rotatedY(pose.y, c, s, sp.x, sp.y);
        double nearest = kKheperaIIRange;
        for (int ray = -1; ray <= 1; ++ray) {
            const double a = pose.theta + sp.heading + ray * 15.0 * kDeg;
            nearest = std::min(nearest,
                               rayDistance(w, sx, sy, std::cos(a), std::sin(a), near, nearCount));
        }
        double value = kheperaIIProximity(nearest);
        if (p.sensorNoise)
            value = std::min(value * rng.uniform(0.90, 1.10), kIrMax);
        ir[static_cast<std::size_t>(i)] = value;
    }
}

}  // namespace arbib
