#include "robot/KheperaWorldModel.h"

#include <memory>
#include <numeric>

#include "robot/Khepera.h"

namespace arbib {

KheperaWorldModel::KheperaWorldModel(const World& w) : world(w) {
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
            litLamps.push_back({rects.back().centre(), static_cast<int>(rects.size()) - 1, 0.0});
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
                cells[static_cast<std::size_t>(r * gridCols + c)].push_back(static_cast<int>(i));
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

std::shared_ptr<const KheperaWorldModel> compileKheperaWorld(const World& world) {
    return std::make_shared<const KheperaWorldModel>(world);
}

const World& worldOf(const KheperaWorldModel& model) {
    return model.world;
}

}  // namespace arbib
