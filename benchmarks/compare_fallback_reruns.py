#!/usr/bin/python3
"""The stopped items of a study run again with `Loading/Control Fallback`, against their runs without it.

A study's stopped items are moved, summary and log, to RESULTS/stopped_without_fallback/ and the study is
run again with the fallback in its base inputs (it runs exactly the items without a summary). Per item this
prints the status, steps, end load / P_max and run time of both runs, the change of P_max (the steps before
the first fallback are the same, so it is zero unless the peak came after one), how many steps were taken
under the control and the largest load change of such a step (a large one would be a jump to a far
equilibrium), the area under load-opening to the study's opening (or the run's end) and the dissipated
energy. Items not re-run yet are counted, not listed.

    /usr/bin/python3 benchmarks/compare_fallback_reruns.py studies/D/results
"""
import glob
import os
import re
import sys

import h5py


def summary(path):
    with h5py.File(path, "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f["/summary"].attrs.items()}


def fallback_steps(log):
    """(step, its load / the previous step's load - 1) of every step the log says was taken under the control."""
    lines = open(log).read().splitlines()
    loads = {}
    for line in lines:
        m = re.match(r"step (\d+)  load ([-\d.e+]+) N", line)
        if m:
            loads[int(m.group(1))] = float(m.group(2))
    steps = []
    for line in lines:
        m = re.match(r"step (\d+) taken under \w+ control", line)
        if m and int(m.group(1)) in loads and int(m.group(1)) - 1 in loads:
            s = int(m.group(1))
            steps.append((s, loads[s] / loads[s - 1] - 1))
    return steps


def main():
    if len(sys.argv) != 2 or not os.path.isdir(os.path.join(sys.argv[1], "stopped_without_fallback")):
        sys.exit("usage: compare_fallback_reruns.py RESULTS (a study's results directory with stopped_without_fallback/)")
    results = sys.argv[1]
    print("| item | without: status, steps, end load / P_max, time [s] | with: status, steps, end load / P_max, time [s] "
          "| P_max change | steps under the control (largest load change) | area [N mm] without -> with | dissipated [mJ] without -> with |")
    print("|---|---|---|---|---|---|---|")
    count = completed = pending = 0
    for old_path in sorted(glob.glob(os.path.join(results, "stopped_without_fallback", "*.summary.h5"))):
        name = os.path.basename(old_path)[: -len(".summary.h5")]
        new_path = os.path.join(results, "items", name + ".summary.h5")
        if not os.path.exists(new_path):
            pending += 1
            continue
        a, b = summary(old_path), summary(new_path)
        steps = fallback_steps(os.path.join(results, "items", name + ".log"))
        count += 1
        completed += b["status"] == "completed"
        worst = max((abs(change) for _, change in steps), default=0.0)
        print("| %s | %s, %d, %.2f, %.0f | %s, %d, %.2f, %.0f | %+.1e | %d (%.1f %%) | %.1f -> %.1f | %.1f -> %.1f |" % (
            name, a["status"], a["steps"], a["end_load"] / a["peak_load"], a["seconds"], b["status"], b["steps"],
            b["end_load"] / b["peak_load"], b["seconds"], b["peak_load"] / a["peak_load"] - 1, len(steps), 100 * worst,
            1e3 * a["area"], 1e3 * b["area"], 1e3 * a["dissipated_energy"], 1e3 * b["dissipated_energy"]))
    print("\n%d re-run with the fallback, %d of them completed; %d not re-run yet" % (count, completed, pending))


if __name__ == "__main__":
    main()
