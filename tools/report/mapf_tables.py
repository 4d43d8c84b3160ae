#!/usr/bin/env python3
"""Markdown tables for the -MAPF fallback (docs/benchmarks.md): per map and agent count, instances
solved by orca, orca-mapf, corca and corca-mapf on the instances the -MAPF sweep ran, flowtime of
the two -MAPF variants on the instances both solved (ratio where at least five), and the mean
number of MAPF calls (solves) per instance, as in the paper's table.

usage: mapf_tables.py MAPF.jsonl [BASE.jsonl ...]   (BASE: results of orca and corca)
"""
import json
import sys
from collections import defaultdict

ALGOS = ["orca", "orca-mapf", "corca", "corca-mapf"]


def load(paths):
    runs = []
    for path in paths:
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        runs.append(json.loads(line))
                    except json.JSONDecodeError:
                        pass
    return runs


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    mapf = load(sys.argv[1:2])
    base = load(sys.argv[2:])
    table = defaultdict(dict)  # (map, agents, algo) -> {instance: run}
    for r in mapf + base:
        table[(r["map"], int(r["agents"]), r["algo"])][int(r["instance"])] = r
    # Instances the -MAPF sweep has for both variants: every column is on the same instances.
    cells = defaultdict(set)
    for (m, n, a), inst in list(table.items()):
        if a == "orca-mapf":
            cells[(m, n)] = set(inst) & set(table.get((m, n, "corca-mapf"), {}))
    maps = sorted({m for m, _ in cells})
    calls = defaultdict(dict)
    for m in maps:
        print(f"\n### {m}\n")
        print("| agents | instances | " + " | ".join(f"{a} solved" for a in ALGOS) +
              " | co-solved (-mapf) | orca-mapf flowtime | corca-mapf flowtime | corca-mapf/orca-mapf |")
        print("|" + "---|" * 10)
        for n in sorted(k for mm, k in cells if mm == m):
            inst = sorted(cells[(m, n)])
            if not inst:
                continue
            row = [str(n), str(len(inst))]
            solved = {}
            for a in ALGOS:
                runs = table.get((m, n, a), {})
                have = [i for i in inst if i in runs]
                solved[a] = {i for i in have if runs[i].get("success")}
                row.append(f"{len(solved[a])}/{len(have)}" if have else "-")
            both = solved["orca-mapf"] & solved["corca-mapf"]
            row.append(str(len(both)))
            means = []
            for a in ("orca-mapf", "corca-mapf"):
                v = [table[(m, n, a)][i]["flowtime"] for i in both]
                means.append(sum(v) / len(v) if v else None)
                row.append(f"{means[-1]:.0f}" if v else "-")
            row.append(f"{means[1] / means[0]:.2f}" if len(both) >= 5 else "-")
            print("| " + " | ".join(row) + " |")
            for a in ("orca-mapf", "corca-mapf"):
                runs = table[(m, n, a)]
                c = [runs[i].get("mapf_calls", 0) for i in inst]
                ms = sum(runs[i].get("mapf_solve_ms", 0.0) for i in inst)
                failed = sum(runs[i].get("mapf_failed", 0) for i in inst)
                calls[(m, n)][a] = (sum(c) / len(c), ms / max(1, sum(c)), failed / max(1, sum(c)))
    print("\n### Mean MAPF calls per instance (mean ms per call, share of calls failed)\n")
    print("| agents | " + " | ".join(f"{m.split('.')[0]} {a}" for m in maps for a in ("orca-mapf", "corca-mapf")) + " |")
    print("|" + "---|" * (1 + 2 * len(maps)))
    for n in sorted({k for _, k in calls}):
        row = [str(n)]
        for m in maps:
            for a in ("orca-mapf", "corca-mapf"):
                v = calls.get((m, n), {}).get(a)
                row.append(f"{v[0]:.2f} ({v[1]:.1f} ms, {100 * v[2]:.0f}%)" if v else "-")
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
