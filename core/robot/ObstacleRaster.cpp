#include "robot/ObstacleRaster.h"

#include <algorithm>
#include <cmath>

#include "world/RectGeometry.h"

namespace arbib {

void ObstacleRaster::build(const World& world, double pixelSize) {
    pixel_ = pixelSize;
    invPixel_ = 1.0 / pixelSize;
    cols_ = std::max(1, static_cast<int>(std::ceil(world.width * invPixel_ - 1e-9)));
    rows_ = std::max(1, static_cast<int>(std::ceil(world.height * invPixel_ - 1e-9)));
    wordsPerRow_ = static_cast<std::size_t>((cols_ + 63) / 64);
    bits_.assign(wordsPerRow_ * static_cast<std::size_t>(rows_), 0);
    outsideIsSolid_ = world.solidBorder;
    for (const WorldObject& o : world.objects) {
        const OrientedRect r(o);
        const Aabb& b = r.bounds();
        const int c0 = std::clamp(static_cast<int>(std::floor(b.minX * invPixel_)), 0, cols_ - 1);
        const int c1 = std::clamp(static_cast<int>(std::floor(b.maxX * invPixel_)), 0, cols_ - 1);
        const int r0 = std::clamp(static_cast<int>(std::floor(b.minY * invPixel_)), 0, rows_ - 1);
        const int r1 = std::clamp(static_cast<int>(std::floor(b.maxY * invPixel_)), 0, rows_ - 1);
        for (int j = r0; j <= r1; ++j) {
            const double py = (j + 0.5) * pixel_;
            for (int i = c0; i <= c1; ++i) {
                if (r.contains((i + 0.5) * pixel_, py))
                    set(i, j);
            }
        }
        const int ci = static_cast<int>(std::floor(o.x * invPixel_));
        const int cj = static_cast<int>(std::floor(o.y * invPixel_));
        if (ci >= 0 && cj >= 0 && ci < cols_ && cj < rows_)
            set(ci, cj);
    }
}

}  // namespace arbib
