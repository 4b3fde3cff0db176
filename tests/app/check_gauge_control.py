#!/usr/bin/python3
"""Checks a gauge-controlled `mesofrac run` result: every gauge's opening is recorded per step;
each step was controlled by the gauge that was the largest at the previous committed state, and the
control value is that gauge's opening; the finite-base gauge across mid-span is recorded; energy
balance within 1 %.

usage: check_gauge_control.py RESULT.h5 GAUGE_COUNT
"""
import sys

import h5py
import numpy as np
from result_checks import check, check_energy_balance, failures, report


def main():
    result, count = sys.argv[1], int(sys.argv[2])
    with h5py.File(result, "r") as f:
        h = {k: f["/history/" + k][...] for k in f["/history"].keys()}
    check("gauges" in h and "active_gauge" in h, "the history has the gauges and the active gauge")
    if failures:
        report(failures, result)
        return
    gauges, active, control = h["gauges"], h["active_gauge"].astype(int), h["control"]
    check(gauges.shape == (len(h["step"]), count), "one column per gauge (%s)" % (gauges.shape,))
    check(np.all(np.isfinite(gauges)), "the gauge openings are finite")
    check(active[0] == -1, "no gauge controlled the self-weight step")
    check(len(control) >= 4, "several steps (%d)" % len(control))
    scale = np.abs(control).max()
    for i in range(1, len(control)):
        check(active[i] == int(np.argmax(gauges[i - 1])),
              "step %d: controlled by the largest gauge of step %d (%d, largest %d)" % (i, i - 1, active[i], np.argmax(gauges[i - 1])))
        check(abs(control[i] - gauges[i, active[i]]) <= 1e-9 * scale, "step %d: the control value is that gauge's opening" % i)
    check(np.all(np.diff(control[1:]) > 0), "the control variable increases step by step")
    check(h["cmod"][-1] > 0, "the finite-base gauge across mid-span opens (%.3g m)" % h["cmod"][-1])
    check_energy_balance(h, check)
    report(failures, result)


if __name__ == "__main__":
    main()
