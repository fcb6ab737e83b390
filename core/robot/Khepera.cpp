#include "robot/Khepera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "robot/BoxScale.h"
#include "robot/ObstacleRaster.h"
#include "world/RectGeometry.h"

namespace arbib {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// Michel 1996 IR sample points (pixels of 2 mm) and the value of each.
constexpr int kSideForward[5] = {2, 4, 8, 13, 20};
constexpr int kSideSideways[5] = {2, 4, 5, 7, 9};
constexpr double kSideValue[5] = {1023, 800, 600, 400, 60};
constexpr int kCentreForward[5] = {6, 10, 16, 22, 29};
constexpr double kCentreValue[5] = {900, 750, 650, 160, 40};

constexpr double kIrMax = 1023.0;
constexpr double kIrNoiseThreshold = 7.0;
constexpr double kLightDark = 500.0;
constexpr double kLightFloor = 50.0;
constexpr double kLightGain = 450.0;
constexpr double kLightHalfAngle = 60.0 * kDeg;

/// Penetration (m) below which contacts are left alone; far under the 0.1 mm guarantee.
constexpr double kPenetrationSlop = 1e-6;
/// A body within this gap (m) of an obstacle counts as touching it.
constexpr double kContactGap = 1e-5;
constexpr int kContactIterations = 8;
constexpr double kGridCell = 0.1;  // m, broad-phase cell

constexpr SensorPose kSensorPoses[kSensorCount] = {
    {0.0095, 0.023, 90.0 * kDeg},    {0.018, 0.0175, 45.0 * kDeg},   {0.0245, 0.0055, 0.0},
    {0.0245, -0.0055, 0.0},          {0.018, -0.0175, -45.0 * kDeg}, {0.0095, -0.023, -90.0 * kDeg},
    {-0.023, -0.0095, 180.0 * kDeg}, {-0.023, 0.0095, 180.0 * kDeg},
};

double wrapAngle(double a) {
    a = std::remainder(a, 2.0 * kPi);
    return a;
}

}  // namespace

SensorPose sensorPose(int index) {
    return kSensorPoses[std::clamp(index, 0, kSensorCount - 1)];
}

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

struct KheperaSim::Impl {
    World world;
    KheperaParams params;
    Pose pose;

    ObstacleRaster raster;
    std::vector<OrientedRect> rects;     // one per world object
    std::vector<b2PolygonShape> shapes;  // the same, in Box2D units about their own centre
    std::vector<float> shapeAngles;
    std::vector<int> litLamps;  // indices into rects

    // Uniform-grid broad phase over the arena (CSR layout).
    int gridCols = 1, gridRows = 1;
    std::vector<int> cellStart, cellItems;
    std::vector<unsigned> stamp;
    unsigned stampGen = 0;

    // Michel IR sample points in the robot frame: sensor, ray (left, centre, right), point.
    std::array<std::array<std::array<Vec2, 5>, 3>, kSensorCount> irPoints{};

    void rebuild() {
        raster.build(world);
        rects.clear();
        shapes.clear();
        shapeAngles.clear();
        litLamps.clear();
        for (std::size_t i = 0; i < world.objects.size(); ++i) {
            const WorldObject& o = world.objects[i];
            rects.emplace_back(o);
            b2PolygonShape s;
            s.SetAsBox(toBox(0.5 * o.length), toBox(0.5 * o.width));
            s.m_radius = 0.0f;
            shapes.push_back(s);
            shapeAngles.push_back(static_cast<float>(o.angle));
            if (o.kind == ObjectKind::Lamp && o.lampOn)
                litLamps.push_back(static_cast<int>(i));
        }
        gridCols = std::max(1, static_cast<int>(std::ceil(world.width / kGridCell)));
        gridRows = std::max(1, static_cast<int>(std::ceil(world.height / kGridCell)));
        std::vector<std::vector<int>> cells(static_cast<std::size_t>(gridCols * gridRows));
        for (std::size_t i = 0; i < rects.size(); ++i) {
            const Aabb& b = rects[i].bounds();
            const int c0 = cellCol(b.minX), c1 = cellCol(b.maxX);
            const int r0 = cellRow(b.minY), r1 = cellRow(b.maxY);
            for (int r = r0; r <= r1; ++r) {
                for (int c = c0; c <= c1; ++c) {
                    cells[static_cast<std::size_t>(r * gridCols + c)].push_back(
                        static_cast<int>(i));
                }
            }
        }
        cellStart.assign(cells.size() + 1, 0);
        cellItems.clear();
        for (std::size_t k = 0; k < cells.size(); ++k) {
            cellItems.insert(cellItems.end(), cells[k].begin(), cells[k].end());
            cellStart[k + 1] = static_cast<int>(cellItems.size());
        }
        stamp.assign(rects.size(), 0);
        stampGen = 0;
    }

