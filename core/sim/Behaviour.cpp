#include "sim/Behaviour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace arbib {

QString toString(Behaviour b) {
    switch (b) {
        case Behaviour::WallFollowing:
            return QStringLiteral("wall-following");
        case Behaviour::Circling:
            return QStringLiteral("circling");
        case Behaviour::Stationary:
            return QStringLiteral("stationary");
        case Behaviour::Phototaxis:
            return QStringLiteral("phototaxis");
        case Behaviour::Other:
            break;
    }
    return QStringLiteral("other");
}

namespace {
/// Signed distance from a point to an oriented rectangle (negative inside).
double rectDistance(const WorldObject& o, double x, double y) {
    const double c = std::cos(o.angle), s = std::sin(o.angle);
    const double dx = x - o.x, dy = y - o.y;
    const double lx = std::abs(c * dx + s * dy) - o.length / 2;
    const double ly = std::abs(-s * dx + c * dy) - o.width / 2;
    const double ox = std::max(lx, 0.0), oy = std::max(ly, 0.0);
    const double outside = std::hypot(ox, oy);
    const double inside = std::min(std::max(lx, ly), 0.0);
    return outside + inside;
}

double wrapAngle(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a < -M_PI) a += 2 * M_PI;
    return a;
}
}  // namespace

double distanceToObstacles(const World& world, double x, double y) {
    double d = std::numeric_limits<double>::infinity();
    for (const WorldObject& o : world.objects) {
        if (o.solid)
            d = std::min(d, rectDistance(o, x, y));
    }
    if (world.solidBorder) {
        d = std::min({d, x, y, world.width - x, world.height - y});
    }
    return d;
}

BehaviourReport classifyBehaviour(const std::vector<StepRecord>& trace, const World& world,
                                  const BehaviourRules& rules) {
    BehaviourReport rep;
    BehaviourMeasures& m = rep.measures;
    if (trace.size() < 2) {
        rep.behaviour = Behaviour::Stationary;
        rep.reason = QStringLiteral("fewer than two steps");
        return rep;
    }
    const std::size_t n = trace.size();
    m.durationS = trace.back().timeS - trace.front().timeS;

    std::vector<const WorldObject*> lamps;
    for (const WorldObject& o : world.objects) {
        if (o.kind == ObjectKind::Lamp && o.lampOn)
            lamps.push_back(&o);
    }
    m.hasLamps = !lamps.empty();
    auto lampDistance = [&](const Pose& p) {
        double best = std::numeric_limits<double>::infinity();
        for (const WorldObject* l : lamps)
            best = std::min(best, std::hypot(p.x - l->x, p.y - l->y));
        return best;
    };

    double sx = 0, sy = 0;
    for (const StepRecord& r : trace) {
        sx += r.pose.x;
        sy += r.pose.y;
    }
    const double cx = sx / static_cast<double>(n), cy = sy / static_cast<double>(n);
    double gyr = 0;
    std::set<int> cells;
    std::size_t moving = 0, nearMoving = 0, contact = 0;
    double turn = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Pose& p = trace[i].pose;
        gyr += (p.x - cx) * (p.x - cx) + (p.y - cy) * (p.y - cy);
        const int ix = std::clamp(static_cast<int>(p.x / world.width * 10), 0, 9);
        const int iy = std::clamp(static_cast<int>(p.y / world.height * 10), 0, 9);
        cells.insert(iy * 10 + ix);
        if (trace[i].collisions > 0)
            ++contact;
        if (i == 0)
            continue;
        const Pose& q = trace[i - 1].pose;
        const double step = std::hypot(p.x - q.x, p.y - q.y);
        m.pathLengthM += step;
        turn += wrapAngle(p.theta - q.theta);
        const double dt = trace[i].timeS - trace[i - 1].timeS;
        if (dt > 0 && step / dt > 0.005) {
            ++moving;
            const double gap = distanceToObstacles(world, p.x, p.y) - rules.robotRadiusM;
            if (gap < rules.nearWallM) {
                ++nearMoving;
                m.alongWallM += step;
            }
        }
    }
    m.extentM = std::sqrt(gyr / static_cast<double>(n));
    m.coverage = static_cast<double>(cells.size()) / 100.0;
    m.totalTurnRad = std::abs(turn);
    m.meanSpeedMps = m.durationS > 0 ? m.pathLengthM / m.durationS : 0.0;
    m.nearWallFraction =
        moving ? static_cast<double>(nearMoving) / static_cast<double>(moving) : 0.0;
    m.collisionFraction = static_cast<double>(contact) / static_cast<double>(n);
    if (m.hasLamps) {
        m.startLampDistanceM = lampDistance(trace.front().pose);
        double sum = 0;
        std::size_t cnt = 0;
        m.minLampDistanceM = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) {
            const double d = lampDistance(trace[i].pose);
            m.minLampDistanceM = std::min(m.minLampDistanceM, d);
            if (i >= n * 3 / 4) {
                sum += d;
                ++cnt;
            }
        }
        m.finalLampDistanceM = cnt ? sum / static_cast<double>(cnt) : m.startLampDistanceM;
    }

    if (m.pathLengthM < rules.stationaryPathM || m.extentM < rules.stationaryExtentM) {
        rep.behaviour = Behaviour::Stationary;
        rep.reason = QStringLiteral("travelled %1 m, extent %2 m")
                         .arg(m.pathLengthM, 0, 'f', 3)
                         .arg(m.extentM, 0, 'f', 3);
    } else if (m.hasLamps && m.finalLampDistanceM < rules.phototaxisDistanceM &&
               m.finalLampDistanceM < m.startLampDistanceM) {
        rep.behaviour = Behaviour::Phototaxis;
        rep.reason = QStringLiteral("ends %1 m from the nearest lit lamp (started %2 m away)")
                         .arg(m.finalLampDistanceM, 0, 'f', 3)
                         .arg(m.startLampDistanceM, 0, 'f', 3);
    } else if (m.extentM < rules.circlingExtentM && m.totalTurnRad > 4 * M_PI) {
        rep.behaviour = Behaviour::Circling;
        rep.reason = QStringLiteral("keeps within %1 m while turning %2 times")
                         .arg(m.extentM, 0, 'f', 3)
                         .arg(m.totalTurnRad / (2 * M_PI), 0, 'f', 1);
    } else if (m.nearWallFraction >= rules.wallFraction && m.alongWallM >= rules.wallAlongM) {
        rep.behaviour = Behaviour::WallFollowing;
        rep.reason = QStringLiteral("%1% of moving time within %2 mm of a wall, %3 m along walls")
                         .arg(100 * m.nearWallFraction, 0, 'f', 1)
                         .arg(rules.nearWallM * 1000, 0, 'f', 0)
                         .arg(m.alongWallM, 0, 'f', 2);
    } else {
        rep.behaviour = Behaviour::Other;
        rep.reason = QStringLiteral("no rule matched");
    }
    return rep;
}

}  // namespace arbib
