#pragma once
// Headless rendering of the paper's figures (French & Damper 2001) for `arbib reproduce`:
//   Figure 2  the (pruned) network: neurons as labelled circles coloured by kind, sensory
//             neurons with [position], IR/light and direct/inverse, synapses as arrows coloured
//             by sign (QPainter on a QImage);
//   Figure 3  the robot's path in the arena: obstacles and the trail (QPainter);
//   Figure 4  the motor neurons' spikes, one raster row per motor neuron (QCustomPlot);
//   and best and mean fitness over generations (QCustomPlot).
// All functions only read their arguments. The QCustomPlot ones need a QApplication (the
// offscreen platform is enough); none shows a window. Call them from the GUI thread.
#include <QImage>
#include <QSize>
#include <QString>
#include <vector>

#include "analysis/Reproduction.h"
#include "network/Network.h"
#include "sim/Simulation.h"
#include "world/World.h"

namespace arbib {

/// Figure 2: sensory neurons on top, inter- and reflex neurons in the middle, the motor
/// neurons at the bottom; excitatory synapses blue, inhibitory red, labelled weight/delay.
QImage renderNetworkFigure(const Network& net, const QString& title, QSize size = {1000, 720});

/// Figure 3: the world (walls, bricks, lamps with their glow, corks, rectangles) and the
/// trail of `trace` (colour from blue at the start to red at the end), start and end marked.
QImage renderPathFigure(const World& world, const std::vector<StepRecord>& trace,
                        const QString& title, QSize size = {800, 840});

/// Figure 4: one raster row per motor neuron of `net`, spikes of `spikes` (times in ms)
/// plotted in control steps ("samples", `controlPeriodMs` each) over [0, maxSteps).
QImage renderMotorSpikeFigure(const Network& net, const std::vector<SpikeEvent>& spikes,
                              double controlPeriodMs, int maxSteps, const QString& title,
                              QSize size = {1000, 520});

/// Best and mean a_j per generation.
QImage renderFitnessFigure(const FitnessHistory& history, const QString& title,
                           QSize size = {900, 560});

/// Writes `image` as PNG to `path` atomically; throws InputError naming the path.
void writePng(const QString& path, const QImage& image);

/// The PNG files written by writeReproductionFigures, relative to the output directory.
QStringList reproductionFigureFiles(int run);

/// Renders the four figures of run `r` into outDir/figures/run-XX-{network,path,spikes,
/// fitness}.png. The network figure shows the pruned network.
void writeReproductionFigures(const QString& outDir, const World& world,
                              const EvolutionConfig& config, const ReproductionRunResult& r,
                              const FitnessHistory& history);

}  // namespace arbib
