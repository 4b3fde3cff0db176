#!/usr/bin/python3
"""The deterministic scatter of sigma_N at two sizes: per notch ratio, the CoV of sigma_N of the runs used
(completed, or stopped past the peak: end load <= 0.9 P_max, as in the study statistics) in a smaller and a
larger study, and the one-sided F-test of a smaller variance of log sigma_N at the larger size (log: a
comparison of CoVs, not of absolute spreads, since the means differ by the size effect).

    /usr/bin/python3 benchmarks/compare_size_scatter.py studies/D/results/summaries.csv studies/C/results/summaries.csv
"""
import csv
import sys

import numpy as np
from scipy import stats


def used_strengths(path):
    """{notch ratio: (geometry, [sigma_N of the deterministic runs used])}"""
    out = {}
    for r in csv.DictReader(open(path)):
        if r["kind"] != "deterministic":
            continue
        peak, end = float(r["peak_load"]), float(r["end_load"])
        if not (r["status"] == "completed" or (r["status"] == "stopped" and peak > 0 and end <= 0.9 * peak)):
            continue
        ratio = round(float(r["notch_depth"]) / float(r["depth"]), 4)
        out.setdefault(ratio, (r["geometry"], []))[1].append(float(r["nominal_strength"]))
    return out


def main(small_csv, large_csv):
    small, large = used_strengths(small_csv), used_strengths(large_csv)
    print("| a0/D | geometries | runs | CoV of sigma_N smaller -> larger D | F (var log, smaller / larger) | one-sided p |")
    print("|---|---|---|---|---|---|")
    for ratio in sorted(set(small) & set(large), reverse=True):
        (gs, x), (gl, y) = small[ratio], large[ratio]
        if len(x) < 2 or len(y) < 2:
            continue
        x, y = np.array(x), np.array(y)
        f = np.log(x).var(ddof=1) / np.log(y).var(ddof=1)
        p = stats.f.sf(f, len(x) - 1, len(y) - 1)
        print("| %g | %s -> %s | %d, %d | %.3f -> %.3f | %.2f | %.2g |" % (
            ratio, gs, gl, len(x), len(y), x.std(ddof=1) / x.mean(), y.std(ddof=1) / y.mean(), f, p))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: compare_size_scatter.py SMALLER/summaries.csv LARGER/summaries.csv")
    main(sys.argv[1], sys.argv[2])
