#!/usr/bin/python3
"""Checks a `mesofrac field` result file: layout, finite values, XDMF references, physics
identities that must hold exactly, and regression values.

usage: check_field_result.py RESULT.h5 [--gold GOLD.json] [--write-gold GOLD.json]
"""
import argparse
import json

import h5py
import numpy as np
from result_checks import check, check_xdmf_references, compare_with_gold, failures, report

def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("result")
    p.add_argument("--gold")
    p.add_argument("--write-gold")
    a = p.parse_args()
    with h5py.File(a.result, "r") as f:
        check(text(f["/input"].attrs["format"]).startswith("mesofrac field result"), "format attribute")
        params = text(f["/input/parameters"][()])
        check("mesofrac:" in params and "Trace Fraction" in params, "effective parameters stored")
        modes = f["/field/modes/eigenvalues"][...]
        counts = f["/field/grid/counts"][...]
        retained = modes.sum() / np.prod(counts)
        check(abs(retained - f["/field"].attrs["trace fraction retained"]) < 1e-12, "retained trace fraction")
        check(retained >= f["/field"].attrs["trace fraction requested"], "trace fraction reached")
        check(np.all(np.diff(modes) <= 0), "modes sorted by eigenvalue")
        lengths = f["/field/correlation_lengths"][...]
        target = f["/field/target_correlation_lengths"][...]
        scale = f["/field/marginal"].attrs["gaussian length scale"]
        check(np.allclose(lengths, scale * target, rtol=1e-14, atol=0), "Gaussian lengths = fitted scale x target")
        check(f["/field/marginal"].attrs["max |rho_H - target| with fit"]
              <= f["/field/marginal"].attrs["max |rho_H - target| without fit"], "the Nataf fit does not worsen")
        xi = f["/field/coefficients"][...]
        check(xi.shape == (xi.shape[0], modes.size), "coefficients shape R x M")
        sampling = text(f["/field/coefficients"].attrs["sampling"])
        if sampling.startswith("LHS"):
            check(np.abs(xi.mean(axis=0)).max() < 1e-12, "LHS coefficients have zero mean per mode")
        names = sorted(f["/evaluation/gaussian"].keys())
        indices = f["/evaluation/realizations"][...]
        check(names == ["realization_%04d" % i for i in indices], "one dataset per evaluated realization")
        variance = f["/evaluation/eole_variance"][...]
        check(np.all(np.isfinite(variance)) and variance.max() <= 1 + 1e-12 and variance.min() > 0, "EOLE variance in (0, 1]")
        gold = {}
        for name in names:
            g = f["/evaluation/gaussian/" + name][...]
            h = f["/evaluation/transformed/" + name][...]
            check(np.all(np.isfinite(g)) and np.all(np.isfinite(h)), "finite values in " + name)
            check(g.shape == variance.shape and h.shape == variance.shape, "shapes of " + name)
            # H = F^-1(Phi(G)) is increasing in G: the ranks agree exactly.
            order = np.argsort(g.ravel(), kind="stable")
            check(np.all(np.diff(h.ravel()[order]) >= 0), "H increasing in G for " + name)
            gold[name] = [float(v) for v in g.ravel()[:: max(1, g.size // 7)][:7]]
            gold[name + "/H"] = [float(v) for v in h.ravel()[:: max(1, h.size // 7)][:7]]
        check_xdmf_references(f, a.result, check)
    if a.write_gold:
        json.dump(gold, open(a.write_gold, "w"), indent=1)
    if a.gold:
        compare_with_gold(gold, json.load(open(a.gold)), check, abs_tol=1e-12)
    report(failures, a.result)


if __name__ == "__main__":
    main()
