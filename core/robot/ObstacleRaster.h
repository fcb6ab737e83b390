#pragma once
// A packed bit raster of a world's obstacles at Michel's resolution (2 mm per pixel), used by the
// Michel 1996 IR model. Pixel (i, j) covers x in [i p, (i+1) p), y in [j p, (j+1) p) with
// p = pixelSize; it is set when its centre lies inside an obstacle rectangle (an obstacle smaller
// than a pixel still sets the pixel holding its centre; non-solid objects set none). Points
// outside the arena read as obstacle when the world's border is solid, as free otherwise.
// Immutable after build().
//
// build() also computes a clearance map: for every pixel, the chessboard (Chebyshev) distance in
// pixels to the nearest pixel that reads as obstacle (set pixels, and the pixels just outside
// the raster when the border is solid), saturated at kMaxClearance. Any point of a pixel whose
// clearance is D is at least (D - 1) pixel sizes (Euclidean) from every obstacle pixel, which
// lets a sensor skip sample points that cannot be in an obstacle (MichelIrSensor.cpp).
#include <cstdint>
#include <vector>

#include "world/World.h"

namespace arbib {

class ObstacleRaster {
public:
    static constexpr double kMichelPixel = 0.002;  ///< m

    ObstacleRaster() = default;
    explicit ObstacleRaster(const World& world, double pixelSize = kMichelPixel) {
        build(world, pixelSize);
    }
    void build(const World& world, double pixelSize = kMichelPixel);

    /// True when the point (world frame, m) is in an obstacle (or outside a solid border).
    bool occupied(double x, double y) const {
        const double fx = x * invPixel_, fy = y * invPixel_;
        if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_))
            return outsideIsSolid_;
        return pixel(static_cast<int>(fx), static_cast<int>(fy));
    }
    bool pixel(int col, int row) const {
        const std::uint64_t w = bits_[static_cast<std::size_t>(row) * wordsPerRow_ + (col >> 6)];
        return (w >> (col & 63)) & 1u;
    }
    /// Clearance (pixels, see the file comment) of the pixel holding (x, y) (world frame, m);
    /// 0 for points outside the raster.
    int clearanceAt(double x, double y) const {
        const double fx = x * invPixel_, fy = y * invPixel_;
        if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_))
            return 0;
        return clearance_[static_cast<std::size_t>(static_cast<int>(fy)) *
                              static_cast<std::size_t>(cols_) +
                          static_cast<std::size_t>(static_cast<int>(fx))];
    }
    /// Clearance of the pixel holding (x, y), or -1 when the point is outside the raster (then
    /// it reads as obstacle exactly when outsideIsSolid()). 0 means occupied(x, y).
    int probe(double x, double y) const {
        const double fx = x * invPixel_, fy = y * invPixel_;
        if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_))
            return -1;
        return clearance_[static_cast<std::size_t>(static_cast<int>(fy)) *
                              static_cast<std::size_t>(cols_) +
                          static_cast<std::size_t>(static_cast<int>(fx))];
    }
    bool outsideIsSolid() const { return outsideIsSolid_; }
    static constexpr int kMaxClearance = 255;
    int columns() const { return cols_; }
    int rows() const { return rows_; }
    double pixelSize() const { return pixel_; }

private:
    void set(int col, int row) {
        bits_[static_cast<std::size_t>(row) * wordsPerRow_ + (col >> 6)] |= std::uint64_t{1}
                                                                            << (col & 63);
    }

    void buildClearance();

    std::vector<std::uint64_t> bits_;
    std::vector<std::uint8_t> clearance_;
    int cols_ = 0, rows_ = 0;
    std::size_t wordsPerRow_ = 0;
    double pixel_ = kMichelPixel, invPixel_ = 1.0 / kMichelPixel;
    bool outsideIsSolid_ = true;
};

}  // namespace arbib
