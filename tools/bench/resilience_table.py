#!/usr/bin/env python3
"""The resilience matrix's table (docs/resilience.md) from docs/results/resilience/*.jsonl:
per map, algorithm and fault cell, runs solved, contacts (agent-agent and agent-obstacle
collisions), corridor conflicts, stop reasons, and flowtime against the fault-free cell over the
instances solved in both.  Usage: tools/bench/resilience_table.py [DIR]"""
import collections
import glob
import json
import os
import re
import sys

folder = sys.argv[1] if len(sys.argv) > 1 else "docs/results/resilience"
runs = collections.defaultdict(dict)  # (map, algo, cell) -> scen -> result
cells = set()
for path in glob.glob(os.path.join(folder, "lat*-loss*.jsonl")):
    m = re.match(r"lat(\d+)-loss(\d+)\.jsonl", os.path.basename(path))
    cell = (int(m.group(1)), int(m.group(2)))
    cells.add(cell)
    for line in open(path):
        line = line.strip()
        if not line:
            continue
        r = json.loads(line)
        if "map" not in r:
            continue  # a run that left no result (timeout, crash)
        runs[(r["map"].removesuffix(".map"), r["algo"], cell)][r["scen"]] = r

print("| map | algo | latency | loss | solved | contacts | corridor conflicts | stops | "
      "flowtime / fault-free |")
print("|---|---|---|---|---|---|---|---|---|")
for key in sorted(runs, key=lambda k: (k[0], k[1], k[2])):
    mp, algo, cell = key
    got = runs[key]
    base = runs.get((mp, algo, (0, 0)), {})
    solved = sum(r["success"] for r in got.values())
    contacts = sum(r["collisions_agent"] + r["collisions_obstacle"] for r in got.values())
    conflicts = sum(r.get("corridor_conflicts", 0) for r in got.values())
    stops = collections.Counter(r["stop_reason"] for r in got.values())
    both = [s for s in got if got[s]["success"] and s in base and base[s]["success"]]
    ratio = "-"
    if both:
        ratio = "%.2f (%d)" % (sum(got[s]["flowtime"] for s in both) /
                               sum(base[s]["flowtime"] for s in both), len(both))
    print(f"| {mp} | {algo} | {cell[0]} ms | {cell[1]}% | {solved}/{len(got)} | {contacts} | "
          f"{conflicts} | {', '.join(f'{k} {v}' for k, v in sorted(stops.items()))} | {ratio} |")
