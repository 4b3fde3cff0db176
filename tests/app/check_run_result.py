#!/usr/bin/python3
"""Checks a `mesofrac run` result file: it completed, no NaN, the control went up step by step,
external work = elastic + dissipated energy within 1 % at every step, damage in [0, 1], the
per-facet dissipated energy of the last state sums to the history's, the load fell below the stop
fraction after the peak, and regression values (peak load, CMOD at the peak, dissipated energy
where the load fell to the stop fraction of the peak) within the stated tolerance, which covers the solver tolerances and 1 vs 2 ranks.
With --energy-release: the control goes up only until the run switched to energy release control
(Loading/Dissipation Control), every later step is marked so and dissipates energy, none changes
the load by more than half of it (a far-away equilibrium down the secant), and the CMOD went back at
least once (a snap-back was followed). With --control-fallback N as well: exactly N steps after the
switch were taken under the control instead (Loading/Control Fallback), each moving the control variable
forward and dissipating energy, each followed by energy release control again; the CMOD need not go back.

usage: check_run_result.py RESULT.h5 [--gold GOLD.json] [--write-gold GOLD.json] [--rel-tol 2e-3]
                           [--stop-fraction 0.7] [--energy-release [--control-fallback N]] [--max-newton-iterations N]
"""
import argparse
import json

import h5py
import numpy as np
from result_checks import check, check_energy_balance, check_xdmf_references, compare_with_gold, failures, report

def dissipated_at_load(h, peak, load):
    """The dissipated energy where the load first falls to `load` after the peak, interpolated
    linearly in the load between the two steps around it: unlike the last step's value it does not
    depend on how far the last step overshoots the stop load (0.6 % on the energy release run)."""
    after = np.nonzero(h["load"][peak:] < load)[0]
    i = peak + int(after[0]) if after.size else len(h["load"]) - 1
    p0, p1 = h["load"][i - 1], h["load"][i]
    t = (p0 - load) / (p0 - p1) if p0 != p1 else 1.0
    return float(h["dissipated_energy"][i - 1] + t * (h["dissipated_energy"][i] - h["dissipated_energy"][i - 1]))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("result")
    p.add_argument("--gold")
    p.add_argument("--write-gold")
    p.add_argument("--rel-tol", type=float, default=2e-3)
    p.add_argument("--expect-stopped", action="store_true", help="the run had to stop early (a failing configuration)")
    p.add_argument("--stop-fraction", type=float, default=0.7)
    p.add_argument("--energy-release", action="store_true")
    p.add_argument("--control-fallback", type=int, default=0,
                   help="with --energy-release: this many steps after the switch were taken under the control")
    p.add_argument("--max-newton-iterations", type=int,
                   help="the accepted steps took at most this many Newton iterations in all (a wrong tangent costs iterations)")
    a = p.parse_args()
    with h5py.File(a.result, "r") as f:
        status = f["/input"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        if a.expect_stopped:
            check(status.startswith("stopped: "), "the run says why it stopped (%s)" % status)
        else:
            check(status.startswith("completed"), "the run completed (%s)" % status)
        h = {k: f["/history/" + k][...] for k in f["/history"].keys()}
        for k, v in h.items():
            check(np.all(np.isfinite(v)), "history/%s is finite" % k)
        check(len(h["step"]) >= (1 if a.expect_stopped else 5), "enough steps (%d)" % len(h["step"]))
        if a.max_newton_iterations is not None:
            total = int(h["iterations"].sum())
            check(total <= a.max_newton_iterations,
                  "at most %d Newton iterations in the accepted steps (%d)" % (a.max_newton_iterations, total))
        controlled = h["dissipation_control"] != 0
        if a.energy_release:
            switch = int(np.argmax(controlled)) if controlled.any() else len(controlled)
            check(controlled.any(), "the run switched to energy release control")
            fallback = np.nonzero(~controlled[switch:])[0] + switch
            check(len(fallback) == a.control_fallback, "%d step(s) after the switch under the control (%s), %d expected"
                  % (len(fallback), ", ".join(str(int(h["step"][i])) for i in fallback), a.control_fallback))
            for i in fallback:
                check(h["control"][i] > h["control"][i - 1], "step %d under the control moves it forward" % h["step"][i])
                check(i + 1 == len(controlled) or controlled[i + 1], "energy release control again after step %d" % h["step"][i])
            check(np.all(np.diff(h["dissipated_energy"][switch - 1:]) > 0), "every step after the switch dissipates energy")
            if not a.expect_stopped and a.control_fallback == 0:
                check(np.any(np.diff(h["cmod"][switch - 1:]) < 0), "the CMOD went back at least once (a snap-back followed)")
            load = h["load"][switch - 1:]
            jump = np.abs(np.diff(load)) / np.abs(load[:-1])
            check(np.all(jump <= 0.5), "no energy release step changes the load by more than half (largest %.3g: a jump down "
                  "the secant)" % jump.max())
        else:
            switch = len(controlled)
            check(not controlled.any(), "no step under energy release control")
        check(np.all(np.diff(h["control"][1:switch]) > 0), "the control variable increases step by step")
        worst = check_energy_balance(h, check)
        peak = int(np.argmax(h["load"]))
        if not a.expect_stopped:
            check(h["load"][-1] < a.stop_fraction * h["load"][peak] + 1e-9, "the load fell below the stop fraction after the peak")
        steps = sorted(k for k in f["/states"].keys() if k != "steps")
        check(len(steps) >= (1 if a.expect_stopped else 2), "states were saved")
        last = f["/states/" + steps[-1]]
        damage = last["damage"][...]
        check(np.all((damage >= 0) & (damage <= 1)), "damage in [0, 1]")
        check(np.all(np.isfinite(last["displacements"][...])), "displacements finite")
        dissipated = last["dissipated_energy"][...].sum()
        check(abs(dissipated - h["dissipated_energy"][-1]) <= 1e-9 * max(1e-30, dissipated),
              "facet dissipation sums to the history's (%.12g vs %.12g)" % (dissipated, h["dissipated_energy"][-1]))
        check(last["damage"].shape[0] == f["/facets/pairs"].shape[0], "one damage value per contact")
        values = {
            "peak_load": float(h["load"][peak]),
            "cmod_at_peak": float(h["cmod"][peak]),
            "contacts": int(f["/facets/pairs"].shape[0]),
        }
        if not a.expect_stopped:
            values["dissipated_energy_at_stop_load"] = dissipated_at_load(h, peak, a.stop_fraction * h["load"][peak])
        check_xdmf_references(f, a.result, check)
    if a.write_gold:
        json.dump(values, open(a.write_gold, "w"), indent=1)
    if a.gold:
        compare_with_gold(values, json.load(open(a.gold)), check, rel_tol=a.rel_tol)
    print("worst energy balance %.3g; peak %.6g N at CMOD %.6g mm; %d steps" % (worst, values["peak_load"],
          values["cmod_at_peak"] * 1e3, len(h["step"]) - 1))
    report(failures, a.result)


if __name__ == "__main__":
    main()
