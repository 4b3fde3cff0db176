#!/usr/bin/python3
"""Stability table of `mesofrac run` (issue 5): one input, every combination of
Newton matrix {Secant, Tangent} x line search {None, Backtrack} x control {CMOD (or Gauge),
Displacement, Load}, each optionally with energy release control after the peak (a control
named "CMOD+ER", "Displacement+ER" or "Load+ER": Loading/Dissipation Control: After Peak, tangent
runs only); each run to its end (30 % post-peak unless the input says otherwise) or to
its failure. Prints a Markdown table: how far it got (post-peak fraction reached or where it
stopped), steps, Newton and Krylov iterations, cut-backs, wall time, peak load.

    /usr/bin/python3 benchmarks/stability_table.py BASE.yaml [--mesofrac build/bin/mesofrac]
        [--ranks N] [--work DIR] [--only secant,tangent] [--controls CMOD,Displacement,Load,CMOD+ER,...]
        [--tangent-solver GMRES+Cholesky|GMRES+MueLu] [--timeout SECONDS] [--resume]

The time limit is of run time in all: with --resume, a later call with a larger limit continues the
runs that an earlier one stopped (from their checkpoints, every 2 steps) and keeps the finished ones.
"""
import argparse
import os
import subprocess
import sys
import time

import h5py
import numpy as np
import yaml


def variant(base, stiffness, line_search, control, output, tangent_solver="GMRES+Cholesky"):
    doc = yaml.safe_load(open(base))
    root = doc["mesofrac"]
    solver = root.setdefault("Solver", {})
    solver["Stiffness"] = stiffness
    solver["Line Search"] = line_search
    # The consistent tangent is not symmetric: GMRES (preconditioned by the secant's Cholesky factors
    # by default); the secant keeps the base input's solver (default Cholesky).
    solver["Linear Solver"] = tangent_solver if stiffness == "Tangent" else solver.get("Linear Solver", "Cholesky")
    if stiffness == "Tangent" and tangent_solver == "GMRES+Cholesky":
        # A GMRES solve that the secant's factors cannot precondition should fail fast and fall back
        # (the Da tangent row of doc/performance.md: 44 steps instead of a stall at 16 % post-peak with 1000).
        solver.setdefault("Linear Maximum Iterations", 100)
    loading = root.setdefault("Loading", {})
    if control.endswith("+ER"):
        control = control[:-3]
        loading["Dissipation Control"] = "After Peak"
    loading["Control"] = control
    if control == "Load":
        # Load increments in N: the same number of steps to the peak as the CMOD run, roughly.
        loading["Initial Increment"] = 50.0
        loading["Minimum Increment"] = 1e-3
        loading["Maximum Increment"] = 200.0
        loading["Maximum Control"] = 1e9
    elif control == "Displacement":
        # The plate moves about 1.5x less than the CMOD opens before the peak of a notched beam.
        for key in ("Initial Increment", "Maximum Increment"):
            if key in loading:
                loading[key] = loading[key] / 1.5
    out = root.setdefault("Output", {})
    out["File"] = output
    out["Plot"] = False
    out["Checkpoint Interval"] = 2  # what a run killed at the time limit had done
    return doc


