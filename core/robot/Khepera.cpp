#include "robot/Khepera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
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
    // remainder(a, 2 pi) returns a itself whenever |a| <= pi (the nearest multiple is 0, and pi
    // is exactly half the double 2 pi), so only the rare wrap pays for the library call.
    if (std::abs(a) <= kPi)
        return a;
    return std::remainder(a, 2.0 * kPi);
}

/// The point (ox, oy) + rotation(c, s) (qx, qy), written once so that every caller rounds alike.
inline double rotatedX(double ox, double c, double s, double qx, double qy) {
    return ox + c * qx - s * qy;
}
inline double rotatedY(double oy, double c, double s, double qx, double qy) {
    return oy + s * qx + c * qy;
}

/// Margin (m) on every conservative skip test: far above the rounding of the positions
/// (< 1e-15 m) and of Box2D's float arithmetic (< 1e-7 m at our scale).
constexpr double kSkipMargin = 1e-5;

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

/// Everything derived from the world alone (docs/performance.md): built once, then shared
/// read-only by every KheperaSim of that world, in any number of threads.
class KheperaWorldModel {
public:
    explicit KheperaWorldModel(const World& w) : world(w) {
        raster.build(world);  // of the solid objects only
        for (const WorldObject& o : world.objects) {
            const bool lit = o.kind == ObjectKind::Lamp && o.lampOn;
            if (!o.solid) {  // a marker: no obstacle, but a lit lamp still shines
                if (lit)
                    litLamps.push_back({{o.x, o.y}, -1, 0.5 * std::hypot(o.length, o.width)});
                continue;
            }
            rects.emplace_back(o);
            b2PolygonShape s;
            s.SetAsBox(toBox(0.5 * o.length), toBox(0.5 * o.width));
            s.m_radius = 0.0f;
            shapes.push_back(s);
            shapeAngles.push_back(static_cast<float>(o.angle));
            if (lit)
                litLamps.push_back(
                    {rects.back().centre(), static_cast<int>(rects.size()) - 1, 0.0});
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
        allIndices.resize(rects.size());
        std::iota(allIndices.begin(), allIndices.end(), 0);
        cellStart.assign(cells.size() + 1, 0);
        for (std::size_t k = 0; k < cells.size(); ++k) {
            cellItems.insert(cellItems.end(), cells[k].begin(), cells[k].end());
            cellStart[k + 1] = static_cast<int>(cellItems.size());
        }
    }

    int cellCol(double x) const {
        return std::clamp(static_cast<int>(std::floor(x / kGridCell)), 0, gridCols - 1);
    }
    int cellRow(double y) const {
        return std::clamp(static_cast<int>(std::floor(y / kGridCell)), 0, gridRows - 1);
    }

    /// A lit lamp: its centre, its index in rects (-1 when not solid) and, when not solid, the
    /// radius (m) of its circumscribed circle, within which nothing shadows it.
    struct LitLamp {
        Vec2 centre;
        int rect;
        double ownReach;
    };

    World world;
    ObstacleRaster raster;
    std::vector<OrientedRect> rects;     // one per solid world object
    std::vector<b2PolygonShape> shapes;  // the same, in Box2D units about their own centre
    std::vector<float> shapeAngles;
    std::vector<LitLamp> litLamps;  // in the order of the world's objects
    // Uniform-grid broad phase over the arena (CSR layout).
    int gridCols = 1, gridRows = 1;
    std::vector<int> cellStart, cellItems;
    std::vector<int> allIndices;  // 0 .. rects.size() - 1
};

std::shared_ptr<const KheperaWorldModel> compileKheperaWorld(const World& world) {
    return std::make_shared<const KheperaWorldModel>(world);
}

const World& worldOf(const KheperaWorldModel& model) {
    return model.world;
}

namespace {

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

struct KheperaSim::Impl {
    std::shared_ptr<const KheperaWorldModel> model;
    KheperaParams params;
    Pose pose;

    // Broad-phase visit stamps (per robot: scratch of forNear()).
    std::vector<unsigned> stamp;
    unsigned stampGen = 0;

