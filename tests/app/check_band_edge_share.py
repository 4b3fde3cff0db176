#!/usr/bin/python3
"""Checks the band-edge check of a `mesofrac run` result: every saved state's
band_edge_energy_share is the share of its dissipated energy in contacts whose centroid lies within
d_max/2 of the band's edges (recomputed here from the facets and the input), and the last state's
share is at least MIN (or at most MAX with --at-most).

usage: check_band_edge_share.py RESULT.h5 MIN [--at-most]
"""
import sys

import h5py
import numpy as np
import yaml
from result_checks import check, failures, report


def main():
    result, bound = sys.argv[1], float(sys.argv[2])
    at_most = "--at-most" in sys.argv[3:]
    with h5py.File(result, "r") as f:
        effective = yaml.safe_load(f["/input/parameters"][()].decode())["mesofrac"]
        d_max = float(effective["Meso-Structure"]["Maximum Grain Diameter"])
        half = 0.5 * float(effective["Specimen"]["Band Width"])
        x = f["/facets/centroid"][:, 0]
        at_edge = half - np.abs(x) < 0.5 * d_max
        steps = sorted(k for k in f["/states"].keys() if k.isdigit())
        shares = []
        for s in steps:
            g = f["/states/" + s]
            energy = g["dissipated_energy"][...]
            total = energy.sum()
            want = energy[at_edge].sum() / total if total > 0 else 0.0
            got = float(g.attrs["band_edge_energy_share"])
            check(abs(got - want) <= 1e-12, "state %s: band_edge_energy_share %.15g, recomputed %.15g" % (s, got, want))
            shares.append(got)
    print("band-edge shares of the saved states: %s" % np.round(shares, 3))
    last = shares[-1]
    if at_most:
        check(last <= bound, "last state's band-edge share %.3f <= %.3f" % (last, bound))
    else:
        check(last >= bound, "last state's band-edge share %.3f >= %.3f" % (last, bound))
    report(failures, result)


if __name__ == "__main__":
    main()
