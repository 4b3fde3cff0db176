"""Checks shared by the result-file checkers."""
import math
import os
import re
import sys

import numpy as np

failures = []


def check(condition, message):
    """Records `message` as a failure unless `condition` holds."""
    if not condition:
        failures.append(message)


def check_xdmf_references(h5, result, check):
    """The XDMF side file of `result` exists and every dataset it refers to is in the HDF5 file."""
    xdmf = os.path.splitext(result)[0] + ".xdmf"
    check(os.path.exists(xdmf), "XDMF file exists")
    if os.path.exists(xdmf):
        for ref in re.findall(r"\.h5:(/[^<]+)<", open(xdmf).read()):
            check(ref in h5, "XDMF reference %s exists" % ref)


def compare_with_gold(values, expected, check, abs_tol=0.0, rel_tol=1e-9):
    """Every gold entry is present and equal: lists elementwise and floats to rel_tol relative (plus
    abs_tol), anything else exactly."""
    for key, want in expected.items():
        got = values.get(key)
        if isinstance(want, list):
            check(got is not None and len(got) == len(want), "gold entry " + key)
            for x, y in zip(got or [], want):
                check(math.isclose(x, y, rel_tol=rel_tol, abs_tol=abs_tol), "%s: %r vs gold %r" % (key, x, y))
        elif isinstance(want, float):
            check(got is not None and math.isclose(got, want, rel_tol=rel_tol, abs_tol=abs_tol),
                  "%s: %r vs gold %r" % (key, got, want))
        else:
            check(got == want, "%s: %r vs gold %r" % (key, got, want))


def check_energy_balance(history, check, tolerance=0.01):
    """External work = elastic + dissipated energy within `tolerance` of the work at every step with
    work done (history: the /history datasets by name)."""
    work = history["external_work"]
    balance = abs(work - history["elastic_energy"] - history["dissipated_energy"])
    worst = max((balance[work > 0] / work[work > 0]).tolist() or [0.0])
    check(worst <= tolerance, "energy balance within %g %% at every step (worst %.3g)" % (100 * tolerance, worst))
    return worst


def report(failures, result):
    """Prints the failures (exit status 1) or a success line."""
    if failures:
        print("FAILED:\n  " + "\n  ".join(failures))
        sys.exit(1)
    print("all checks passed for", result)


COUNT_COLUMNS = ("step", "iterations", "linear_iterations", "cutbacks", "factorizations", "dissipation_control")


def compare_histories(result, reference, check, rel_tol, residual_rel_tol=None, report_cost=False, prefix=False,
                      report_newton=False):
    """The /history of `result` (an open h5py file) equals `reference`'s, every column but the wall
    time: counts exactly (with report_cost the Krylov and factorization totals are printed instead),
    the others to rel_tol of the reference column's largest magnitude over the compared steps. With
    prefix the result may stop earlier (Loading/Maximum Steps): its steps are compared with the
    reference's first ones; with report_newton the Newton iteration and cut-back totals are printed,
    not compared (iterative linear solvers on other rank counts). Returns the number of steps compared."""
    n = len(reference["/history/step"])
    if prefix:
        n = len(result["/history/step"])
        check(n <= len(reference["/history/step"]), "the result has no more steps than the reference (%d)" % n)
    for key in reference["/history"].keys():
        if key == "seconds":
            continue
        x, y = result["/history/" + key][...], reference["/history/" + key][:n]
        if (key in ("linear_iterations", "factorizations") and report_cost) or \
                (key in ("iterations", "cutbacks") and report_newton):
            print("history/%s: total %d vs %d in the reference (not compared)" % (key, x.sum(), y.sum()))
        elif key in COUNT_COLUMNS:
            check(x.shape == y.shape and np.array_equal(x, y), "history/%s equals the reference's" % key)
        else:
            scale = max(np.abs(y).max(), 1e-300)
            worst = np.abs(x - y).max() / scale if x.shape == y.shape else np.inf
            tol = residual_rel_tol if key == "residual" and residual_rel_tol is not None else rel_tol
            check(worst <= tol, "history/%s equals the reference's (%.3g, tolerance %g)" % (key, worst, tol))
            if key == "load":
                print("load: largest difference from the reference %.3g of its largest value" % worst)
    return n


def compare_last_damage(result, reference, check, tol=1e-8):
    """The damage of the result's last stored state equals the reference's state of the same step
    (a state is named after its step)."""
    last = sorted(k for k in result["/states"].keys() if k != "steps")[-1]
    check(last in reference["/states"], "the reference has a state of step %s" % last)
    if last in reference["/states"]:
        dd = np.abs(result["/states/" + last + "/damage"][...] - reference["/states/" + last + "/damage"][...]).max()
        check(dd <= tol, "the damage at step %s equals the reference's (%.3g)" % (last, dd))