    // cos and sin of the heading trigTheta, left by move() for the next sense() and move().
    // Matched by bit pattern (cos/sin of -0.0 and +0.0 differ in the sign of the sine).
    double trigTheta = std::numeric_limits<double>::quiet_NaN();
    double cosTheta = 1.0, sinTheta = 0.0;

    // The Michel sums (before noise) of the last sense() through a non-const robot, and the
    // pose (bit patterns) they were computed at: a robot that did not move reads the same.
    bool michelValid = false;
    std::uint64_t michelPose[3] = {0, 0, 0};
    std::array<double, kSensorCount> michelCache{};

    // Free-space certificate: from (certX, certY) every obstacle box is more than certGap away
    // (Chebyshev) and so is the arena's edge, so at a pose (x, y) everything is more than
    // certGap - |x - certX| - |y - certY| away. While that exceeds the contact reach, no
    // obstacle can touch the body and the contact tests are skipped (their result is known).
    double certX = 0.0, certY = 0.0;
    double certGap = -1.0;

    /// The last move() hit something (KSim's BUMP; see KheperaSim::bumped()).
    bool bumped = false;

    void setModel(std::shared_ptr<const KheperaWorldModel> m) {
        model = std::move(m);
        stamp.assign(model->rects.size(), 0);
        stampGen = 0;
        certGap = -1.0;
        michelValid = false;
    }

    /// Lower bound (m) on the Chebyshev distance from the robot's centre to every obstacle box
    /// and to the arena's edge, from the certificate.
    double certifiedGap() const {
        return certGap - (std::abs(pose.x - certX) + std::abs(pose.y - certY));
    }

    /// Renews the certificate at the current pose when it was made more than 1 mm away.
    void renewCertificate() {
        if (certGap >= 0.0 && std::abs(pose.x - certX) + std::abs(pose.y - certY) < 0.001)
            return;
        // Objects outside the grid cells of the square of half-size kWindow are farther than
        // kWindow (Chebyshev): the window's objects and the edge decide the rest.
        constexpr double kWindow = kGridCell;
        const World& w = world();
        double gap = std::min({kWindow, pose.x, w.width - pose.x, pose.y, w.height - pose.y});
        forNear(pose.x, pose.y, kWindow, [&](int idx) {
            const Aabb& b = model->rects[idx].bounds();
            const double gx = std::max(b.minX - pose.x, pose.x - b.maxX);
            const double gy = std::max(b.minY - pose.y, pose.y - b.maxY);
            gap = std::min(gap, std::max(gx, gy));
        });
        certX = pose.x;
        certY = pose.y;
        certGap = std::max(gap, 0.0);
    }

    /// True when no obstacle box and no arena side can be within `reach` (m) of the centre.
    bool certainlyClear(double reach) const { return certifiedGap() > reach + kSkipMargin; }

    const World& world() const { return model->world; }

    /// cos and sin of `theta`: the remembered pair when it is this heading's. Read-only, so
    /// sense() stays safe to call from several threads at once.
    void trig(double theta, double& c, double& s) const {
        if (std::memcmp(&theta, &trigTheta, sizeof theta) == 0) {
            c = cosTheta;
            s = sinTheta;
        } else {
            c = std::cos(theta);
            s = std::sin(theta);
        }
    }
    void rememberTrig(double theta, double c, double s) {
        trigTheta = theta;
        cosTheta = c;
        sinTheta = s;
    }

    /// Calls f(index) once for each object whose cell range meets the square of half-size
    /// `reach` about (x, y).
    template <typename F>
    void forNear(double x, double y, double reach, F&& f) {
        const KheperaWorldModel& w = *model;
        if (++stampGen == 0) {
            std::fill(stamp.begin(), stamp.end(), 0u);
            stampGen = 1;
        }
        const int c0 = w.cellCol(x - reach), c1 = w.cellCol(x + reach);
        const int r0 = w.cellRow(y - reach), r1 = w.cellRow(y + reach);
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                const int cell = r * w.gridCols + c;
                for (int k = w.cellStart[cell]; k < w.cellStart[cell + 1]; ++k) {
                    const int idx = w.cellItems[k];
                    if (stamp[idx] == stampGen)
                        continue;
                    stamp[idx] = stampGen;
                    f(idx);
                }
            }
        }
    }