    void buildSamples() {
        const double px = ObstacleRaster::kMichelPixel;
        for (int i = 0; i < kSensorCount; ++i) {
            const SensorPose& sp = kSensorPoses[i];
            const double c = std::cos(sp.heading), s = std::sin(sp.heading);
            auto at = [&](double f, double side) {
                return Vec2{sp.x + c * f - s * side, sp.y + s * f + c * side};
            };
            for (int k = 0; k < 5; ++k) {
                irPoints[i][0][k] = at(kSideForward[k] * px, kSideSideways[k] * px);
                irPoints[i][1][k] = at(kCentreForward[k] * px, 0.0);
                irPoints[i][2][k] = at(kSideForward[k] * px, -kSideSideways[k] * px);
            }
        }
    }

    int cellCol(double x) const {
        return std::clamp(static_cast<int>(std::floor(x / kGridCell)), 0, gridCols - 1);
    }
    int cellRow(double y) const {
        return std::clamp(static_cast<int>(std::floor(y / kGridCell)), 0, gridRows - 1);
    }

    /// Calls f(index) once for each object whose cell range meets the square of half-size
    /// `reach` about (x, y).
    template <typename F>
    void forNear(double x, double y, double reach, F&& f) {
        if (++stampGen == 0) {
            std::fill(stamp.begin(), stamp.end(), 0u);
            stampGen = 1;
        }
        const int c0 = cellCol(x - reach), c1 = cellCol(x + reach);
        const int r0 = cellRow(y - reach), r1 = cellRow(y + reach);
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                const int cell = r * gridCols + c;
                for (int k = cellStart[cell]; k < cellStart[cell + 1]; ++k) {
                    const int idx = cellItems[k];
                    if (stamp[idx] == stampGen)
                        continue;
                    stamp[idx] = stampGen;
                    f(idx);
                }
            }
        }
    }

    /// Box2D manifold of obstacle `idx` against a circle of radius `radius` (m) at the
    /// robot's position; returns the separation (m) and the unit normal (obstacle -> robot), or
    /// false when they do not touch.
    bool collide(int idx, double radius, double& separation, b2Vec2& normal) const {
        const Vec2 c = rects[idx].centre();
        const b2Transform xfA(toBox(c.x - pose.x, c.y - pose.y), b2Rot(shapeAngles[idx]));
        const b2Transform xfB(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
        b2CircleShape circle;
        circle.m_p.SetZero();
        circle.m_radius = toBox(radius);
        b2Manifold m;
        b2CollidePolygonAndCircle(&m, &shapes[idx], xfA, &circle, xfB);
        if (m.pointCount == 0)
            return false;
        b2WorldManifold wm;
        wm.Initialize(&m, xfA, shapes[idx].m_radius, xfB, circle.m_radius);
        separation = fromBox(wm.separations[0]);
        normal = wm.normal;
        return true;
    }

    /// Keeps the disc inside the arena; returns true when it had to move.
    bool clampToArena() {
        const double r = params.radius;
        const double nx = std::clamp(pose.x, r, world.width - r);
        const double ny = std::clamp(pose.y, r, world.height - r);
        const bool moved = nx != pose.x || ny != pose.y;
        pose.x = nx;
        pose.y = ny;
        return moved;
    }

    /// Pushes the body out of obstacles along the contact normals; true when it ends free.
    bool resolve(int iterations) {
        const double r = params.radius;
        for (int it = 0; it < iterations; ++it) {
            bool moved = clampToArena();
            forNear(pose.x, pose.y, r + kContactGap, [&](int idx) {
                double sep = 0.0;
                b2Vec2 n;
                if (collide(idx, r, sep, n) && sep < -kPenetrationSlop) {
                    pose.x -= sep * static_cast<double>(n.x);
                    pose.y -= sep * static_cast<double>(n.y);
                    moved = true;
                }
            });
            if (!moved)
                return true;
        }
        clampToArena();
        return clearanceAt(pose.x, pose.y) >= -10.0 * kPenetrationSlop;
    }

    /// Exact (double) gap between the disc at (x, y) and everything solid.
    double clearanceAt(double x, double y) const {
        const double r = params.radius;
        double gap = std::min(std::min(x, world.width - x), std::min(y, world.height - y)) - r;
        for (const OrientedRect& rect : rects) {
            const Aabb& b = rect.bounds();
            if (b.maxX < x - r - gap || b.minX > x + r + gap || b.maxY < y - r - gap ||
                b.minY > y + r + gap) {
                continue;
            }
            gap = std::min(gap, rect.distanceTo(x, y) - r);
        }
        return gap;
    }

    int countContacts() const {
        const double r = params.radius;
        int n = 0;
        if (pose.x - r <= kContactGap)
            ++n;
        if (world.width - pose.x - r <= kContactGap)
            ++n;
        if (pose.y - r <= kContactGap)
            ++n;
        if (world.height - pose.y - r <= kContactGap)
            ++n;
        const double reach = r + kContactGap;
        const int c0 = cellCol(pose.x - reach), c1 = cellCol(pose.x + reach);
        const int r0 = cellRow(pose.y - reach), r1 = cellRow(pose.y + reach);
        // Without the mutable stamp (const): count an object in the first cell that holds it.
        for (int row = r0; row <= r1; ++row) {
            for (int col = c0; col <= c1; ++col) {
                const int cell = row * gridCols + col;
                for (int k = cellStart[cell]; k < cellStart[cell + 1]; ++k) {
                    const int idx = cellItems[k];
                    const Aabb& b = rects[idx].bounds();
                    const int firstCol = std::max(c0, cellCol(b.minX));
                    const int firstRow = std::max(r0, cellRow(b.minY));
                    if (firstCol != col || firstRow != row)
                        continue;
                    double sep = 0.0;
                    b2Vec2 nrm;
                    if (collide(idx, r + kContactGap, sep, nrm))
                        ++n;
                }
            }
        }
        return n;
    }

    /// Moves the robot to a free pose near `p`: push-out first, then a search in rings.
    void place(const Pose& p) {
        pose = p;
        if (!std::isfinite(pose.x) || !std::isfinite(pose.y)) {
            pose.x = 0.5 * world.width;
            pose.y = 0.5 * world.height;
        }
        if (!std::isfinite(pose.theta))
            pose.theta = 0.0;
        pose.theta = wrapAngle(pose.theta);
        if (resolve(64) && clearanceAt(pose.x, pose.y) >= -kPenetrationSlop)
            return;
        const Pose origin = pose;
        const double maxR = std::max(world.width, world.height);
        for (double ring = 0.005; ring <= maxR; ring += 0.005) {
            const int steps = std::max(8, static_cast<int>(2.0 * kPi * ring / 0.005));
            for (int k = 0; k < steps; ++k) {
                const double a = 2.0 * kPi * k / steps;
                pose.x = origin.x + ring * std::cos(a);
                pose.y = origin.y + ring * std::sin(a);
                clampToArena();
                if (clearanceAt(pose.x, pose.y) >= 0.0)
                    return;
            }
        }
        pose = origin;  // nowhere free: leave it where the push-out put it
    }

    double lightAt(double sx, double sy, double heading) const {
        double value = kLightDark;
        for (int li : litLamps) {
            const Vec2 lc = rects[li].centre();
            const double dx = lc.x - sx, dy = lc.y - sy;
            const double dist = std::hypot(dx, dy);
            if (dist >= kLightRange)
                continue;
            const double bearing = wrapAngle(std::atan2(dy, dx) - heading);
            if (std::abs(bearing) > kLightHalfAngle)
                continue;
            if (params.lightOcclusion && occluded(li, sx, sy, lc.x, lc.y))
                continue;
            const double d = (kLightRange - dist) / kLightRange;
            value -= std::cos(1.5 * bearing) * d * kLightGain;
        }
        return std::max(value, kLightFloor);
    }

    bool occluded(int lamp, double ax, double ay, double bx, double by) const {
        const Aabb seg{std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)};
        for (std::size_t i = 0; i < rects.size(); ++i) {
            if (static_cast<int>(i) == lamp)
                continue;
            if (!rects[i].bounds().overlaps(seg))
                continue;
            if (rects[i].intersectsSegment(ax, ay, bx, by))
                return true;
        }
        return false;
    }

    /// Nearest obstacle (m) along the unit ray from (ox, oy), up to kKheperaIIRange; the range
    /// itself when nothing is hit.
    double rayDistance(double ox, double oy, double dx, double dy) const {
        double best = kKheperaIIRange;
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
        for (const OrientedRect& rect : rects) {
            if (!rect.bounds().overlaps(ray))
                continue;
            const double t = rect.rayDistance(ox, oy, dx, dy, best);
            if (t >= 0.0 && t < best)
                best = t;
        }
        return best;
    }
};

