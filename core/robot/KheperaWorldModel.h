#pragma once
// The compiled world of the simulated Khepera: everything derived from the World alone
// (docs/performance.md), built once by compileKheperaWorld() and then shared read-only by every
// KheperaSim of that world, in any number of threads.
#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/BoxScale.h"
#include "robot/ObstacleRaster.h"
#include "world/RectGeometry.h"
#include "world/World.h"

namespace arbib {

/// The world as the simulated robot sees it (immutable after construction):
/// - `raster`: the solid objects at 2 mm per pixel with its clearance map (Michel 1996 IR),
/// - `rects`: the exact rectangle of each solid object (m, world frame),
/// - `shapes`, `shapeAngles`: the same as Box2D polygons about their own centre (Box2D units,
///   BoxScale.h) and their angles (rad), for the contact manifolds,
/// - `litLamps`: the lit lamps, solid or not, in the order of the world's objects (light model),
/// - a uniform grid of kGridCell (0.1 m) cells over the arena as the contacts' broad phase: the
///   rects whose bounding box meets cell (col, row) are
///   cellItems[cellStart[k] .. cellStart[k + 1]) with k = row * gridCols + col (CSR layout).
/// Building one costs about a millisecond for a 1 m arena.
class KheperaWorldModel {
public:
    /// Broad-phase cell size (m).
    static constexpr double kGridCell = 0.1;

    explicit KheperaWorldModel(const World& w);

    /// Grid column / row of a world coordinate (m), clamped to the grid.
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

}  // namespace arbib
