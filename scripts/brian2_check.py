#!/usr/bin/python3
"""Simulate an ARBIB network file in Brian2 under constant sensor readings and print or check
its spike times.

This is an independent check of ARBIB's neuron model (docs/neuron-model.md): the network is
rebuilt from standard Brian2 constructs (exact integration of dv/dt = (E_L + s G - v) / tau_m,
threshold, reset, refractoriness, delayed delta synapses), not from ARBIB's code.

Usage:
  brian2_check.py NET.json [--ir 8 values] [--light 8 values] [--steps N] [--step-ms H]
                  [--expect SPIKES.csv]

Output (stdout, or compared with --expect): CSV "time_ms,neuron_id", one row per spike, in ARBIB's
time convention (a spike in step n = 1, 2, ... has time n * h), sorted by time then neuron order.

Exit status: 0 ok / spikes identical, 1 spikes differ, 2 bad input, 77 Brian2 is not installed
(the test suite then skips).
"""
import argparse
import json
import math
import sys


def stimulus(neuron, ir, light):
    """s in [0, 1] of a sensory neuron (docs/neuron-model.md, "Sensory stimulus")."""
    pos = neuron["sensor_position"]
    if neuron["sensor"] == "ir":
        s = ir[pos] / 1023.0
    else:
        s = (500.0 - light[pos]) / 450.0
    s = 0.0 if math.isnan(s) else min(max(s, 0.0), 1.0)
    return 1.0 - s if neuron.get("sensor_mode", "direct") == "inverse" else s


def round_half_away(x):
    return int(math.floor(x + 0.5)) if x >= 0 else -int(math.floor(-x + 0.5))


def simulate(net, ir, light, steps, h_ms):
    from brian2 import (NeuronGroup, Synapses, SpikeMonitor, Network, ms, mV, prefs,
                        defaultclock)
    prefs.codegen.target = "numpy"
    defaultclock.dt = h_ms * ms
    neurons = net["neurons"]
    index = {n["id"]: i for i, n in enumerate(neurons)}

    def param(n, key, default):
        return float(n.get(key, default))

    eqs = """dv/dt = (E_L + s * G - v) / tau_m : volt (unless refractory)
             E_L : volt
             G : volt
             s : 1
             tau_m : second
             v_th : volt
             v_reset : volt
             t_ref : second"""
    group = NeuronGroup(len(neurons), eqs, threshold="v >= v_th", reset="v = v_reset",
                        refractory="t_ref", method="exact")
    sensory = [n["kind"] == "sensory" for n in neurons]
    group.E_L = [param(n, "resting_mv", -70.0) for n in neurons] * mV
    group.v = group.E_L[:]
    group.G = [param(n, "sensor_gain_mv", 60.0) if sen else 0.0
               for n, sen in zip(neurons, sensory)] * mV
    group.s = [stimulus(n, ir, light) if sen else 0.0 for n, sen in zip(neurons, sensory)]
    group.tau_m = [param(n, "tau_m_ms", 20.0) for n in neurons] * ms
    group.v_th = [param(n, "threshold_mv", -55.0) for n in neurons] * mV
    group.v_reset = [param(n, "reset_mv", -70.0) for n in neurons] * mV
    # Brian2 counts a neuron refractory in step n + k after a spike in step n while
    # k < t_ref / dt; ARBIB holds it for k = 1 .. r with r = round(t_ref / h): so (r + 1) h.
    group.t_ref = [(round_half_away(param(n, "refractory_ms", 10.0) / h_ms) + 1) * h_ms
                   for n in neurons] * ms

    objects = [group]
    edges = [s for s in net["synapses"] if "post" in s]
    if edges:
        # Inputs are discarded while refractory; they act after the decay and before the
        # threshold test of their arrival step, so the pathway runs just before the thresholds.
        # Brian2 then pushes the spikes of the previous step, hence delay (d - 1) steps.
        syn = Synapses(group, group, "w : volt",
                       on_pre="v_post += w * int(not_refractory_post)")
        syn.connect(i=[index[s["pre"]] for s in edges], j=[index[s["post"]] for s in edges])
        syn.w = [float(s["weight_mv"]) for s in edges] * mV
        syn.delay = [(int(s["delay_steps"]) - 1) * h_ms for s in edges] * ms
        syn.pre.when = "before_thresholds"
        objects.append(syn)
    monitor = SpikeMonitor(group)
    objects.append(monitor)
    Network(*objects).run(steps * h_ms * ms)

    spikes = []
    for i, t in zip(monitor.i[:], monitor.t[:] / ms):
        step = int(round(t / h_ms)) + 1
        spikes.append((step, int(i)))
    spikes.sort()
    return [(step * h_ms, neurons[i]["id"]) for step, i in spikes]


def format_rows(spikes):
    return ["time_ms,neuron_id"] + ["%s,%d" % (repr(float(t)), nid) for t, nid in spikes]


def read_expected(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip()
        if header != "time_ms,neuron_id":
            raise ValueError("%s: expected the header time_ms,neuron_id" % path)
        for line in f:
            if line.strip():
                t, nid = line.strip().split(",")
                rows.append((float(t), int(nid)))
    return rows


def values(text, name):
    v = [float(x) for x in text.split(",")]
    if len(v) != 8:
        raise ValueError("--%s needs 8 comma-separated values" % name)
    return v


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("network")
    parser.add_argument("--ir", default=",".join(["0"] * 8), help="8 raw IR readings 0..1023")
    parser.add_argument("--light", default=",".join(["500"] * 8), help="8 raw light readings")
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--step-ms", type=float, default=10.0)
    parser.add_argument("--expect", help="CSV of spikes to compare with")
    args = parser.parse_args()
    try:
        import brian2  # noqa: F401
    except ImportError:
        print("brian2 is not installed (apt-get install python3-brian)", file=sys.stderr)
        return 77
    try:
        with open(args.network) as f:
            net = json.load(f)
        if net.get("format") != "arbib-network" or net.get("version") != 1:
            raise ValueError("%s: not an arbib-network version 1 file" % args.network)
        ir = values(args.ir, "ir")
        light = values(args.light, "light")
        expected = read_expected(args.expect) if args.expect else None
    except (OSError, ValueError, KeyError) as e:
        print(e, file=sys.stderr)
        return 2
    spikes = simulate(net, ir, light, args.steps, args.step_ms)
    if expected is None:
        print("\n".join(format_rows(spikes)))
        return 0
    got, want = set(spikes), set(expected)
    if got == want:
        print("%d spikes identical" % len(spikes))
        return 0
    for row in sorted(want - got)[:20]:
        print("missing in Brian2: %s,%d" % row)
    for row in sorted(got - want)[:20]:
        print("extra in Brian2:   %s,%d" % row)
    return 1


if __name__ == "__main__":
    sys.exit(main())
