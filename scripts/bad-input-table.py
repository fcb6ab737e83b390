#!/usr/bin/env python3
"""Runs every malformed-input case of tests/data/bad-input/ through the `arbib` CLI and writes
docs/bad-input.md: the case, the exit status and the message the user gets.
usage: python3 scripts/bad-input-table.py [PATH_TO_ARBIB]   (default build/release/app/arbib)
"""
import json
import os
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
arbib = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build/release/app/arbib"))
data = os.path.join(root, "tests", "data", "bad-input")


def million(kind):
    if kind == "network":
        neurons = ",".join('{"id":%d,"kind":"inter"}' % i for i in range(1, 1000001))
        return '{"format":"arbib-network","version":1,"neurons":[%s],"synapses":[]}' % neurons
    objs = ",".join('{"id":%d,"kind":"cork","x_m":0.5,"y_m":0.5}' % i for i in range(1, 1000001))
    return '{"format":"arbib-world","version":1,"width_m":1,"height_m":1,"objects":[%s]}' % objs


def command(kind, path, tmp):
    if kind == "network":
        return [arbib, "run", "--network", path, "--steps", "1", "--trace", os.path.join(tmp, "out.csv")]
    if kind in ("world", "michel"):
        return [arbib, "run", "--network", os.path.join(root, "examples/networks/figure2.json"),
                "--world", path, "--steps", "1", "--trace", os.path.join(tmp, "out.csv")]
    return [arbib, "evolve", "--config", path, "--out", os.path.join(tmp, "evo"), "--quiet"]


rows = {}
with tempfile.TemporaryDirectory() as tmp:
    for line in open(os.path.join(data, "manifest.tsv")):
        if line.startswith("#"):
            continue
        parts = line.rstrip("\n").split("\t")
        kind, rel = parts[0], parts[1]
        path = os.path.join(data, rel)
        if len(parts) > 3:
            path = os.path.join(tmp, os.path.basename(rel))
            open(path, "w").write(million(kind))
        r = subprocess.run(command(kind, path, tmp), capture_output=True, text=True, cwd=root)
        msg = r.stderr.strip().replace(root + "/", "").replace(tmp + "/", "")
        rows.setdefault(kind, []).append((os.path.basename(rel), r.returncode, msg))

titles = {"network": "Network files (`arbib run --network FILE`)",
          "world": "World files (`arbib run --world FILE.json`)",
          "michel": "Michel `.world` files (`arbib run --world FILE.world`)",
          "config": "Evolution configurations (`arbib evolve --config FILE`)"}
out = ["# Bad input: what each malformed file gets", "",
       "Every case below is a file in `tests/data/bad-input/`; `tst_badinput` runs each through the",
       "CLI and checks exit status 2, a message naming the file, and that no output file was",
       "touched. This table is the messages as printed (regenerate with",
       "`python3 scripts/bad-input-table.py`).", ""]
for kind in ("network", "world", "michel", "config"):
    out += ["## " + titles[kind], "", "| case | exit | message |", "|---|---|---|"]
    for name, rc, msg in rows.get(kind, []):
        out.append("| `%s` | %d | %s |" % (name, rc, msg.replace("|", "\\|").replace("\n", " ")))
    out.append("")
open(os.path.join(root, "docs", "bad-input.md"), "w").write("\n".join(out))
print("wrote docs/bad-input.md")
