#pragma once
#include <QPointF>
#include <map>

#include "network/Network.h"

namespace arbib {

/// Automatic layered layout of a network diagram (diagram units = scene pixels): sensory
/// neurons in the top row (IR then light, by sensor position), interneurons and reflex
/// interneurons in the middle row, the motor neurons in the bottom row (left forward, left
/// reverse, right forward, right reverse). Every row is centred on x = 0.
std::map<int, QPointF> layeredLayout(const Network& net);

/// Where the diagram draws neuron `n`: its saved diagramX/Y if both are set, else `automatic`.
QPointF diagramPosition(const Neuron& n, const QPointF& automatic);

constexpr double kDiagramRowSpacing = 140.0;
constexpr double kDiagramColumnSpacing = 64.0;

}  // namespace arbib