    /// True when obstacle `idx` is certainly farther than `radius` (m) from the robot's centre:
    /// its bounding box is, with a margin that covers Box2D's float rounding. A cheap test that
    /// lets collide() be skipped without changing any result.
    bool certainlyApart(int idx, double radius) const {
        const Aabb& b = model->rects[idx].bounds();
        const double reach = radius + kSkipMargin;
        return b.minX - pose.x > reach || pose.x - b.maxX > reach || b.minY - pose.y > reach ||
               pose.y - b.maxY > reach;
    }

    /// Box2D manifold of obstacle `idx` against a circle of radius `radius` (m) at the
    /// robot's position; returns the separation (m) and the unit normal (obstacle -> robot), or
    /// false when they do not touch.
    bool collide(int idx, double radius, double& separation, b2Vec2& normal) const {
        const KheperaWorldModel& w = *model;
        const Vec2 c = w.rects[idx].centre();
        const b2Transform xfA(toBox(c.x - pose.x, c.y - pose.y), b2Rot(w.shapeAngles[idx]));
        const b2Transform xfB(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
        b2CircleShape circle;
        circle.m_p.SetZero();
        circle.m_radius = toBox(radius);
        b2Manifold m;
        b2CollidePolygonAndCircle(&m, &w.shapes[idx], xfA, &circle, xfB);
        if (m.pointCount == 0)
            return false;
        b2WorldManifold wm;
        wm.Initialize(&m, xfA, w.shapes[idx].m_radius, xfB, circle.m_radius);
        separation = fromBox(wm.separations[0]);
        normal = wm.normal;
        return true;
    }

    /// Keeps the disc inside the arena; returns true when it had to move.
    bool clampToArena() {
        const double r = params.radius;
        const double nx = std::clamp(pose.x, r, world().width - r);
        const double ny = std::clamp(pose.y, r, world().height - r);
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
            renewCertificate();
            if (!moved && certainlyClear(r + kContactGap))
                return true;  // every object below would be certainlyApart()
            forNear(pose.x, pose.y, r + kContactGap, [&](int idx) {
                // Apart means no manifold or a positive separation: nothing to push.
                if (certainlyApart(idx, r))
                    return;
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

    /// One overlap of the body with an obstacle or an arena side: the unit normal from the
    /// obstacle to the body and the separation (m, negative).
    struct Touch {
        double nx = 0.0, ny = 0.0, separation = 0.0;
    };

    /// Counts what the body overlaps by more than the slop at the current pose (arena sides
    /// included, whether or not the border is solid, as clampToArena() treats them) and gives
    /// the deepest overlap in `deepest`. Allocates nothing.
    int overlaps(Touch& deepest) {
        const double r = params.radius;
        const World& w = world();
        int n = 0;
        auto take = [&](double nx, double ny, double sep) {
            if (!(sep < -kPenetrationSlop))
                return;
            if (n == 0 || sep < deepest.separation)
                deepest = {nx, ny, sep};
            ++n;
        };
        take(1.0, 0.0, pose.x - r);
        take(-1.0, 0.0, w.width - pose.x - r);
        take(0.0, 1.0, pose.y - r);
        take(0.0, -1.0, w.height - pose.y - r);
        renewCertificate();
        if (certainlyClear(r + kContactGap))
            return n;
        forNear(pose.x, pose.y, r + kContactGap, [&](int idx) {
            if (certainlyApart(idx, r))
                return;
            double sep = 0.0;
            b2Vec2 nrm;
            if (collide(idx, r, sep, nrm))
                take(static_cast<double>(nrm.x), static_cast<double>(nrm.y), sep);
        });
        return n;
    }

    /// KSim's rule for a step from `start` that hit `touch` (ContactModel::KSim): front or
    /// back cancels the step, a side hit keeps the new heading `newTheta` and puts the body
    /// ksimPushBack away from the obstacle, back where it started the step.
    void ksimBump(const Pose& start, double newTheta, const Touch& touch) {
        const double c = std::cos(newTheta), s = std::sin(newTheta);
        // The hit lies towards -normal; its angle from the heading axis decides the class.
        const double along = -(touch.nx * c + touch.ny * s);
        if (std::abs(along) >= std::cos(params.ksimFrontHalfAngle)) {
            pose = start;
            return;
        }
        pose.x = start.x + params.ksimPushBack * touch.nx;
        pose.y = start.y + params.ksimPushBack * touch.ny;
        pose.theta = newTheta;
        Touch other;
        if (overlaps(other) > 0 && !resolve(kContactIterations)) {
            pose.x = start.x;
            pose.y = start.y;
        }
    }

    /// Coulomb friction for a substep that started at `before` (ContactModel::Friction): for
    /// each obstacle overlapped (deepest first, at most four passes) the body is moved back out
    /// along the contact normal by its penetration, which is the part of the displacement the
    /// contact stops, and the displacement along the obstacle is shortened by
    /// frictionCoefficient times that part. What overlap remains is left to resolve().
    void applyFriction(const Pose& before) {
        for (int pass = 0; pass < 4; ++pass) {
            Touch t;
            if (overlaps(t) == 0)
                return;
            const double dx = pose.x - before.x, dy = pose.y - before.y;
            const double into = dx * t.nx + dy * t.ny;
            if (!(into < 0.0))
                return;
            const double stopped = std::min(-t.separation, -into);
            const double tx = dx - into * t.nx, ty = dy - into * t.ny;
            const double slide = std::hypot(tx, ty);
            const double kept =
                slide > 0.0 ? std::max(0.0, slide - params.frictionCoefficient * stopped) / slide
                            : 0.0;
            const double normal = into + stopped;  // what remains of the approach
            pose.x = before.x + tx * kept + normal * t.nx;
            pose.y = before.y + ty * kept + normal * t.ny;
        }
    }

    /// Exact (double) gap between the disc at (x, y) and everything solid.
    double clearanceAt(double x, double y) const {
        const double r = params.radius;
        const World& w = world();
        double gap = std::min(std::min(x, w.width - x), std::min(y, w.height - y)) - r;
        for (const OrientedRect& rect : model->rects) {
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
        const KheperaWorldModel& w = *model;
        const double r = params.radius;
        if (certainlyClear(r + kContactGap))
            return 0;  // no side within reach, every object certainlyApart()
        int n = 0;
        if (pose.x - r <= kContactGap)
            ++n;
        if (world().width - pose.x - r <= kContactGap)
            ++n;
        if (pose.y - r <= kContactGap)
            ++n;
        if (world().height - pose.y - r <= kContactGap)
            ++n;
        const double reach = r + kContactGap;
        const int c0 = w.cellCol(pose.x - reach), c1 = w.cellCol(pose.x + reach);
        const int r0 = w.cellRow(pose.y - reach), r1 = w.cellRow(pose.y + reach);
        // Without the mutable stamp (const): count an object in the first cell that holds it.
        for (int row = r0; row <= r1; ++row) {
            for (int col = c0; col <= c1; ++col) {
                const int cell = row * w.gridCols + col;
                for (int k = w.cellStart[cell]; k < w.cellStart[cell + 1]; ++k) {
                    const int idx = w.cellItems[k];
                    if (certainlyApart(idx, reach))
                        continue;
                    const Aabb& b = w.rects[idx].bounds();
                    const int firstCol = std::max(c0, w.cellCol(b.minX));
                    const int firstRow = std::max(r0, w.cellRow(b.minY));
                    if (firstCol != col || firstRow != row)
                        continue;
                    double sep = 0.0;
                    b2Vec2 nrm;
                    if (collide(idx, reach, sep, nrm))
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
            pose.x = 0.5 * world().width;
            pose.y = 0.5 * world().height;
        }
        if (!std::isfinite(pose.theta))
            pose.theta = 0.0;
        pose.theta = wrapAngle(pose.theta);
        if (resolve(64) && clearanceAt(pose.x, pose.y) >= -kPenetrationSlop)
            return;
        const Pose origin = pose;
        const double maxR = std::max(world().width, world().height);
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

    /// The eight Michel sums at the current pose (heading cos c, sin s). The same clearance
    /// test as michelSum()'s, once for all sensors first: in open floor the 120 sample points
    /// are all clear and no sensor needs a look.
    void michelSums(double c, double s, std::array<double, kSensorCount>& out) const {
        const bool allClear =
            (model->raster.clearanceAt(pose.x, pose.y) - 1) * model->raster.pixelSize() >
            michelSamples().reach + kSkipMargin;
        for (int i = 0; i < kSensorCount; ++i)
            out[static_cast<std::size_t>(i)] = allClear ? 0.0 : michelSum(i, c, s);
    }

    /// Michel 1996 raw sum S of sensor i (before noise) with the heading's cos c and sin s.
    double michelSum(int i, double c, double s) const {
        const MichelSamples& ms = michelSamples();
        const ObstacleRaster& raster = model->raster;
        // If the disc holding the 15 points is clear of every obstacle pixel, so is each point:
        // S = 0 without looking (ObstacleRaster.h states the bound).
        const Vec2& k0 = ms.centre[i];
        const int clear = raster.clearanceAt(rotatedX(pose.x, c, s, k0.x, k0.y),
                                             rotatedY(pose.y, c, s, k0.x, k0.y));
        if ((clear - 1) * raster.pixelSize() > ms.radius[i] + kSkipMargin)
            return 0.0;
        // Each ray: its first point in an obstacle counts. A free point's clearance also
        // clears the points of the ray near it, which are then not looked at.
        double value = 0.0;
        for (int ray = 0; ray < 3; ++ray) {
            const double* values = ray == 1 ? kCentreValue : kSideValue;
            for (int k = 0; k < 5;) {
                const Vec2& q = ms.points[i][ray][k];
                const int d = raster.probe(rotatedX(pose.x, c, s, q.x, q.y),
                                           rotatedY(pose.y, c, s, q.x, q.y));
                if (d == 0 || (d < 0 && raster.outsideIsSolid())) {
                    value += values[k];
                    break;
                }
                k = d < 0 ? k + 1 : ms.skip[ray][k][d];
            }
        }
        return value;
    }

    double lightAt(double sx, double sy, double heading) const {
        double value = kLightDark;
        for (const KheperaWorldModel::LitLamp& lamp : model->litLamps) {
            const Vec2 lc = lamp.centre;
            const double dx = lc.x - sx, dy = lc.y - sy;
            // hypot(dx, dy) >= kLightRange for certain: skip the lamp before paying for hypot.
            const double far = kLightRange * (1.0 + 1e-9);
            if (std::abs(dx) >= far || std::abs(dy) >= far || dx * dx + dy * dy >= far * far)
                continue;
            const double dist = std::hypot(dx, dy);
            if (dist >= kLightRange)
                continue;
            const double bearing = wrapAngle(std::atan2(dy, dx) - heading);
            if (std::abs(bearing) > kLightHalfAngle)
                continue;
            if (params.lightOcclusion && occluded(lamp, sx, sy, dist))
                continue;
            const double d = (kLightRange - dist) / kLightRange;
            value -= std::cos(1.5 * bearing) * d * kLightGain;
        }
        return std::max(value, kLightFloor);
    }

    /// True when a solid object other than the lamp meets the segment from the sensor (ax, ay),
    /// `dist` away, to the lamp's centre. For a non-solid lamp the segment stops at its
    /// circumscribed circle: the pixels that draw a lamp in a Michel world do not shadow it.
    bool occluded(const KheperaWorldModel::LitLamp& lamp, double ax, double ay, double dist) const {
        double bx = lamp.centre.x, by = lamp.centre.y;
        if (lamp.rect < 0) {
            if (dist <= lamp.ownReach)
                return false;
            const double keep = 1.0 - lamp.ownReach / dist;
            bx = ax + keep * (bx - ax);
            by = ay + keep * (by - ay);
        }
        const Aabb seg{std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)};
        const std::vector<OrientedRect>& rects = model->rects;
        for (std::size_t i = 0; i < rects.size(); ++i) {
            if (static_cast<int>(i) == lamp.rect)
                continue;
            if (!rects[i].bounds().overlaps(seg))
                continue;
            if (rects[i].intersectsSegment(ax, ay, bx, by))
                return true;
        }
        return false;
    }

    /// Nearest obstacle (m) along the unit ray from (ox, oy), up to kKheperaIIRange; the range
    /// itself when nothing is hit. `near` holds the obstacles that can be within range of the
    /// sensor (a superset of those whose box meets the ray's box; the result is the minimum
    /// over them, so their order does not matter).
    double rayDistance(double ox, double oy, double dx, double dy, const int* near,
                       int nearCount) const {
        double best = kKheperaIIRange;
        const World& w = world();
        if (w.solidBorder) {
            if (dx > 0.0)
                best = std::min(best, (w.width - ox) / dx);
            if (dx < 0.0)
                best = std::min(best, -ox / dx);
            if (dy > 0.0)
                best = std::min(best, (w.height - oy) / dy);
            if (dy < 0.0)
                best = std::min(best, -oy / dy);
            best = std::max(best, 0.0);
        }
        const double ex = ox + dx * best, ey = oy + dy * best;
        const Aabb ray{std::min(ox, ex), std::min(oy, ey), std::max(ox, ex), std::max(oy, ey)};
        for (int k = 0; k < nearCount; ++k) {
            const OrientedRect& rect = model->rects[static_cast<std::size_t>(near[k])];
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
    : KheperaSim(compileKheperaWorld(world), params) {}

KheperaSim::KheperaSim(std::shared_ptr<const KheperaWorldModel> world, const KheperaParams& params)
    : d_(std::make_unique<Impl>()) {
    d_->params = params;
    d_->setModel(std::move(world));
    d_->place(d_->world().robotStart);
}

KheperaSim::~KheperaSim() = default;
KheperaSim::KheperaSim(const KheperaSim& o) : d_(std::make_unique<Impl>(*o.d_)) {}
KheperaSim& KheperaSim::operator=(const KheperaSim& o) {
    if (this != &o)
        *d_ = *o.d_;
    return *this;
}

void KheperaSim::setWorld(const World& world) {
    d_->setModel(compileKheperaWorld(world));
    d_->place(d_->pose);
}

const World& KheperaSim::world() const {
    return d_->world();
}
const std::shared_ptr<const KheperaWorldModel>& KheperaSim::worldModel() const {
    return d_->model;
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
    return senseWith(*d_, rng, nullptr);
}

SensorFrame KheperaSim::sense(Rng& rng) {
    Impl& m = *d_;
    if (m.params.irModel != IrModel::Michel1996)
        return senseWith(m, rng, nullptr);
    std::uint64_t pose[3];
    std::memcpy(&pose[0], &m.pose.x, sizeof(double));
    std::memcpy(&pose[1], &m.pose.y, sizeof(double));
    std::memcpy(&pose[2], &m.pose.theta, sizeof(double));
    if (!m.michelValid || pose[0] != m.michelPose[0] || pose[1] != m.michelPose[1] ||
        pose[2] != m.michelPose[2]) {
        double c = 1.0, s = 0.0;
        m.trig(m.pose.theta, c, s);
        m.michelSums(c, s, m.michelCache);
        std::copy(pose, pose + 3, m.michelPose);
        m.michelValid = true;
    }
    return senseWith(m, rng, &m.michelCache);
}

SensorFrame KheperaSim::senseWith(const Impl& m, Rng& rng,
                                  const std::array<double, kSensorCount>* sums) {
    const KheperaParams& p = m.params;
    double c = 1.0, s = 0.0;
    m.trig(m.pose.theta, c, s);
    SensorFrame out;
    if (p.irModel == IrModel::Michel1996) {
        std::array<double, kSensorCount> computed;
        if (sums == nullptr) {
            m.michelSums(c, s, computed);
            sums = &computed;
        }
        for (int i = 0; i < kSensorCount; ++i) {
            double value = (*sums)[static_cast<std::size_t>(i)];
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
            out.ir[i] = value;
        }
    } else {
        // The obstacles whose box comes within range of any sensor: every ray's candidates.
        const KheperaWorldModel& w = *m.model;
        std::array<int, 256> nearBuf;
        const int* near = nullptr;
        int nearCount = 0;
        const double reach = p.radius + kKheperaIIRange + kSkipMargin;
        if (w.rects.size() <= nearBuf.size()) {
            for (std::size_t k = 0; k < w.rects.size(); ++k) {
                const Aabb& b = w.rects[k].bounds();
                if (b.minX - m.pose.x > reach || m.pose.x - b.maxX > reach ||
                    b.minY - m.pose.y > reach || m.pose.y - b.maxY > reach) {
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
            const double sx = rotatedX(m.pose.x, c, s, sp.x, sp.y);
            const double sy = rotatedY(m.pose.y, c, s, sp.x, sp.y);
            double nearest = kKheperaIIRange;
            for (int ray = -1; ray <= 1; ++ray) {
                const double a = m.pose.theta + sp.heading + ray * 15.0 * kDeg;
                nearest = std::min(
                    nearest, m.rayDistance(sx, sy, std::cos(a), std::sin(a), near, nearCount));
            }
            double value = kheperaIIProximity(nearest);
            if (p.sensorNoise)
                value = std::min(value * rng.uniform(0.90, 1.10), kIrMax);
            out.ir[i] = value;
        }
    }
    const bool dark = m.model->litLamps.empty();
    for (int i = 0; i < kSensorCount; ++i) {
        double value = kLightDark;  // = lightAt() without lit lamps
        if (!dark) {
            const SensorPose& sp = kSensorPoses[i];
            value = m.lightAt(rotatedX(m.pose.x, c, s, sp.x, sp.y),
                              rotatedY(m.pose.y, c, s, sp.x, sp.y), m.pose.theta + sp.heading);
        }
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
        const int n = m.countContacts();
        m.bumped = n > 0;
        return n;
    }
    const Pose start = m.pose;
    const double maxStep = 0.25 * p.radius;
    const int substeps = std::max(1, static_cast<int>(std::ceil(std::abs(v) * dt / maxStep)));
    const double h = dt / substeps;
    int hits = 0;
    Impl::Touch hit{};
    for (int k = 0; k < substeps; ++k) {
        const Pose before = m.pose;
        const double th0 = m.pose.theta;
        const double dth = w * h;
        double c0 = 1.0, s0 = 0.0;
        m.trig(th0, c0, s0);
        if (std::abs(dth) < 1e-12) {
            m.pose.x += v * h * c0;
            m.pose.y += v * h * s0;
        } else {
            const double radius = v / w;
            const double th1 = th0 + dth;
            const double s1 = std::sin(th1), c1 = std::cos(th1);
            m.pose.x += radius * (s1 - s0);
            m.pose.y -= radius * (c1 - c0);
            // The next heading is th1 itself unless it wraps: keep its cos and sin.
            m.rememberTrig(th1, c1, s1);
        }
        m.pose.theta = wrapAngle(th0 + dth);
        if (p.contact == ContactModel::KSim) {
            hits = m.overlaps(hit);
            if (hits > 0)
                break;
            continue;
        }
        if (p.contact == ContactModel::Friction)
            m.applyFriction(before);
        if (!m.resolve(kContactIterations)) {
            m.pose.x = before.x;
            m.pose.y = before.y;
        }
    }
    if (p.contact != ContactModel::KSim) {
        const int n = m.countContacts();
        m.bumped = n > 0;
        return n;
    }
    if (hits > 0)
        m.ksimBump(start, wrapAngle(start.theta + w * dt), hit);
    m.bumped = hits > 0;
    return hits;
}

bool KheperaSim::bumped() const {
    return d_->bumped;
}

const char* toString(ContactModel model) {
    switch (model) {
        case ContactModel::KSim:
            return "ksim";
        case ContactModel::Friction:
            return "friction";
        case ContactModel::Slide:
            return "slide";
    }
    return "ksim";
}

bool contactModelFromString(const char* name, ContactModel& out) {
    for (ContactModel m : {ContactModel::KSim, ContactModel::Friction, ContactModel::Slide}) {
        if (std::strcmp(name, toString(m)) == 0) {
            out = m;
            return true;
        }
    }
    return false;
}

}  // namespace arbib
