#pragma once
// What the network and the robot did between two frames of the live display (~30 per second
// at most): every spike, and sampled membrane potentials, sensor readings and wheel speeds.
// A value moved out of SimulationRunner once per frame; plots and the diagram read it.
#include <cstdint>
#include <utility>
#include <vector>

#include "sim/Simulation.h"
#include "types/SensorFrame.h"
#include "types/WheelSpeeds.h"

namespace arbib {

struct ActivityFrame {
    /// The neuron ids in the order of each potentials row (the compiled network's order).
    std::vector<int> neuronIds;
    std::vector<SpikeEvent> spikes;  ///< all spikes (time in ms since the reset)
    /// One sample per recorded control step (every step at real time; one every N steps at
    /// N times real time): the time (s), all potentials after the step's last substep (mV,
    /// neuronIds.size() per sample, row-major), the sensor reading and the wheel speeds.
    std::vector<double> sampleTimeS;
    std::vector<double> potentialsMv;
    std::vector<SensorFrame> sensors;
    std::vector<WheelSpeeds> speeds;
    /// True when the run was reset (or the network replaced) since the previous frame.
    bool restarted = false;
    bool empty() const { return spikes.empty() && sampleTimeS.empty() && !restarted; }
    /// Moves the collected frame out and leaves an empty one for the same neurons.
    ActivityFrame take() {
        ActivityFrame frame = std::move(*this);
        *this = ActivityFrame();
        neuronIds = frame.neuronIds;
        return frame;
    }
};

}  // namespace arbib
