#!/usr/bin/python3
"""Checks where an unnotched beam cracked in a `mesofrac run` result: the run completed past its
peak, at least FRACTION of the dissipated energy of the last state lies in contacts within 10 mm of
mid-span, the largest gauge at the end is one of the two central ones, and the energy balance holds
to 1 % at every step.

With --no-held: no saved state has elastic interface contacts that hold a crack (one of them past
a damage of 0.9 under its law and 10 % or more of the energy they would have dissipated under it:
attributes held_interface_contacts and held_interface_energy_share, Finite Elements/Interface
Contacts: Elastic).

usage: check_crack_location.py RESULT.h5 FRACTION [--no-held]
"""
import sys

import h5py
import numpy as np
from result_checks import check, check_energy_balance, failures, report


def main():
    result, fraction = sys.argv[1], float(sys.argv[2])
    with h5py.File(result, "r") as f:
        status = f["/input"].attrs["status"].decode()
        h = {k: f["/history/" + k][...] for k in f["/history"].keys()}
        last = sorted(k for k in f["/states"].keys() if k.isdigit())[-1]
        energy = f["/states/" + last + "/dissipated_energy"][...]
        x = f["/facets/centroid"][:, 0]
        held = [float(f["/states/" + k].attrs["held_interface_energy_share"]) if f["/states/" + k].attrs["held_interface_contacts"] > 0
                else 0.0 for k in f["/states"].keys() if k.isdigit()]
    check(status.startswith("completed"), "the run completed (%s)" % status)
    load = h["load"]
    check(load[-1] < 0.9 * load.max(), "past the peak (last load %.1f N, peak %.1f N)" % (load[-1], load.max()))
    total = energy.sum()
    check(total > 0 and np.all(np.isfinite(energy)), "energy was dissipated (%.3g J), finite" % total)
    central = energy[np.abs(x) < 0.01].sum() / total if total > 0 else 0
    print("dissipated %.4g J, %.3f within 10 mm of mid-span; peak %.1f N; final gauges %s mm"
          % (total, central, load.max(), np.round(1e3 * h["gauges"][-1], 4)))
    check(central >= fraction, "at least %.2f of the dissipated energy within 10 mm of mid-span (%.3f)" % (fraction, central))
    count = h["gauges"].shape[1]
    widest = int(np.argmax(h["gauges"][-1]))
    check(widest in (count // 2 - 1, count // 2), "a central gauge opened most (gauge %d of %d)" % (widest, count))
    if "--no-held" in sys.argv[3:]:
        check(max(held) < 0.1, "the elastic interface contacts hold no crack (held energy share with a cracked one at most %.3f)" % max(held))
    check_energy_balance(h, check)
    report(failures, result)


if __name__ == "__main__":
    main()