def summarise(path, seconds):
    with h5py.File(path, "r") as f:
        status = f["/input"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        h = {k: f["/history/" + k][...] for k in ("load", "iterations", "linear_iterations", "cutbacks")}
    load = h["load"]
    peak = float(load.max()) if load.size else 0.0
    ipeak = int(np.argmax(load)) if load.size else 0
    post = 1.0 - float(load[-1]) / peak if peak > 0 and load.size and ipeak < load.size - 1 else 0.0
    reached = "yes" if status.startswith("completed") and "fell below" in status else "no"
    if status.startswith("running"):
        status = "running"
    where = "" if reached == "yes" else status.split(":", 1)[-1].strip()[:90]
    return {
        "reached": reached,
        "post": post,
        "steps": max(0, load.size - 1),
        "newton": int(h["iterations"].sum()),
        "krylov": int(h["linear_iterations"].sum()),
        "cutbacks": int(h["cutbacks"].sum()),
        "seconds": seconds,
        "peak": peak,
        "where": where,
    }


def status_of(path):
    with h5py.File(path, "r") as f:
        status = f["/input"].attrs["status"]
    return status.decode() if isinstance(status, bytes) else str(status)


def last_seconds(path):
    with h5py.File(path, "r") as f:
        seconds = f["/history/seconds"][...]
    return float(seconds[-1]) if seconds.size else 0.0


def attempt(exe, ranks, work, tag, yml, timeout, resume):
    """Runs one combination to its end or to `timeout` seconds of run time in all. With `resume`, a
    finished result is read back and a run killed at an earlier limit continues from its checkpoint."""
    result, checkpoint = os.path.join(work, tag + ".h5"), os.path.join(work, tag + ".checkpoint.h5")
    if resume and os.path.exists(result) and not status_of(result).startswith("running"):
        return summarise(result, last_seconds(result))
    cmd, elapsed = [exe, "run", yml], 0.0
    if resume and os.path.exists(checkpoint):
        elapsed = last_seconds(checkpoint)
        cmd = [exe, "run", "--restart", os.path.basename(checkpoint)]
    else:
        for stale in (result, checkpoint):
            if os.path.exists(stale):
                os.remove(stale)
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    start = time.time()
    try:
        if timeout - elapsed <= 0:
            raise subprocess.TimeoutExpired(cmd, 0)
        subprocess.run(cmd, cwd=work, stdout=open(os.path.join(work, tag + ".log"), "a" if elapsed else "w"),
                       stderr=subprocess.STDOUT, timeout=timeout - elapsed)
        return summarise(result, elapsed + time.time() - start)
    except subprocess.TimeoutExpired:
        if os.path.exists(checkpoint):
            r = summarise(checkpoint, timeout)
        else:
            r = {"reached": "no", "post": 0, "steps": 0, "newton": 0, "krylov": 0, "cutbacks": 0,
                 "seconds": timeout, "peak": 0, "where": ""}
        r["where"] = "time limit %.0f s (as of its last checkpoint)" % timeout
        return r


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("base")
    ap.add_argument("--mesofrac", default="build/bin/mesofrac")
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--work", default="stability")
    ap.add_argument("--only", default="Secant,Tangent")
    ap.add_argument("--line-searches", default="None,Backtrack")
    ap.add_argument("--controls", default="CMOD,Displacement,Load")
    ap.add_argument("--timeout", type=float, default=3600)
    ap.add_argument("--resume", action="store_true",
                    help="keep finished runs; continue runs stopped at an earlier time limit from their checkpoints")
    ap.add_argument("--tangent-solver", default="GMRES+Cholesky", help="Solver/Linear Solver of the tangent runs")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    exe = os.path.abspath(a.mesofrac)
    name = os.path.splitext(os.path.basename(a.base))[0]
    rows = []
    for stiffness in a.only.split(","):
        for line_search in a.line_searches.split(","):
            for control in a.controls.split(","):
                if control.endswith("+ER") and stiffness != "Tangent":
                    continue  # energy release control needs the tangent (an input error otherwise)
                tag = "%s_%s_%s_%s" % (name, stiffness.lower(), line_search.lower(), control.lower().replace("+", "_"))
                yml = os.path.join(a.work, tag + ".yaml")
                with open(yml, "w") as f:
                    yaml.safe_dump(variant(a.base, stiffness, line_search, control, tag + ".h5", a.tangent_solver), f, sort_keys=False)
                r = attempt(exe, a.ranks, a.work, tag, os.path.basename(yml), a.timeout, a.resume)
                r.update(stiffness=stiffness, line_search=line_search, control=control)
                rows.append(r)
                print("%s: %s" % (tag, r), file=sys.stderr, flush=True)
    print("| matrix | line search | control | reached 30 % post-peak | load drop at the end | steps | Newton its | "
          "Krylov its | cut-backs | time [s] | peak [N] | where it stopped |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %s | %s | %.0f %% | %d | %d | %d | %d | %.0f | %.1f | %s |" % (
            r["stiffness"], r["line_search"], r["control"], r["reached"], 100 * r["post"], r["steps"], r["newton"],
            r["krylov"], r["cutbacks"], r["seconds"], r["peak"], r["where"]))


if __name__ == "__main__":
    main()
