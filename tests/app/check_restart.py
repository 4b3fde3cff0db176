#!/usr/bin/python3
"""Kills a `mesofrac run` with SIGKILL after a given step, resumes it with --restart, and checks
that the resumed history equals the uninterrupted run's (every column but the wall time: counts
exactly, the others to --rel-tol of each column's largest magnitude, by default 0: bit for bit),
that the saved states have the same band-edge attributes, and that the kill left no corrupt
result or checkpoint.

usage: check_restart.py MESOFRAC INPUT.yaml REFERENCE.h5 --kill-after STEP [--result run_tiny.h5] [--prefix]
                        [--rel-tol 0] [--residual-rel-tol TOL] [--report-cost]
"""
import argparse
import os
import signal
import subprocess
import sys

import h5py
from result_checks import check, compare_histories, compare_last_damage, failures, report

def main():
    p = argparse.ArgumentParser()
    p.add_argument("mesofrac")
    p.add_argument("input")
    p.add_argument("reference")
    p.add_argument("--kill-after", type=int, default=12)
    p.add_argument("--rel-tol", type=float, default=0.0)
    p.add_argument("--result", default="run_tiny.h5", help="the input's Output/File")
    p.add_argument("--report-cost", action="store_true",
                   help="report the Krylov iteration and factorization totals instead of comparing them (for runs that "
                        "reuse Cholesky factors, Reuse Factors > 0: a resumed run starts with new factors)")
    p.add_argument("--residual-rel-tol", type=float, default=None,
                   help="tolerance of history/residual (the final out-of-balance of each step, round-off sensitive)")
    p.add_argument("--prefix", action="store_true",
                   help="the input stops earlier (Loading/Maximum Steps) than the reference run: compare its steps with the "
                        "reference's first ones")
    a = p.parse_args()
    result = a.result
    checkpoint = result[:-3] + ".checkpoint.h5"
    for f in (result, checkpoint):
        if os.path.exists(f):
            os.remove(f)
    run = subprocess.Popen([a.mesofrac, "run", a.input], stdout=subprocess.PIPE, text=True)
    killed = False
    for line in run.stdout:
        words = line.split()
        if len(words) > 1 and words[0] == "step" and int(words[1]) >= a.kill_after:
            run.send_signal(signal.SIGKILL)
            killed = True
            break
    run.wait()
    check(killed, "the run was killed after step %d" % a.kill_after)
    check(not os.path.exists(result), "no result file after the kill (it is written at the end)")
    with h5py.File(checkpoint, "r") as f:  # opens: not corrupt
        step = int(f["/checkpoint/scalars"][0])
        check(step >= a.kill_after - 1, "the checkpoint is recent (step %d)" % step)
    resumed = subprocess.run([a.mesofrac, "run", "--restart", checkpoint], stdout=subprocess.PIPE, text=True)
    check(resumed.returncode == 0, "the resumed run succeeded (status %d)" % resumed.returncode)
    check("resumed from" in resumed.stdout, "the resumed run says so")
    check("the effective parameters are not those" not in resumed.stdout, "no parameter-change warning on an unchanged input")
    with h5py.File(result, "r") as f, h5py.File(a.reference, "r") as g:
        compare_histories(f, g, check, a.rel_tol, a.residual_rel_tol, a.report_cost, a.prefix)
        compare_last_damage(f, g, check)
        # The states saved before the kill come back from the checkpoint with their band-edge figures.
        for k in sorted(set(f["/states"].keys()) & set(g["/states"].keys())):
            if k.isdigit():
                for name in ("band_edge_energy_share", "held_interface_contacts", "held_interface_energy_share"):
                    a, b = f["/states/" + k].attrs[name], g["/states/" + k].attrs[name]
                    check(a == b, "state %s: %s %r, uninterrupted %r" % (k, name, a, b))
    report(failures, result)


if __name__ == "__main__":
    main()
