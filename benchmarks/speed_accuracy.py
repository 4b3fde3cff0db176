#!/usr/bin/python3
"""Speed against accuracy of `mesofrac run` (issue 5, item 5): one base input, one knob changed at
a time (discrete band width, minimum grain diameter, maximum step, Newton tolerance), each run to
a CMOD of 0.15 mm. For every run: DOFs, wall time, peak load, area under load-CMOD to 0.15 mm,
dissipated energy at 0.15 mm and the macro-crack position at the bottom; the error of each
quantity relative to the finest value of its knob. Writes a Markdown table (stdout) and a PNG of
time against relative error per knob.

    /usr/bin/python3 benchmarks/speed_accuracy.py BASE.yaml [--mesofrac build/bin/mesofrac]
        [--ranks N] [--work DIR] [--png speed_accuracy.png] [--knobs band,dmin,step,tolerance]

Caveat: the band width and d_min change the meso-structure itself (another particle set from the
same seed), so their "error" mixes discretisation and realization-to-realization scatter.
"""
import argparse
import copy
import os
import subprocess
import sys
import time

import h5py
import numpy as np
import yaml

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

CMOD_END = 1.5e-4  # m: the area and energy are taken up to this CMOD

# knob name -> (input section, key, values from coarsest to finest)
KNOBS = {
    "band": ("Specimen", "Band Width", [0.02, 0.03, 0.04]),
    "dmin": ("Meso-Structure", "Minimum Grain Diameter", [0.006, 0.005, 0.004]),
    "step": ("Loading", "Maximum Increment", [2e-5, 1e-5, 5e-6]),
    "tolerance": ("Solver", "Tolerance", [1e-3, 1e-4, 1e-5]),
}


def variant(base, section, key, value, output):
    doc = copy.deepcopy(base)
    root = doc["mesofrac"]
    root.setdefault(section, {})[key] = value
    loading = root.setdefault("Loading", {})
    loading["Maximum Control"] = CMOD_END
    loading["Stop Fraction"] = 0.01
    out = root.setdefault("Output", {})
    out["File"] = output
    out["Plot"] = False
    out["Checkpoint Interval"] = 0
    return doc


def measure(path):
    with h5py.File(path, "r") as f:
        status = f["/input"].attrs["status"]
        status = status.decode() if isinstance(status, bytes) else str(status)
        h = {k: f["/history/" + k][...] for k in ("cmod", "load", "dissipated_energy", "seconds")}
        dofs = int(f["/model/counts"][0])
        steps = sorted(k for k in f["/states"].keys() if k != "steps")
        centroid = f["/facets/centroid"][...]
        sizes = f["/specimen/sizes"][...]
        energy = f["/states/" + steps[-1] + "/dissipated_energy"][...] if steps else np.zeros(len(centroid))
    cmod, load = h["cmod"], h["load"]
    end = min(CMOD_END, cmod.max())
    grid = np.linspace(0, end, 400)
    area = float(np.trapz(np.interp(grid, cmod, load), grid))
    notch, depth = sizes[5], sizes[0]
    bottom = centroid[:, 1] < notch + 0.1 * depth
    crack = float((energy[bottom] * centroid[bottom, 0]).sum() / max(energy[bottom].sum(), 1e-300))
    return {
        "status": status,
        "dofs": dofs,
        "seconds": float(h["seconds"][-1]),
        "peak": float(load.max()),
        "area": area,
        "dissipated": float(np.interp(end, cmod, h["dissipated_energy"])),
        "crack": crack,
        "reached": cmod.max() >= CMOD_END * (1 - 1e-9),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("base")
    p.add_argument("--mesofrac", default="build/bin/mesofrac")
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--work", default="speed_accuracy_runs")
    p.add_argument("--png", default="speed_accuracy.png")
    p.add_argument("--knobs", default=",".join(KNOBS))
    a = p.parse_args()
    base = yaml.safe_load(open(a.base))
    os.makedirs(a.work, exist_ok=True)
    mesofrac = os.path.abspath(a.mesofrac)
    results = {}
    for knob in a.knobs.split(","):
        if knob not in KNOBS:
            sys.exit("speed_accuracy.py: unknown knob '%s' (allowed: %s)" % (knob, ", ".join(KNOBS)))
        section, key, values = KNOBS[knob]
        for value in values:
            name = "%s_%g" % (knob, value)
            output = name + ".h5"
            if not os.path.exists(os.path.join(a.work, output)):
                with open(os.path.join(a.work, name + ".yaml"), "w") as out:
                    yaml.safe_dump(variant(base, section, key, value, output), out, sort_keys=False)
                command = [mesofrac, "run", name + ".yaml"]
                if a.ranks > 1:
                    command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(a.ranks)] + command
                start = time.time()
                with open(os.path.join(a.work, name + ".log"), "w") as log:
                    subprocess.run(command, cwd=a.work, stdout=log, stderr=subprocess.STDOUT)
                print("%s: %.0f s" % (name, time.time() - start), file=sys.stderr, flush=True)
            results[(knob, value)] = measure(os.path.join(a.work, output))

    print("| knob | value | DOFs | time [s] | peak P [N] | area to 0.15 mm [N mm] | dissipated at 0.15 mm [mJ] | crack x [mm] | "
          "error peak / area / energy (vs finest) | reached 0.15 mm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), constrained_layout=True)
    for knob in a.knobs.split(","):
        section, key, values = KNOBS[knob]
        finest = results[(knob, values[-1])]
        times, errors = [], {q: [] for q in ("peak", "area", "dissipated")}
        for value in values:
            r = results[(knob, value)]
            e = {q: abs(r[q] - finest[q]) / abs(finest[q]) for q in errors}
            print("| %s | %g | %d | %.0f | %.1f | %.2f | %.3f | %.2f | %.2g / %.2g / %.2g | %s |" %
                  (key, value, r["dofs"], r["seconds"], r["peak"], r["area"] * 1e3, r["dissipated"] * 1e3, r["crack"] * 1e3,
                   e["peak"], e["area"], e["dissipated"], "yes" if r["reached"] else "no: " + r["status"][:50]))
            if value != values[-1]:
                times.append(r["seconds"])
                for q in errors:
                    errors[q].append(max(e[q], 1e-6))
        for ax, q in zip(axes, errors):
            ax.loglog(times, errors[q], "o-", label=key)
    for ax, q in zip(axes, ("peak load", "area under load-CMOD to 0.15 mm", "dissipated energy at 0.15 mm")):
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel("relative error vs the finest of the knob")
        ax.set_title(q, fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.savefig(a.png, dpi=120)
    print("wrote " + a.png, file=sys.stderr)


if __name__ == "__main__":
    main()
