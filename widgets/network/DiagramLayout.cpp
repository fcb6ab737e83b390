#include "network/DiagramLayout.h"

#include <algorithm>
#include <tuple>
#include <vector>

namespace arbib {

std::map<int, QPointF> layeredLayout(const Network& net) {
    std::vector<const Neuron*> rows[3];
    for (const Neuron& n : net.neurons()) {
        const int row = n.kind == NeuronKind::Sensory ? 0 : n.kind == NeuronKind::Motor ? 2 : 1;
        rows[row].push_back(&n);
    }
    std::stable_sort(rows[0].begin(), rows[0].end(), [](const Neuron* a, const Neuron* b) {
        return std::make_tuple(int(a->sensor), a->sensorPosition, int(a->mode)) <
               std::make_tuple(int(b->sensor), b->sensorPosition, int(b->mode));
    });
    std::stable_sort(rows[1].begin(), rows[1].end(), [](const Neuron* a, const Neuron* b) {
        return int(a->kind) < int(b->kind);
    });
    std::stable_sort(rows[2].begin(), rows[2].end(),
                     [](const Neuron* a, const Neuron* b) { return int(a->motor) < int(b->motor); });
    std::map<int, QPointF> out;
    for (int r = 0; r < 3; ++r) {
        const double n = static_cast<double>(rows[r].size());
        // Motor neurons are spread wider: they are few and the wheels' two pairs read better.
        const double dx = r == 2 ? 1.6 * kDiagramColumnSpacing : kDiagramColumnSpacing;
        for (std::size_t i = 0; i < rows[r].size(); ++i) {
            const double x = (static_cast<double>(i) - (n - 1.0) / 2.0) * dx;
            out[rows[r][i]->id] = QPointF(x, r * kDiagramRowSpacing);
        }
    }
    return out;
}

QPointF diagramPosition(const Neuron& n, const QPointF& automatic) {
    if (n.diagramX && n.diagramY)
        return {*n.diagramX, *n.diagramY};
    return automatic;
}

}  // namespace arbib
