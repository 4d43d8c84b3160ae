#!/usr/bin/env python3
"""The paper's figures and tables from `corca sweep` result lines (run through `corca report`).

Writes to --out-dir:
  figure.{svg,png}    one column per map; rows: success rate, flowtime over solved runs, flowtime
                      over the instances every algorithm of the figure solved, runtime, average
                      step time; each against the number of agents, one line per algorithm
  ablation.{svg,png}  success rate of the ablation algorithms per map
  summary.md          the numbers behind both, and the mean MAPF calls per instance where the
                      results carry `mapf_calls` (the -MAPF variants)

Like the paper, flowtime, runtime and step time leave failed runs out. A line whose sweep_status
is not "ok" (timeout, crash, error) counts as a failed run. Algorithms are picked up from the
files; unknown ones are appended after the known ones.
"""
import argparse
import json
import math
import os
import stat
import sys
from collections import defaultdict

# Exit codes of the corca command line (io/process/exit_codes.h, docs/cli.md).
EXIT_USAGE, EXIT_INPUT, EXIT_RUNTIME = 2, 3, 4

MAIN_ALGOS = ["orca", "orca-mapf", "corca", "corca-mapf"]
ABLATION_ALGOS = ["orca", "lns-orca", "corca-nodrift", "corca"]
KNOWN_ALGOS = ["orca", "orca-mapf", "lns-orca", "corca-nodrift", "corca", "corca-mapf"]
LABELS = {"orca": "ORCA*", "orca-mapf": "ORCA*-MAPF", "corca": "C-ORCA*",
          "corca-mapf": "C-ORCA*-MAPF", "lns-orca": "LNS-ORCA*", "corca-nodrift": "C-ORCA*-NoDrift"}
# The paper's maps first, in its column order; any other map after them.
MAP_ORDER = ["gap-64-64.map", "random-64-64-10.map", "room-32-32-4.map",
             "warehouse-20-40-10-2-1.map"]
MAP_TITLES = {"gap-64-64.map": "Gap", "random-64-64-10.map": "Random",
              "room-32-32-4.map": "Room", "warehouse-20-40-10-2-1.map": "Warehouse"}


# The paper's Table "Average number of MAPF calls per instance": agents -> map -> (ORCA*-MAPF,
# C-ORCA*-MAPF); None where the paper has "-". Shown next to ours when ours exist.
PAPER_MAPF_CALLS = {
    10: {"gap": (0.06, 0.0), "random": (0.12, 0.0), "room": (1.85, 0.19), "warehouse": (0.2, 0.0)},
    15: {"gap": (1.16, 0.0), "random": (0.33, 0.1), "room": (3.18, 0.51), "warehouse": (0.42, 0.04)},
    35: {"gap": (16.74, 0.02), "random": (6.51, 0.38), "room": (51.79, 9.93),
         "warehouse": (54.31, 0.48)},
    55: {"gap": (65.75, 0.06), "random": (24.02, 1.11), "room": (73.72, 5.35),
         "warehouse": (216.44, 0.91)},
    75: {"gap": (5.67, 0.1), "random": (63.76, 2.05), "room": (629.17, 15.84),
         "warehouse": (1309.38, 2.94)},
    95: {"gap": (None, 0.19), "random": (115.42, 2.56), "room": (448.75, 17.48),
         "warehouse": (2191.83, 2.5)},
    115: {"gap": (None, 0.16), "random": (190.53, 3.4), "room": (544.2, 22.75),
          "warehouse": (None, 3.33)},
    135: {"gap": (None, 0.28), "random": (278.72, 3.63), "room": (None, 10.53),
          "warehouse": (1201.4, 73.42)},
    155: {"gap": (None, 0.31), "random": (461.27, 5.22), "room": (None, 17.2),
          "warehouse": (923.2, 53.03)},
    175: {"gap": (None, 0.2), "random": (482.93, 8.36), "room": (None, 28.5),
          "warehouse": (None, 40.81)},
    195: {"gap": (None, 0.39), "random": (566.65, 5.03), "room": (None, None),
          "warehouse": (None, 126.53)},
    200: {"gap": (None, 0.22), "random": (651.45, 4.49), "room": (None, None),
          "warehouse": (1513.0, 364.55)},
}
PAPER_MAP_KEYS = {"gap-64-64.map": "gap", "random-64-64-10.map": "random",
                  "room-32-32-4.map": "room", "warehouse-20-40-10-2-1.map": "warehouse"}


