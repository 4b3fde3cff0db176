#!/usr/bin/python3
"""Checks a lean model against the full one on the same meso-structure (Meso-Structure/Placement Band
Width): both runs completed past their peaks with the energy balance within 1 % at every step; up to the
smaller of their largest CMODs (the finite-base gauge across mid-span; unnotched beams have it too), the
peak load, the area under load-CMOD and the dissipated energy agree within the given relative tolerances; the
energy-weighted crack position at the bottom (contacts below the notch tip + 0.1 D) within --crack m; the
lean model has fewer particles.

usage: check_lean_vs_full.py LEAN.h5 FULL.h5 --peak TOL --area TOL --energy TOL --crack METRES
"""
import argparse

import h5py
import numpy as np
from result_checks import check, check_energy_balance, failures, report


def read(path):
    with h5py.File(path, "r") as f:
        status = f["/input"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        h = {k: f["/history/" + k][...] for k in f["/history"].keys()}
        steps = sorted(k for k in f["/states"].keys() if k.isdigit())
        energy = f["/states/" + steps[-1] + "/dissipated_energy"][...]
        centroid = f["/facets/centroid"][...]
        sizes = f["/specimen/sizes"][...]
        particles = int(f["/model/counts"][1]) if f["/model/counts"].shape[0] > 1 else 0
    return status, h, energy, centroid, sizes, particles


def crack_position(energy, centroid, sizes):
    notch, depth = sizes[5], sizes[0]
    bottom = centroid[:, 1] < notch + 0.1 * depth
    return float((energy[bottom] * centroid[bottom, 0]).sum() / max(energy[bottom].sum(), 1e-300))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("lean")
    p.add_argument("full")
    for q in ("peak", "area", "energy", "crack"):
        p.add_argument("--" + q, type=float, required=True)
    a = p.parse_args()
    runs = [read(a.lean), read(a.full)]
    for (status, h, energy, _, _, _), name in zip(runs, ("lean", "full")):
        check(status.startswith("completed"), "the %s run completed (%s)" % (name, status))
        check(h["load"][-1] < 0.9 * h["load"].max(), "the %s run went past its peak" % name)
        check(np.all(np.isfinite(energy)), "the %s run's dissipated energies are finite" % name)
        check_energy_balance(h, check)
    end = min(runs[0][1]["cmod"].max(), runs[1][1]["cmod"].max())
    grid = np.linspace(0, end, 400)
    values = []
    for status, h, energy, centroid, sizes, particles in runs:
        control = np.maximum.accumulate(h["cmod"])  # monotone for the interpolation (a snap-back keeps its maximum)
        values.append({
            "peak": h["load"].max(),
            "area": np.trapz(np.interp(grid, control, h["load"]), grid),
            "energy": np.interp(end, control, h["dissipated_energy"]),
            "crack": crack_position(energy, centroid, sizes),
            "particles": particles,
        })
    lean, full = values
    print("to CMOD %.4g mm: peak %.2f / %.2f N, area %.4g / %.4g N mm, energy %.4g / %.4g mJ, crack %.2f / %.2f mm, particles %d / %d"
          % (end * 1e3, lean["peak"], full["peak"], lean["area"] * 1e3, full["area"] * 1e3, lean["energy"] * 1e3,
             full["energy"] * 1e3, lean["crack"] * 1e3, full["crack"] * 1e3, lean["particles"], full["particles"]))
    for q in ("peak", "area", "energy"):
        change = abs(lean[q] / full[q] - 1)
        check(change <= getattr(a, q), "%s within %g of the full model's (%.4f)" % (q, getattr(a, q), change))
    check(abs(lean["crack"] - full["crack"]) <= a.crack,
          "crack position within %g m of the full model's (%.2g m)" % (a.crack, abs(lean["crack"] - full["crack"])))
    check(0 < lean["particles"] < full["particles"], "the lean model has fewer particles (%d of %d)" % (lean["particles"], full["particles"]))
    report(failures, a.lean)


if __name__ == "__main__":
    main()
