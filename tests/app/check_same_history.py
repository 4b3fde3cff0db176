#!/usr/bin/python3
"""Checks that a `mesofrac run` result has the history of a reference run of the same input on
another number of ranks (or stopped earlier by Loading/Maximum Steps, with --prefix): the same
steps, Newton iterations, cut-backs and control modes, and values equal to --rel-tol of each
column's largest magnitude; the damage of the last stored state equal to the reference's at the
same step. The run itself must have ended as its input says (completed, or Maximum Steps).

usage: check_same_history.py RESULT.h5 REFERENCE.h5 [--rel-tol 1e-9] [--residual-rel-tol TOL]
                             [--report-cost] [--report-newton] [--damage-tol 1e-8] [--prefix]
"""
import argparse

import h5py
import numpy as np
from result_checks import check, check_energy_balance, compare_histories, compare_last_damage, failures, report


def main():
    p = argparse.ArgumentParser()
    p.add_argument("result")
    p.add_argument("reference")
    p.add_argument("--rel-tol", type=float, default=1e-9)
    p.add_argument("--residual-rel-tol", type=float, default=None)
    p.add_argument("--report-cost", action="store_true", help="report the Krylov and factorization totals, do not compare them")
    p.add_argument("--prefix", action="store_true", help="the result may stop earlier than the reference")
    p.add_argument("--report-newton", action="store_true", help="report the Newton iteration and cut-back totals, do not compare them")
    p.add_argument("--damage-tol", type=float, default=1e-8, help="of the last state's damage (absolute)")
    a = p.parse_args()
    with h5py.File(a.result, "r") as f, h5py.File(a.reference, "r") as g:
        status = f["/input"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        check(status.startswith("completed"), "the run completed (%s)" % status)
        for k in f["/history"].keys():
            check(np.all(np.isfinite(f["/history/" + k][...])), "history/%s is finite" % k)
        check_energy_balance({k: f["/history/" + k][...] for k in f["/history"].keys()}, check)
        n = compare_histories(f, g, check, a.rel_tol, a.residual_rel_tol, a.report_cost, a.prefix, a.report_newton)
        compare_last_damage(f, g, check, a.damage_tol)
        print("compared %d steps with %s" % (n, a.reference))
    report(failures, a.result)


if __name__ == "__main__":
    main()