KheperaSim::KheperaSim(const World& world, const KheperaParams& params)
    : d_(std::make_unique<Impl>()) {
    d_->world = world;
    d_->params = params;
    d_->buildSamples();
    d_->rebuild();
    d_->place(world.robotStart);
}

KheperaSim::~KheperaSim() = default;
KheperaSim::KheperaSim(const KheperaSim& o) : d_(std::make_unique<Impl>(*o.d_)) {}
KheperaSim& KheperaSim::operator=(const KheperaSim& o) {
    if (this != &o)
        *d_ = *o.d_;
    return *this;
}

void KheperaSim::setWorld(const World& world) {
    d_->world = world;
    d_->rebuild();
    d_->place(d_->pose);
}

const World& KheperaSim::world() const {
    return d_->world;
}
const KheperaParams& KheperaSim::params() const {
    return d_->params;
}

void KheperaSim::setParams(const KheperaParams& params) {
    const bool radiusChanged = params.radius != d_->params.radius;
    d_->params = params;
    if (radiusChanged)
        d_->place(d_->pose);
}

const Pose& KheperaSim::pose() const {
    return d_->pose;
}
void KheperaSim::setPose(const Pose& pose) {
    d_->place(pose);
}

double KheperaSim::clearance() const {
    return d_->clearanceAt(d_->pose.x, d_->pose.y);
}
int KheperaSim::contactCount() const {
    return d_->countContacts();
}

