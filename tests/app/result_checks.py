"""Checks shared by the result-file checkers."""
import math
import os
import re
import sys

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
