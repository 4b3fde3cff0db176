#!/usr/bin/python3
"""Two studies of the same items run with different settings, item by item: the time ratio and what
the settings changed in the results (peak load, area to the study's opening, dissipated energy,
macro-crack position, status). Reads each study's summaries.csv (`mesofrac study ... --aggregate`
writes it) and the study.h5 beside it; items present in only one of them are listed and left out of
the figures. Besides the summaries' area (to the study's opening, or to the end of a run that ended
before it) the area under the sigma_N-opening curve is compared up to the smaller of the two runs'
last openings, so that a run which went further is not counted as a change of the response.

    /usr/bin/python3 benchmarks/compare_study_settings.py A/results/summaries.csv B/results/summaries.csv
        [--names A,B]

Prints a Markdown table per item and a summary per geometry: the median and range of the time
ratio B/A and the largest relative changes. Time ratios mean something only when the two studies ran
side by side (at the same time, one rank each), as studies/attempt_rule does.
"""
import argparse
import csv
import os
import statistics
import sys

import h5py
import numpy as np


def read(path):
    if not os.path.isfile(path):
        sys.exit("compare_study_settings: %s does not exist (a study's summaries.csv: `mesofrac study FILE.yaml --aggregate`)" % path)
    with open(path, newline="") as f:
        return {row["item"]: row for row in csv.DictReader(f)}


def curves(summaries_path):
    """item -> (opening, sigma_N) of the study.h5 next to summaries.csv."""
    path = os.path.join(os.path.dirname(os.path.abspath(summaries_path)), "study.h5")
    if not os.path.isfile(path):
        sys.exit("compare_study_settings: no study.h5 next to %s (run `mesofrac study FILE.yaml --aggregate`)" % summaries_path)
    out = {}
    with h5py.File(path, "r") as f:
        for g in f["items"].values():
            item = g["scalars"].attrs["item"]
            item = item.decode() if isinstance(item, bytes) else str(item)
            out[item] = (g["curve_opening"][:], g["curve_nominal_stress"][:])
    return out


def area_to(curve, end):
    w, s = curve
    keep = w <= end
    w2 = np.append(w[keep], end)
    s2 = np.append(s[keep], np.interp(end, w, s))
    return float(np.trapz(s2, w2))


def common_area_change(ca, cb):
    end = min(ca[0][-1], cb[0][-1])
    return relative(area_to(ca, end), area_to(cb, end)), end


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def relative(a, b):
    return (b - a) / a if a else float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("first")
    p.add_argument("second")
    p.add_argument("--names", default="A,B", help="labels of the two studies, comma-separated")
    args = p.parse_args()
    names = args.names.split(",")
    if len(names) != 2:
        sys.exit("compare_study_settings: --names takes two labels separated by a comma, got '%s'" % args.names)
    a, b = read(args.first), read(args.second)
    curve_a, curve_b = curves(args.first), curves(args.second)
    common = [k for k in a if k in b]
    only = sorted(set(a) ^ set(b))
    if not common:
        sys.exit("compare_study_settings: the two studies have no item in common")

    print("| item | status %s / %s | steps | time %s [s] | time %s [s] | ratio | peak load | area | area to the common end (opening) | energy | crack position [mm] |"
          % (names[0], names[1], names[0], names[1]))
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    by_geometry = {}
    for k in common:
        ra, rb = a[k], b[k]
        ta, tb = number(ra, "seconds"), number(rb, "seconds")
        peak, area, energy = (relative(number(ra, key), number(rb, key)) for key in ("peak_load", "area", "dissipated_energy"))
        common_area, end = common_area_change(curve_a[k], curve_b[k])
        changes = [peak, common_area, energy]  # the summary per geometry takes the area to the common end
        crack = 1e3 * (number(rb, "crack_position") - number(ra, "crack_position"))
        print("| %s | %s / %s | %s / %s | %.0f | %.0f | %.2f | %+.2f %% | %+.2f %% | %+.2f %% (%.3f mm) | %+.2f %% | %+.2f |"
              % (k, ra["status"], rb["status"], ra["steps"], rb["steps"], ta, tb, tb / ta,
                 100 * peak, 100 * area, 100 * common_area, 1e3 * end, 100 * energy, crack))
        by_geometry.setdefault(ra["geometry"], []).append((tb / ta, changes, crack, ta, tb))

    print()
    print("| geometry | runs | time ratio %s/%s: median (range) | total time ratio | largest change: peak / area to the common end / energy | largest crack shift [mm] |"
          % (names[1], names[0]))
    print("|---|---|---|---|---|---|")
    everything = []
    for g, rows in by_geometry.items():
        everything += rows
        ratios = [r[0] for r in rows]
        worst = [max(abs(r[1][i]) for r in rows) for i in range(3)]
        print("| %s | %d | %.2f (%.2f-%.2f) | %.2f | %.2f / %.2f / %.2f %% | %.2f |"
              % (g, len(rows), statistics.median(ratios), min(ratios), max(ratios),
                 sum(r[4] for r in rows) / sum(r[3] for r in rows), 100 * worst[0], 100 * worst[1], 100 * worst[2],
                 max(abs(r[2]) for r in rows)))
    print("| all | %d | %.2f | %.2f | | |" % (len(everything), statistics.median(r[0] for r in everything),
                                             sum(r[4] for r in everything) / sum(r[3] for r in everything)))
    if only:
        print("\nitems in one study only (left out): " + ", ".join(only))


if __name__ == "__main__":
    main()