SensorFrame KheperaSim::sense(Rng& rng) const {
    const Impl& m = *d_;
    const KheperaParams& p = m.params;
    const double c = std::cos(m.pose.theta), s = std::sin(m.pose.theta);
    SensorFrame out;
    for (int i = 0; i < kSensorCount; ++i) {
        double value = 0.0;
        if (p.irModel == IrModel::Michel1996) {
            for (int ray = 0; ray < 3; ++ray) {
                const double* values = ray == 1 ? kCentreValue : kSideValue;
                for (int k = 0; k < 5; ++k) {
                    const Vec2& q = m.irPoints[i][ray][k];
                    if (m.raster.occupied(m.pose.x + c * q.x - s * q.y,
                                          m.pose.y + s * q.x + c * q.y)) {
                        value += values[k];
                        break;
                    }
                }
            }
            if (value < kIrNoiseThreshold) {
                value = p.sensorNoise ? static_cast<double>(rng.uniformInt(0, 6)) : 0.0;
            } else {
                if (p.sensorNoise)
                    value *= rng.uniform(0.90, 1.10);
                value = std::min(value, kIrMax);
            }
        } else {
            const SensorPose& sp = kSensorPoses[i];
            const double sx = m.pose.x + c * sp.x - s * sp.y;
            const double sy = m.pose.y + s * sp.x + c * sp.y;
            double nearest = kKheperaIIRange;
            for (int ray = -1; ray <= 1; ++ray) {
                const double a = m.pose.theta + sp.heading + ray * 15.0 * kDeg;
                nearest = std::min(nearest, m.rayDistance(sx, sy, std::cos(a), std::sin(a)));
            }
            value = kheperaIIProximity(nearest);
            if (p.sensorNoise)
                value = std::min(value * rng.uniform(0.90, 1.10), kIrMax);
        }
        out.ir[i] = value;
    }
    for (int i = 0; i < kSensorCount; ++i) {
        const SensorPose& sp = kSensorPoses[i];
        const double sx = m.pose.x + c * sp.x - s * sp.y;
        const double sy = m.pose.y + s * sp.x + c * sp.y;
        double value = m.lightAt(sx, sy, m.pose.theta + sp.heading);
        if (p.sensorNoise)
            value *= rng.uniform(0.95, 1.05);
        out.light[i] = value;
    }
    return out;
}

int KheperaSim::move(const WheelSpeeds& command, double dt, Rng& rng) {
    Impl& m = *d_;
    const KheperaParams& p = m.params;
    double v = 0.5 * (command.left + command.right);
    double w = (command.right - command.left) / p.wheelBase;
    if (p.motorNoise) {
        v *= rng.uniform(1.0 - p.translationNoise, 1.0 + p.translationNoise);
        w *= rng.uniform(1.0 - p.rotationNoise, 1.0 + p.rotationNoise);
    }
    if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(v) || !std::isfinite(w)) {
        return m.countContacts();
    }
    const double maxStep = 0.25 * p.radius;
    const int substeps = std::max(1, static_cast<int>(std::ceil(std::abs(v) * dt / maxStep)));
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k) {
        const Pose before = m.pose;
        const double th0 = m.pose.theta;
        const double dth = w * h;
        if (std::abs(dth) < 1e-12) {
            m.pose.x += v * h * std::cos(th0);
            m.pose.y += v * h * std::sin(th0);
        } else {
            const double radius = v / w;
            m.pose.x += radius * (std::sin(th0 + dth) - std::sin(th0));
            m.pose.y -= radius * (std::cos(th0 + dth) - std::cos(th0));
        }
        m.pose.theta = wrapAngle(th0 + dth);
        if (!m.resolve(kContactIterations)) {
            m.pose.x = before.x;
            m.pose.y = before.y;
        }
    }
    return m.countContacts();
}

}  // namespace arbib
