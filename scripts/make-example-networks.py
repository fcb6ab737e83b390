#!/usr/bin/env python3
"""Writes examples/networks/figure2.json and figure6.json: the nervous systems of the paper's
Figures 2 and 6 (French & Damper 2001), assembled from the text's description of them, with the
paper's neuron numbers. The paper does not give weights, delays, neuron parameters or the sensor
positions of every sensory neuron; the values chosen here, and why, are in the comments below.

Run from the repository root: python3 scripts/make-example-networks.py
"""
import json
import os

MOTORS = {"left_forward": 101, "left_reverse": 102, "right_forward": 103, "right_reverse": 104}
RELAY_MV = 20.0  # one presynaptic spike lifts a resting neuron 5 mV past threshold


def neuron(nid, kind, label, **extra):
    n = {"id": nid, "kind": kind, "label": label}
    n.update(extra)
    return n


def sensory(nid, sensor, position, mode, label, **params):
    return neuron(nid, "sensory", label, sensor=sensor, sensor_position=position, sensor_mode=mode,
                  **params)


def motors():
    names = {"left_forward": "left forward", "left_reverse": "left reverse",
             "right_forward": "right forward", "right_reverse": "right reverse"}
    return [neuron(i, "motor", names[r], motor_role=r) for r, i in MOTORS.items()]


def network(neurons, connections, gain):
    synapses = [{"id": i + 1, "pre": pre, "post": post, "weight_mv": w, "delay_steps": d}
                for i, (pre, post, w, d) in enumerate(connections)]
    return {
        "format": "arbib-network",
        "version": 1,
        "next_neuron_id": max(n["id"] for n in neurons) + 1,
        "next_synapse_id": len(synapses) + 1,
        "motor": {"trace_tau_ms": 100.0, "gain": gain},
        "neurons": neurons,
        "synapses": synapses,
    }


# The wall on the right is sensed from far (a high gain: it fires from a raw reading of about 130,
# some 50 mm from the sensor) and the front reflex only close up and at a lower rate (fires from
# about 510; refractory 30 ms, at most 25 spikes/s), so at a corner the side drive outweighs the
# reflex and the robot turns along the new wall instead of stalling between the two.
SIDE_WALL = {"sensor_gain_mv": 120.0}
FRONT_REFLEX = {"sensor_gain_mv": 30.0, "refractory_ms": 30.0}

LF, LR, RF, RR = (MOTORS[k] for k in ("left_forward", "left_reverse", "right_forward", "right_reverse"))

# Figure 2: three subassemblies plus redundant leftovers.
#  1. 7 (IR, sensor 5, right side) -> 6 -> 1 -> right forward; 1 -> 7 closes a loop through the
#     sensory cell ("one step away from an oscillatory circuit").
#  2. 2 (IR, inverse mode, front) -> 3 -> left forward: drive forward while nothing is in front.
#  3. 9 (IR, front) -> 4 -> right reverse: turn when something is in front.
#  Redundant: 5, a light sensory neuron with no connections; 8, an interneuron without input.
# The text gives sensor 5 for neuron 7 but only "in front" for neurons 2 and 9 (their positions
# were in the figure). Both sit at position 4, the right diagonal (45 deg), and the reflex fires
# from about 170 (gain 90 mV): with both at position 2 (left 10 deg, the earlier choice) the
# reflex, a right turn, saw a corner only once the robot was in it and turned it into the wall
# it follows on its right, so under KSim contacts it pressed into every corner (44 % of the steps
# in contact). Seen at 45 deg the next wall stops the forward drive and starts the turn early
# enough. Found by trying positions 1-4 for each of the two, side gains 60, 120, 200 mV, reflex
# gains 30, 60, 120 mV and refractory periods 10 and 30 ms (288 settings, `arbib run`, seed 1),
# then reflex gains 30-120 on seeds 1-5; this is the only position pair that follows the wall
# off it (1.1-1.2 % of the steps in contact, seeds 1-5; docs/reproduction.md).
FRONT_DIAGONAL_REFLEX = {"sensor_gain_mv": 90.0, "refractory_ms": 30.0}
figure2 = network(
    [sensory(2, "ir", 4, "inverse", "front right, inverse"),
     neuron(3, "inter", ""),
     sensory(9, "ir", 4, "direct", "front right", **FRONT_DIAGONAL_REFLEX),
     neuron(4, "inter", ""),
     sensory(7, "ir", 5, "direct", "right side", **SIDE_WALL),
     neuron(6, "inter", ""),
     neuron(1, "inter", ""),
     sensory(5, "light", 0, "direct", "unconnected"),
     neuron(8, "inter", "no input")] + motors(),
    [(2, 3, RELAY_MV, 1), (3, LF, RELAY_MV, 1),
     (9, 4, RELAY_MV, 1), (4, RR, RELAY_MV, 1),
     (7, 6, RELAY_MV, 1), (6, 1, RELAY_MV, 1), (1, RF, RELAY_MV, 1), (1, 7, 5.0, 2),
     (8, LF, RELAY_MV, 1)],
    gain=2.0)

# Figure 6: wall-following with a light-seeking bias.
#  1. 2 (IR, inverse, front) -> 3 -> left forward.
#  2. 9 (IR, front) -> 4 -> 1 -> left reverse: turn left at a wall ahead.
#  3. 6 (IR, right side) -> right forward, and 12 (light, left) -> right forward: the text has
#     both sensory neurons presynaptic to the same motor neuron ("a light sensory neuron
#     presynaptic to a motor neuron (which is also postsynaptic to a distance sensory neuron)";
#     "the motor is now excited by sensory neurons 6 and 12"), so both synapse onto it directly.
#     Interneuron 1, the seventh neuron, relays the turn reflex.
# Here the wall alone drives the right forward motor at most 25 spikes/s (neuron 6, refractory
# 30 ms) and the left forward at most 33 (neuron 3, refractory 20 ms), so along a wall the robot
# presses gently towards it; the light adds spikes to the right forward motor, which then
# outweighs the left and turns the robot towards the lamp.
figure6 = network(
    [sensory(2, "ir", 2, "inverse", "front, inverse"),
     neuron(3, "inter", "", refractory_ms=20.0),
     sensory(9, "ir", 2, "direct", "front", **FRONT_REFLEX),
     neuron(4, "inter", ""),
     neuron(1, "inter", ""),
     sensory(6, "ir", 5, "direct", "right side", refractory_ms=30.0, **SIDE_WALL),
     sensory(12, "light", 0, "direct", "left light", sensor_gain_mv=90.0)] + motors(),
    [(2, 3, RELAY_MV, 1), (3, LF, RELAY_MV, 1),
     (9, 4, RELAY_MV, 1), (4, 1, RELAY_MV, 1), (1, LR, RELAY_MV, 1),
     (6, RF, RELAY_MV, 1),
     (12, RF, RELAY_MV, 1)],
    gain=2.0)

out = os.path.join("examples", "networks")
os.makedirs(out, exist_ok=True)
for name, net in (("figure2", figure2), ("figure6", figure6)):
    with open(os.path.join(out, name + ".json"), "w") as f:
        json.dump(net, f, indent=4)
        f.write("\n")
print("wrote", out)
