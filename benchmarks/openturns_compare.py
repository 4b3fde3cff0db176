#!/usr/bin/python3
"""Side-by-side comparison with OpenTURNS 1.20 (Debian's python3-openturns), in one run.

1. Karhunen-Loeve set-up on the 2-D 79 x 59 grid (h = l_c/3, l_c = 40 mm, 99 % of the trace):
   OpenTURNS KarhunenLoeveP1Algorithm (dense LAPACK or SPECTRA) against mesofrac's Kronecker
   decomposition (bench_stochastic ot-compare). OpenTURNS' SquaredExponential(theta) is
   exp(-d^2/(2 theta^2)), so theta = l_c/sqrt(2) gives exp(-(d/l_c)^2).
2. Spurious correlation of N = 24 designs, K = 5, 10, 20 standard normal variables, mean of 30
   seeds: OpenTURNS LHSExperiment and SimulatedAnnealingLHS (C2 criterion, default geometric
   profile) against mesofrac's LHS-mean + correlation control.

usage: openturns_compare.py BENCH_STOCHASTIC [--solver spectra|lapack|both]
"""
import argparse
import math
import subprocess
import time

import numpy as np
import openturns as ot


def spurious(design):
    r = np.corrcoef(np.asarray(design), rowvar=False)
    k = r.shape[0]
    off = r[np.triu_indices(k, 1)]
    return math.sqrt(np.mean(off ** 2)), np.max(np.abs(off))


def ours(bench):
    out = subprocess.run([bench, "ot-compare"], capture_output=True, text=True, check=True).stdout
    values = {}
    for line in out.splitlines():
        key, _, value = line.partition("=")
        values[key] = float(value)
    return values


def openturns_kl(solver):
    lc = 0.04
    h = lc / 3
    mesh = ot.IntervalMesher([78, 58]).build(ot.Interval([-0.52, 0.0], [-0.52 + 78 * h, 58 * h]))
    model = ot.SquaredExponential([lc / math.sqrt(2)] * 2, [1.0])
    ot.ResourceMap.SetAsString("KarhunenLoeveP1Algorithm-EigenvaluesSolver", solver)
    algo = ot.KarhunenLoeveP1Algorithm(mesh, model, 0.01)
    if solver == "SPECTRA":
        algo.setNbModes(850)
    start = time.time()
    algo.run()
    seconds = time.time() - start
    result = algo.getResult()
    eigenvalues = np.array(result.getEigenvalues())
    # Retained variance: sum of the KL eigenvalues over the trace of the covariance operator,
    # integral of C(x, x) = 1 over the domain, i.e. its area.
    area = (78 * h) * (58 * h)
    return seconds, len(eigenvalues), eigenvalues.sum() / area


def openturns_lhs(k, seed, annealed):
    ot.RandomGenerator.SetSeed(seed)
    distribution = ot.ComposedDistribution([ot.Normal()] * k)
    lhs = ot.LHSExperiment(distribution, 24, False, True)
    if not annealed:
        return lhs.generate()
    sa = ot.SimulatedAnnealingLHS(lhs, ot.SpaceFillingC2(), ot.GeometricProfile())
    return sa.generate()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("bench")
    p.add_argument("--solver", default="spectra", choices=["spectra", "lapack", "both"])
    a = p.parse_args()
    m = ours(a.bench)
    print("## Karhunen-Loeve set-up, 2-D grid 79 x 59 (4,661 nodes), l_c = 40 mm, h = l_c/3, 99 % of the trace")
    print("| implementation | time [s] | modes | retained variance | time ratio to mesofrac |")
    print("|---|---|---|---|---|")
    t0 = m["mesofrac_kl_79x59_seconds"]
    print("| mesofrac Kronecker (1-D eigenproblems + product sort), nodal EOLE | %.2e | %d | %.4f | 1 |"
          % (t0, m["mesofrac_kl_79x59_modes"], m["mesofrac_kl_79x59_retained"]))
    solvers = {"spectra": ["SPECTRA"], "lapack": ["LAPACK"], "both": ["SPECTRA", "LAPACK"]}[a.solver]
    for solver in solvers:
        seconds, modes, retained = openturns_kl(solver)
        note = " (850-mode cap)" if solver == "SPECTRA" else ""
        print("| OpenTURNS 1.20 KarhunenLoeveP1Algorithm, P1 Galerkin, %s%s | %.1f | %d | %.4f | %.0f |"
              % (solver, note, seconds, modes, retained, seconds / t0))
    print()
    print("## Spurious correlation, N = 24, standard normal, mean of 30 seeds (rho_rms / rho_max, time per design)")
    print("| K | OpenTURNS LHSExperiment | OpenTURNS SimulatedAnnealingLHS (C2) | mesofrac LHS-mean + correlation control |"
          " rms ratio OT-SA / mesofrac |")
    print("|---|---|---|---|---|")
    for k in (5, 10, 20):
        rows = []
        for annealed in (False, True):
            rms, mx, secs = [], [], []
            for seed in range(1, 31):
                start = time.time()
                design = openturns_lhs(k, seed, annealed)
                secs.append(time.time() - start)
                r, x = spurious(design)
                rms.append(r)
                mx.append(x)
            rows.append((np.mean(rms), np.mean(mx), np.mean(secs)))
        mine = (m["mesofrac_sa_K%d_rms" % k], m["mesofrac_sa_K%d_max" % k], m["mesofrac_sa_K%d_seconds" % k])
        cells = ["%.3g / %.3g, %.2g s" % row for row in rows + [mine]]
        print("| %d | %s | %s | %s | %.0f |" % (k, cells[0], cells[1], cells[2], rows[1][0] / mine[0]))


if __name__ == "__main__":
    main()
