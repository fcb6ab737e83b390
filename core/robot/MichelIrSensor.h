#pragma once
// The Michel 1996 IR proximity model (IrModel::Michel1996, the default; docs/robot-model.md,
// "IR proximity, Michel 1996").
#include <array>

#include "robot/KheperaParams.h"
#include "types/SensorFrame.h"
#include "util/Rng.h"

namespace arbib {

class ObstacleRaster;

/// Michel's Khepera Simulator 2.0 (1996) IR model on the 2 mm obstacle raster. Each sensor
/// casts three rays of five sample points, measured from the sensor in its own frame (pixels of
/// 2 mm; forward, sideways to the left = +):
///   left   forward 2, 4, 8, 13, 20   sideways +2, +4, +5, +7, +9   values 1023, 800, 600, 400, 60
///   centre forward 6, 10, 16, 22, 29 sideways 0                    values 900, 750, 650, 160, 40
///   right  as left, sideways negated.
/// A ray contributes the value of its first sample point inside an obstacle pixel (0 if none);
/// the three are summed to the raw sum S (dimensionless, 0..2946). Reading (raw units 0..1023):
/// S < 7 gives a uniform integer 0..6 (0 without noise); otherwise min(1023, S U[0.90, 1.10))
/// (min(1023, S) without noise); with ksimSaturation, S > 1022 reads exactly 1023 and only
/// smaller sums get the noise factor (the factor is drawn either way).
///
/// The sample points are precomputed in the robot frame; a clearance map (ObstacleRaster) lets
/// a sensor whose points all lie in a clear disc read S = 0 without looking, and a free point
/// skip the points of its ray that cannot be in an obstacle, both exact (docs/performance.md).
/// Stateless; allocates nothing.
class MichelIrSensor {
public:
    /// The eight raw sums S at the pose (x, y) (m) with heading cos c, sin s. The same clearance
    /// test as sum()'s, once for all sensors first: in open floor the 120 sample points are all
    /// clear and no sensor needs a look.
    static void sums(const ObstacleRaster& raster, double x, double y, double c, double s,
                     std::array<double, kSensorCount>& out);
    /// Raw sum S of sensor i (before noise) at the pose (x, y) with heading cos c, sin s.
    static double sum(const ObstacleRaster& raster, double x, double y, int i, double c, double s);
    /// The readings of the eight sums into `ir`. With sensorNoise, draws exactly one variate per
    /// sensor, 0..7: uniformInt(0, 6) when S < 7, else uniform(0.9, 1.1).
    static void read(const std::array<double, kSensorCount>& sums, const KheperaParams& p, Rng& rng,
                     std::array<double, kSensorCount>& ir);
};

}  // namespace arbib
