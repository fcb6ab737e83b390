#pragma once
// Names the behaviour of a run from its trajectory, as the paper does by eye for Figures 3 and 7:
// wall-following, circling, stationary, phototaxis or other. The rules and thresholds are in
// docs/behaviour.md; every measure used is reported so a user can judge the call.
#include <QString>
#include <vector>

#include "sim/Simulation.h"
#include "world/World.h"

namespace arbib {

enum class Behaviour { WallFollowing, Circling, Stationary, Phototaxis, Other };
QString toString(Behaviour b);

struct BehaviourMeasures {
    double durationS = 0.0;
    double pathLengthM = 0.0;  ///< distance travelled by the centre
    double meanSpeedMps = 0.0;
    double extentM = 0.0;  ///< radius of gyration of the positions (m)
    double nearWallFraction =
        0.0;  ///< fraction of moving steps with an obstacle surface within kNearWallM of the body
    double alongWallM = 0.0;         ///< path length covered while near an obstacle
    double coverage = 0.0;           ///< fraction of the arena's 10 x 10 cells visited
    double totalTurnRad = 0.0;       ///< |sum of heading changes|
    double collisionFraction = 0.0;  ///< fraction of steps in contact
    bool hasLamps = false;
    double startLampDistanceM = 0.0;  ///< nearest lit lamp at the start
    double finalLampDistanceM = 0.0;  ///< mean over the last quarter of the run
    double minLampDistanceM = 0.0;
};

struct BehaviourReport {
    Behaviour behaviour = Behaviour::Other;
    BehaviourMeasures measures;
    QString reason;  ///< the rule that decided, in words
};

/// Thresholds of the classification rules (docs/behaviour.md).
struct BehaviourRules {
    double nearWallM = 0.035;       ///< gap between body and obstacle counted as "near a wall"
    double stationaryPathM = 0.10;  ///< less travel than this: stationary
    double stationaryExtentM = 0.03;
    double phototaxisDistanceM =
        0.15;                       ///< ends (last quarter mean) this close to a lit lamp centre
    double wallFraction = 0.45;     ///< of moving steps near a wall
    double wallAlongM = 1.0;        ///< travelled near walls
    double circlingExtentM = 0.15;  ///< radius of gyration below this while moving: circling
    double robotRadiusM = 0.0275;
};

/// Distance from point (x, y) to the nearest obstacle surface (solid walls, bricks, lamps, corks,
/// rectangles, and the arena border when solid; markers do not count); negative inside one.
double distanceToObstacles(const World& world, double x, double y);

BehaviourReport classifyBehaviour(const std::vector<StepRecord>& trace, const World& world,
                                  const BehaviourRules& rules = {});

}  // namespace arbib