def paper_mapf_calls(m, n, algo):
    """The paper's mean MAPF calls for (map, agents, algo), or None."""
    row = PAPER_MAPF_CALLS.get(n, {}).get(PAPER_MAP_KEYS.get(m))
    if row is None or algo not in ("orca-mapf", "corca-mapf"):
        return None
    return row[0 if algo == "orca-mapf" else 1]


def fail(code, message):
    print(f"corca report: error: {message}", file=sys.stderr)
    sys.exit(code)


# A results file is read whole; sweeps of the paper's size are a few MB.
MAX_RESULTS_BYTES = 1 << 30
# Fields the report computes with, when a line has them: numbers, finite.
NUMBER_FIELDS = ("flowtime", "makespan", "wall_s", "step_ms_mean", "step_cpu_ms_mean", "steps",
                 "mapf_calls", "mapf_failed", "mapf_solve_ms", "mapf_agents")


def _no_constant(name):
    raise ValueError(f"{name} is not a number JSON allows")


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_line(r):
    """Why a parsed line is not a usable sweep result, or None."""
    if not isinstance(r, dict):
        return "not a JSON object"
    for key in ("map", "scen", "algo"):
        if not isinstance(r.get(key), str) or not r[key]:
            return f'"{key}" must be a non-empty string'
    agents = r.get("agents")
    if not isinstance(agents, int) or isinstance(agents, bool) or agents <= 0:
        return '"agents" must be a positive whole number'
    if "success" in r and not isinstance(r["success"], bool):
        return '"success" must be true or false'
    if "sweep_status" in r and not isinstance(r["sweep_status"], str):
        return '"sweep_status" must be a string'
    if "instance" in r and (isinstance(r["instance"], bool) or
                            not isinstance(r["instance"], (int, str))):
        return '"instance" must be a number or a string'
    for key in NUMBER_FIELDS:
        if key in r and not is_number(r[key]):
            return f'"{key}" must be a finite number'
    return None


def load(paths):
    """Result lines keyed by run identity; a later line for the same run replaces an earlier.

    Every line must be a sweep result: a malformed one (not JSON, nested beyond what the parser
    takes, a field of the wrong type) is an error naming file and line, since figures drawn
    without it would be silently wrong.
    """
    runs = {}
    for path in paths:
        try:
            st = os.stat(path)
            if not stat.S_ISREG(st.st_mode):
                fail(EXIT_INPUT, f"{path}: not a regular file")
            if st.st_size > MAX_RESULTS_BYTES:
                fail(EXIT_INPUT, f"{path}: larger than {MAX_RESULTS_BYTES} bytes")
            with open(path, encoding="utf-8") as f:
                lines = f.readlines()
        except (OSError, UnicodeDecodeError) as e:
            fail(EXIT_INPUT, f"{path}: cannot read ({e})")
        for number, line in enumerate(lines, 1):
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line, parse_constant=_no_constant)
            except RecursionError:
                fail(EXIT_INPUT, f"{path}:{number}: not a sweep result (JSON nested too deeply)")
            except ValueError as e:  # json.JSONDecodeError among them
                fail(EXIT_INPUT, f"{path}:{number}: not a sweep result ({e})")
            problem = check_line(r)
            if problem:
                fail(EXIT_INPUT, f"{path}:{number}: not a sweep result ({problem})")
            runs[(r["map"], r["scen"], r["agents"], r["algo"])] = r
    return list(runs.values())


def solved(r):
    return r.get("sweep_status", "ok") == "ok" and bool(r.get("success"))


def instance_of(r):
    return r.get("instance", r["scen"])


def order(present, preferred):
    return [a for a in preferred if a in present] + sorted(present - set(preferred))


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


