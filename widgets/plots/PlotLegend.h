#pragma once
// Legends that never cover the data: a row of their own above the axis rect.
class QCustomPlot;

namespace arbib {

/// Moves `plot`'s legend out of the axis rect into a row above it, its items laid out left to
/// right in one line, in a small font with no border.
void placeLegendAbove(QCustomPlot* plot);

}  // namespace arbib
