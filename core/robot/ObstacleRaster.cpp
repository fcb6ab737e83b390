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
        if (!o.solid)
            continue;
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
    buildClearance();
}

void ObstacleRaster::buildClearance() {
    // Two-pass chamfer transform with unit weights on all 8 neighbours = exact chessboard
    // distance. Seeds: obstacle pixels 0 and, with a solid border, a frame of virtual pixels
    // around the raster (free otherwise, i.e. kMaxClearance). The frame also spares the passes
    // any bounds test.
    const int cols = cols_, rows = rows_;
    const std::size_t w = static_cast<std::size_t>(cols) + 2;
    const std::uint8_t frame = outsideIsSolid_ ? 0 : kMaxClearance;
    std::vector<std::uint8_t> d(w * (static_cast<std::size_t>(rows) + 2), frame);
    for (int r = 0; r < rows; ++r) {
        std::uint8_t* row = &d[(static_cast<std::size_t>(r) + 1) * w + 1];
        for (int c = 0; c < cols; ++c) row[c] = pixel(c, r) ? 0 : kMaxClearance;
    }
    auto relax = [](std::uint8_t& v, std::uint8_t n) {
        const int candidate = n + 1;
        if (candidate < v)
            v = static_cast<std::uint8_t>(candidate);
    };
    for (std::size_t r = 1; r <= static_cast<std::size_t>(rows); ++r) {
        std::uint8_t* row = &d[r * w];
        const std::uint8_t* up = row - w;
        for (std::size_t c = 1; c <= static_cast<std::size_t>(cols); ++c) {
            const std::uint8_t n = std::min({row[c - 1], up[c - 1], up[c], up[c + 1]});
            relax(row[c], n);
        }
    }
    for (std::size_t r = static_cast<std::size_t>(rows); r >= 1; --r) {
        std::uint8_t* row = &d[r * w];
        const std::uint8_t* down = row + w;
        for (std::size_t c = static_cast<std::size_t>(cols); c >= 1; --c) {
            const std::uint8_t n = std::min({row[c + 1], down[c + 1], down[c], down[c - 1]});
            relax(row[c], n);
        }
    }
    clearance_.resize(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
        std::copy_n(&d[(static_cast<std::size_t>(r) + 1) * w + 1], cols,
                    &clearance_[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols)]);
    }
}

}  // namespace arbib