class Table:
    """(map, agents, algo) -> {instance: result line}."""

    def __init__(self, runs):
        self.cells = defaultdict(dict)
        for r in runs:
            self.cells[(r["map"], int(r["agents"]), r["algo"])][instance_of(r)] = r
        self.maps = order({k[0] for k in self.cells}, MAP_ORDER)

    def counts(self, m, algos):
        return sorted({k[1] for k in self.cells if k[0] == m and k[2] in algos})

    def runs(self, m, n, a):
        return self.cells.get((m, n, a), {})

    def success_rate(self, m, n, a):
        inst = self.runs(m, n, a)
        return sum(solved(r) for r in inst.values()) / len(inst) if inst else None

    def over_solved(self, m, n, a, field, instances=None):
        inst = self.runs(m, n, a)
        return mean(r.get(field) for i, r in inst.items()
                    if solved(r) and (instances is None or i in instances))

    def co_solved(self, m, n, algos):
        """Instances every one of algos ran and solved at (m, n)."""
        sets = []
        for a in algos:
            inst = self.runs(m, n, a)
            if not inst:
                continue  # an algorithm not run here does not empty the comparison
            sets.append({i for i, r in inst.items() if solved(r)})
        return set.intersection(*sets) if sets else set()


def add_timings(runs):
    """Per line: step time (ms) and runtime (s, stepping only, planning excluded as in the paper).

    A per-run CPU time does not depend on how many runs shared the machine; wall-clock times do,
    unless the sweep ran --jobs 1. So a line's CPU time is preferred where it has one, and both
    of its timings then come from the same clock. Returns how many lines had it.
    """
    cpu = 0
    for r in runs:
        if "step_cpu_ms_mean" in r:
            cpu += 1
            r["_step_ms"] = r["step_cpu_ms_mean"]
            r["_runtime"] = r["step_cpu_ms_mean"] * r.get("steps", 0) / 1e3
        else:
            r["_step_ms"] = r.get("step_ms_mean")
            r["_runtime"] = r.get("wall_s")
    return cpu


def plot_figure(plt, table, algos, rows, path_stem, formats, title):
    maps = table.maps
    fig, axes = plt.subplots(len(rows), len(maps), figsize=(3.6 * len(maps), 2.5 * len(rows) + 0.6),
                             squeeze=False, sharex="col")
    for col, m in enumerate(maps):
        for row, (ylabel, value) in enumerate(rows):
            ax = axes[row][col]
            for a in algos:
                counts = table.counts(m, [a])
                points = [(n, value(m, n, a)) for n in counts]
                points = [(n, v) for n, v in points if v is not None]
                if points:
                    ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                            markersize=3, linewidth=1.4, label=LABELS.get(a, a))
            if row == 0:
                ax.set_title(MAP_TITLES.get(m, m))
            if col == 0:
                ax.set_ylabel(ylabel)
            if row == len(rows) - 1:
                ax.set_xlabel("agents")
            ax.grid(True, alpha=0.3)
    handles, labels = [], []
    for ax in axes.flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, loc="upper center", ncol=max(1, len(labels)), frameon=False,
               title=title, title_fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.7 / fig.get_figheight()))
    written = []
    for fmt in formats:
        out = f"{path_stem}.{fmt}"
        # No date in the file: the same results give the same bytes.
        fig.savefig(out, dpi=110, metadata={"Date": None} if fmt == "svg" else None)
        written.append(out)
    plt.close(fig)
    return written


def fmt(v, digits=0):
    if v is None:
        return "-"
    return f"{v:.{digits}f}"


