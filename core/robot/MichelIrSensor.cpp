#include "robot/MichelIrSensor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "robot/ObstacleRaster.h"
#include "robot/RobotFrame.h"
#include "world/RectGeometry.h"

namespace arbib {

using namespace robotframe;

namespace {

// Michel 1996 IR sample points (pixels of 2 mm) and the value of each.
constexpr int kSideForward[5] = {2, 4, 8, 13, 20};
constexpr int kSideSideways[5] = {2, 4, 5, 7, 9};
constexpr double kSideValue[5] = {1023, 800, 600, 400, 60};
constexpr int kCentreForward[5] = {6, 10, 16, 22, 29};
constexpr double kCentreValue[5] = {900, 750, 650, 160, 40};

constexpr double kIrMax = 1023.0;
constexpr double kIrNoiseThreshold = 7.0;

/// The Michel 1996 sample points of the 8 sensors in the robot frame, and for each sensor the
/// disc that holds its 15 points (centre, radius), for the clearance test of sense(). The
/// same for every robot: built once.
struct MichelSamples {
    std::array<std::array<std::array<Vec2, 5>, 3>, kSensorCount> points{};
    std::array<Vec2, kSensorCount> centre{};
    std::array<double, kSensorCount> radius{};
    /// Largest distance of any sample point from the robot's centre: when the disc of this
    /// radius about the centre is clear, all eight sums are 0.
    double reach = 0.0;
    // skip[ray][k][D]: the first point after k that may be in an obstacle when point k's pixel
    // has clearance D (points nearer to point k than (D - 1) pixels are free). The same for
    // every sensor: its points are a rigid motion of the same offsets.
    std::array<std::array<std::array<std::uint8_t, ObstacleRaster::kMaxClearance + 1>, 5>, 3>
        skip{};

    MichelSamples() {
        const double px = ObstacleRaster::kMichelPixel;
        for (int i = 0; i < kSensorCount; ++i) {
            const SensorPose& sp = kSensorPoses[i];
            const double c = std::cos(sp.heading), s = std::sin(sp.heading);
            auto at = [&](double f, double side) {
                return Vec2{sp.x + c * f - s * side, sp.y + s * f + c * side};
            };
            double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
            for (int k = 0; k < 5; ++k) {
                points[i][0][k] = at(kSideForward[k] * px, kSideSideways[k] * px);
                points[i][1][k] = at(kCentreForward[k] * px, 0.0);
                points[i][2][k] = at(kSideForward[k] * px, -kSideSideways[k] * px);
                for (const auto& ray : points[i]) {
                    minX = std::min(minX, ray[k].x), maxX = std::max(maxX, ray[k].x);
                    minY = std::min(minY, ray[k].y), maxY = std::max(maxY, ray[k].y);
                }
            }
            centre[i] = {0.5 * (minX + maxX), 0.5 * (minY + maxY)};
            double r = 0.0;
            for (const auto& ray : points[i]) {
                for (const Vec2& q : ray)
                    r = std::max(r, std::hypot(q.x - centre[i].x, q.y - centre[i].y));
            }
            radius[i] = r;
            for (const auto& ray : points[i]) {
                for (const Vec2& q : ray) reach = std::max(reach, std::hypot(q.x, q.y));
            }
        }
        for (int ray = 0; ray < 3; ++ray) {
            const auto& pts = points[0][static_cast<std::size_t>(ray)];
            for (int k = 0; k < 5; ++k) {
                for (int d = 0; d <= ObstacleRaster::kMaxClearance; ++d) {
                    const double free = (d - 1) * px - kSkipMargin;
                    int next = k + 1;
                    while (next < 5 &&
                           std::hypot(pts[next].x - pts[k].x, pts[next].y - pts[k].y) < free) {
                        ++next;
                    }
                    skip[ray][k][d] = static_cast<std::uint8_t>(next);
                }
            }
        }
    }
};

const MichelSamples& michelSamples() {
    static const MichelSamples samples;
    return samples;
}

}  // namespace

void MichelIrSensor::sums(const ObstacleRaster& raster, double x, double y, double c, double s,
                          std::array<double, kSensorCount>& out) {
    const bool allClear =
        (raster.clearanceAt(x, y) - 1) * raster.pixelSize() > michelSamples().reach + kSkipMargin;
    for (int i = 0; i < kSensorCount; ++i)
        out[static_cast<std::size_t>(i)] = allClear ? 0.0 : sum(raster, x, y, i, c, s);
}

double MichelIrSensor::sum(const ObstacleRaster& raster, double x, double y, int i, double c,
                           double s) {
    const MichelSamples& ms = michelSamples();
    // If the disc holding the 15 points is clear of every obstacle pixel, so is each point:
    // S = 0 without looking (ObstacleRaster.h states the bound).
    const Vec2& k0 = ms.centre[i];
    const int clear =
        raster.clearanceAt(rotatedX(x, c, s, k0.x, k0.y), rotatedY(y, c, s, k0.x, k0.y));
    if ((clear - 1) * raster.pixelSize() > ms.radius[i] + kSkipMargin)
        return 0.0;
    // Each ray: its first point in an obstacle counts. A free point's clearance also
    // clears the points of the ray near it, which are then not looked at.
    double value = 0.0;
    for (int ray = 0; ray < 3; ++ray) {
        const double* values = ray == 1 ? kCentreValue : kSideValue;
        for (int k = 0; k < 5;) {
            const Vec2& q = ms.points[i][ray][k];
            const int d = raster.probe(rotatedX(x, c, s, q.x, q.y), rotatedY(y, c, s, q.x, q.y));
            if (d == 0 || (d < 0 && raster.outsideIsSolid())) {
                value += values[k];
                break;
            }
            k = d < 0 ? k + 1 : ms.skip[ray][k][d];
        }
    }
    return value;
}

void MichelIrSensor::read(const std::array<double, kSensorCount>& sums, const KheperaParams& p,
                          Rng& rng, std::array<double, kSensorCount>& ir) {
    for (int i = 0; i < kSensorCount; ++i) {
        double value = sums[static_cast<std::size_t>(i)];
        if (value < kIrNoiseThreshold) {
            value = p.sensorNoise ? static_cast<double>(rng.uniformInt(0, 6)) : 0.0;
        } else if (p.ksimSaturation && value > kIrMax - 1.0) {
            if (p.sensorNoise)
                rng.uniform(0.90, 1.10);  // drawn and unused: the draw order stays fixed
            value = kIrMax;
        } else {
            if (p.sensorNoise)
                value *= rng.uniform(0.90, 1.10);
            value = std::min(value, kIrMax);
        }
        ir[static_cast<std::size_t>(i)] = value;
    }
}

}  // namespace arbib
