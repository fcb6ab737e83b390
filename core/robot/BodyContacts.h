#pragma once
// The body of the simulated Khepera against the compiled world: exact contact geometry of the
// disc (radius r, m) with every solid rectangle and the four arena sides, and the per-robot
// scratch that makes it cheap (docs/robot-model.md, "Contacts"; docs/performance.md).
#include <cmath>
#include <vector>

#include "robot/BoxScale.h"
#include "robot/KheperaWorldModel.h"
#include "robot/RobotFrame.h"
#include "types/Pose.h"

namespace arbib {

/// Contact geometry of one robot's body, a disc of radius r (m) centred on the pose, against a
/// KheperaWorldModel. Overlap is exact: Box2D 2.4's b2CollidePolygonAndCircle + b2WorldManifold
/// (without a b2World; shapes placed relative to the body so float rounding stays < 1e-7 m)
/// give the separation s (m, < 0 when overlapping) and the unit normal n (obstacle -> body).
///
/// resolve() is also the Slide contact model: the body is pushed out by -s along n,
/// x -= s n_x, y -= s n_y, for every obstacle deeper than kPenetrationSlop, the arena clamped
/// first, up to `iterations` passes.
///
/// Owns per-robot scratch only: the broad-phase visit stamps and a free-space certificate (from
/// (certX, certY) every obstacle box and the arena's edge is more than certGap away, Chebyshev,
/// so at (x, y) everything is more than certGap - |x - certX| - |y - certY| away; while that
/// exceeds the contact reach, the contact tests are skipped, their result being known).
/// Allocates nothing after reset(); calls nothing virtual. Copyable with its robot.
class BodyContacts {
public:
    /// Penetration (m) below which contacts are left alone; far under the 0.1 mm guarantee.
    static constexpr double kPenetrationSlop = 1e-6;
    /// A body within this gap (m) of an obstacle counts as touching it.
    static constexpr double kContactGap = 1e-5;
    /// Push-out passes per substep of move().
    static constexpr int kContactIterations = 8;

    /// One overlap of the body with an obstacle or an arena side: the unit normal from the
    /// obstacle to the body and the separation (m, negative).
    struct Touch {
        double nx = 0.0, ny = 0.0, separation = 0.0;
    };

    /// Starts over in world `w`: sizes the stamps for its obstacles, drops the certificate.
    void reset(const KheperaWorldModel& w);

    /// Keeps the disc inside the arena; returns true when it had to move.
    static bool clampToArena(const World& w, double r, Pose& pose);

    /// Pushes the body out of obstacles along the contact normals (see the class comment);
    /// true when it ends free.
    bool resolve(const KheperaWorldModel& w, double r, Pose& pose, int iterations);

    /// Counts what the body overlaps by more than the slop at `pose` (arena sides included,
    /// whether or not the border is solid, as clampToArena() treats them) and gives the deepest
    /// overlap in `deepest`. Allocates nothing.
    int overlaps(const KheperaWorldModel& w, double r, const Pose& pose, Touch& deepest);

    /// Exact (double) gap (m) between the disc at (x, y) and everything solid; negative when
    /// overlapping.
    static double clearanceAt(const KheperaWorldModel& w, double r, double x, double y);

    /// Obstacles and arena sides within kContactGap of the body at `pose`.
    int countContacts(const KheperaWorldModel& w, double r, const Pose& pose) const;

    /// Moves the body to a free pose near `p`: push-out first, then a search in rings of 5 mm.
    void place(const KheperaWorldModel& w, double r, Pose& pose, const Pose& p);

private:
    /// Lower bound (m) on the Chebyshev distance from `pose` to every obstacle box and to the
    /// arena's edge, from the certificate.
    double certifiedGap(const Pose& pose) const {
        return certGap_ - (std::abs(pose.x - certX_) + std::abs(pose.y - certY_));
    }
    /// True when no obstacle box and no arena side can be within `reach` (m) of the centre.
    bool certainlyClear(const Pose& pose, double reach) const {
        return certifiedGap(pose) > reach + robotframe::kSkipMargin;
    }
    /// Renews the certificate at `pose` when it was made more than 1 mm away.
    void renewCertificate(const KheperaWorldModel& w, const Pose& pose);
    /// Calls f(index) once for each object whose cell range meets the square of half-size
    /// `reach` about (x, y).
    template <typename F>
    void forNear(const KheperaWorldModel& w, double x, double y, double reach, F&& f);
    /// True when obstacle `idx` is certainly farther than `radius` (m) from the centre: its
    /// bounding box is, with a margin that covers Box2D's float rounding. A cheap test that lets
    /// collide() be skipped without changing any result.
    static bool certainlyApart(const KheperaWorldModel& w, const Pose& pose, int idx,
                               double radius) {
        const Aabb& b = w.rects[idx].bounds();
        const double reach = radius + robotframe::kSkipMargin;
        return b.minX - pose.x > reach || pose.x - b.maxX > reach || b.minY - pose.y > reach ||
               pose.y - b.maxY > reach;
    }
    /// Box2D manifold of obstacle `idx` against a circle of radius `radius` (m) at the centre;
    /// returns the separation (m) and the unit normal (obstacle -> body), or false when they do
    /// not touch.
    static bool collide(const KheperaWorldModel& w, const Pose& pose, int idx, double radius,
                        double& separation, b2Vec2& normal);

    std::vector<unsigned> stamp_;
    unsigned stampGen_ = 0;
    double certX_ = 0.0, certY_ = 0.0;
    double certGap_ = -1.0;
};

}  // namespace arbib