def summary(table, algos, ablation, cpu_lines, runs):
    out = ["# corca report", ""]
    versions = sorted({r.get("version", "?") for r in runs})
    jobs = sorted({int(r["sweep_jobs"]) for r in runs if "sweep_jobs" in r})
    silent = sum("sweep_jobs" not in r for r in runs)
    jobs_note = (f"sweeps ran with --jobs {', '.join(map(str, jobs))}" if jobs else "")
    if silent:
        jobs_note += ("; " if jobs_note else "") + \
            f"{silent} lines do not say with how many --jobs their sweep ran"
    clock = (f"step time and runtime from per-run CPU time (`step_cpu_ms_mean`) on {cpu_lines} "
             f"of them, from wall clock (`step_ms_mean`, `wall_s`) on {len(runs) - cpu_lines}")
    out.append(f"{len(runs)} runs; corca versions {', '.join(versions)}; {clock}; {jobs_note}. Flowtime (s), runtime (s) and step time (ms) are "
               "means over solved runs; *co-solved* is the number of instances every algorithm "
               "of the figure solved, and `flowtime co` the mean over those.")
    for m in table.maps:
        counts = table.counts(m, algos)
        if not counts:
            continue
        out += ["", f"## {m}", ""]
        header = ["agents"] + [f"{a} solved" for a in algos] + ["co-solved"] \
            + [f"{a} flowtime" for a in algos] + [f"{a} flowtime co" for a in algos] \
            + [f"{a} runtime" for a in algos] + [f"{a} step ms" for a in algos]
        out.append("| " + " | ".join(header) + " |")
        out.append("|" + "---|" * len(header))
        for n in counts:
            both = table.co_solved(m, n, algos)
            cells = [str(n)]
            for a in algos:
                inst = table.runs(m, n, a)
                cells.append(f"{sum(solved(r) for r in inst.values())}/{len(inst)}"
                             if inst else "-")
            cells.append(str(len(both)))
            cells += [fmt(table.over_solved(m, n, a, "flowtime")) for a in algos]
            cells += [fmt(table.over_solved(m, n, a, "flowtime", both)) if both else "-"
                      for a in algos]
            cells += [fmt(table.over_solved(m, n, a, "_runtime"), 2) for a in algos]
            cells += [fmt(table.over_solved(m, n, a, "_step_ms"), 3) for a in algos]
            out.append("| " + " | ".join(cells) + " |")

    if len(ablation) >= 2:
        out += ["", "## Ablation: instances solved", ""]
        header = ["map", "agents"] + ablation
        out.append("| " + " | ".join(header) + " |")
        out.append("|" + "---|" * len(header))
        for m in table.maps:
            # Counts where every ablation algorithm ran; the full sweep's others add nothing here.
            every = [n for n in table.counts(m, ablation)
                     if all(table.runs(m, n, a) for a in ablation)]
            for n in every or table.counts(m, ablation):
                cells = [m, str(n)]
                for a in ablation:
                    inst = table.runs(m, n, a)
                    cells.append(f"{sum(solved(r) for r in inst.values())}/{len(inst)}"
                                 if inst else "-")
                out.append("| " + " | ".join(cells) + " |")

    # Newer result lines carry mapf_calls (0) for every algorithm; only the fallback variants
    # make calls, and only their runs belong in the table and the solve-time mean.
    mapf = order({r["algo"] for r in runs if r["algo"].endswith("-mapf") and "mapf_calls" in r},
                 KNOWN_ALGOS)
    mapf_runs = [r for r in runs if r["algo"] in mapf]
    out += ["", "## Mean MAPF calls per instance", ""]
    if not mapf:
        out.append("No result line carries `mapf_calls` (the -MAPF variants `orca-mapf`, "
                   "`corca-mapf` were not run).")
    else:
        out.append("Ours, and in parentheses the paper's (its Table of MAPF calls, 50 instances "
                   "per count) where it has that map and count.")
        out.append("")
        header = ["agents"] + [f"{MAP_TITLES.get(m, m)} {a}" for m in table.maps for a in mapf]
        out.append("| " + " | ".join(header) + " |")
        out.append("|" + "---|" * len(header))
        for n in sorted({k[1] for k in table.cells if k[2] in mapf}):
            cells = [str(n)]
            for m in table.maps:
                for a in mapf:
                    inst = table.runs(m, n, a)
                    cell = fmt(mean(r.get("mapf_calls", 0) for r in inst.values()), 2) \
                        if inst else "-"
                    paper = paper_mapf_calls(m, n, a)
                    if paper is not None:
                        cell += f" ({paper})"
                    cells.append(cell)
            out.append("| " + " | ".join(cells) + " |")
        failed = [r for r in mapf_runs if r.get("mapf_failed")]
        solve = mean(r.get("mapf_solve_ms") for r in mapf_runs if "mapf_solve_ms" in r)
        out += ["", f"Runs with a failed MAPF call: {len(failed)}; mean MAPF solve time per run "
                    f"{fmt(solve, 1)} ms."]
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+", help="corca sweep result files (JSON lines)")
    parser.add_argument("--out-dir", required=True)
    parser.add_argument("--formats", default="svg,png")
    parser.add_argument("--algos", help="main figure, comma-separated (default: all present)")
    parser.add_argument("--ablation-algos",
                        help="ablation figure (default: " + ",".join(ABLATION_ALGOS) + ")")
    args = parser.parse_args()
    formats = [f for f in args.formats.split(",") if f]
    for f in formats:
        if f not in ("svg", "png"):
            fail(EXIT_USAGE, f"--formats: unknown format '{f}' (svg, png)")

    runs = load(args.results)
    if not runs:
        fail(EXIT_INPUT, f"no result lines in {', '.join(args.results)}")
    present = {r["algo"] for r in runs}
    for flag, value in (("--algos", args.algos), ("--ablation-algos", args.ablation_algos)):
        for a in (value or "").split(","):
            if a and a not in present:
                fail(EXIT_USAGE, f"{flag}: no results for algorithm '{a}' "
                                 f"(present: {', '.join(sorted(present))})")
    ablation_only = {"lns-orca", "corca-nodrift"}
    algos = args.algos.split(",") if args.algos else \
        order(present - ablation_only, KNOWN_ALGOS) or order(present, KNOWN_ALGOS)
    ablation = args.ablation_algos.split(",") if args.ablation_algos else \
        [a for a in ABLATION_ALGOS if a in present]

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail(EXIT_RUNTIME, f"matplotlib is not installed for {sys.executable} "
                           "(Debian: apt-get install python3-matplotlib; or set CORCA_PYTHON)")
    matplotlib.rcParams["svg.hashsalt"] = "corca"
    os.makedirs(args.out_dir, exist_ok=True)

    table = Table(runs)
    cpu_lines = add_timings(runs)
    rows = [
        ("success rate", table.success_rate),
        ("flowtime (x10^3 s)",
         lambda m, n, a: (lambda v: v / 1e3 if v is not None else None)(
             table.over_solved(m, n, a, "flowtime"))),
        ("flowtime, co-solved (x10^3 s)",
         lambda m, n, a: (lambda both: (lambda v: v / 1e3 if v is not None else None)(
             table.over_solved(m, n, a, "flowtime", both)) if both else None)(
             table.co_solved(m, n, algos))),
        ("runtime (s)", lambda m, n, a: table.over_solved(m, n, a, "_runtime")),
        ("step time (ms)", lambda m, n, a: table.over_solved(m, n, a, "_step_ms")),
    ]
    written = plot_figure(plt, table, algos, rows, os.path.join(args.out_dir, "figure"), formats,
                          "failed runs excluded from flowtime, runtime and step time")
    if len(ablation) >= 2:
        written += plot_figure(plt, table, ablation, [("success rate", table.success_rate)],
                               os.path.join(args.out_dir, "ablation"), formats,
                               "ablation: success rate")
    md = os.path.join(args.out_dir, "summary.md")
    with open(md, "w", encoding="utf-8") as f:
        f.write(summary(table, algos, ablation, cpu_lines, runs))
    written.append(md)
    for w in written:
        print(f"wrote {w}")


if __name__ == "__main__":
    try:
        main()
    except OSError as e:
        fail(EXIT_RUNTIME, str(e))
    except (RecursionError, ArithmeticError, LookupError, TypeError, ValueError) as e:
        # The lines are checked on reading; whatever still goes wrong is one line, no traceback.
        fail(EXIT_RUNTIME, f"internal error: {type(e).__name__}: {e}")
