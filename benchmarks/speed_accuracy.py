#!/usr/bin/python3
"""Speed against accuracy of `mesofrac run` (issue 5, item 5): one base input, one knob changed at
a time (discrete band width, minimum grain diameter, maximum step, Newton tolerance, the largest
damage increment of a contact in a step), each run to
a CMOD of 0.15 mm, for one or several meso-structure seeds; `lean` narrows the band on the widest band's
grains (Meso-Structure/Placement Band Width), a lean model against the full one on one meso-structure. For every run: DOFs, wall time, peak
load, area under load-CMOD to 0.15 mm, dissipated energy at 0.15 mm, and the crack path. Errors
are taken per seed against the finest value of the knob with the same seed (paired), then
averaged over the seeds. Writes a Markdown table (stdout) and a PNG of time against error per knob.

    /usr/bin/python3 benchmarks/speed_accuracy.py BASE.yaml [--mesofrac build/bin/mesofrac]
        [--ranks N] [--work DIR] [--png speed_accuracy.png] [--knobs band,dmin,step,tolerance]
        [--seeds 1,2,3] [--jobs 2] [--run-timeout 600] [--values band=0.03,0.05,0.08]
        [--set "Loading/Damage Increment Target=0.8"]

Runs whose inputs coincide (the base value of every knob) are run once. A run still going after
--run-timeout seconds is stopped and read back from its last checkpoint (every 5 steps); the errors
of a knob value are averaged over the seeds where it and the finest value both reached 0.15 mm. With --jobs 2 two runs share
the machine, so the times are those of a loaded machine (compare them with each other only).

The step and tolerance knobs keep the meso-structure: their errors are those of the method alone,
and the crack-path change is measured facet by facet (half the L1 distance between the
distributions of dissipated energy over the facets at 0.15 mm: 0 = the same crack, 1 = disjoint).
The band width and d_min change the particle set itself: their errors mix discretisation and
realization-to-realization scatter (several seeds show how much), and the crack path is compared
only by its mean position at the bottom.
"""
import argparse
import concurrent.futures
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
import matplotlib.ticker

CMOD_END = 1.5e-4  # m: the area and energy are taken up to this CMOD

# knob name -> (input section, key, values from coarsest to finest, keeps the meso-structure)
KNOBS = {
    "band": ("Specimen", "Band Width", [0.03, 0.04, 0.05], False),
    "dmin": ("Meso-Structure", "Minimum Grain Diameter", [0.006, 0.005, 0.004], False),
    "step": ("Loading", "Maximum Increment", [2e-5, 1e-5, 5e-6], True),
    "tolerance": ("Solver", "Tolerance", [1e-3, 1e-4, 1e-5], True),
    # How far one contact may soften in one step: it sets the step count of a large beam after the peak.
    "damage": ("Solver", "Maximum Damage Increment", [1.0, 0.5, 0.25], True),
    # A lean band on the full band's grains (Meso-Structure/Placement Band Width = the widest value):
    # the particles inside are shared, the facets near the narrower band's planes are not, so the
    # crack is compared by its position at the bottom.
    "lean": ("Specimen", "Band Width", [0.03, 0.04, 0.08], False),
}
# Knobs whose every run also places its grains as in the widest value's band.
SHARED_PLACEMENT = {"lean"}
QUANTITIES = ("peak", "area", "dissipated")


def variant(base, section, key, value, seed, output, placement_band=None):
    doc = copy.deepcopy(base)
    root = doc["mesofrac"]
    root.setdefault(section, {})[key] = value
    if placement_band is not None:
        root.setdefault("Meso-Structure", {})["Placement Band Width"] = placement_band
    root.setdefault("Meso-Structure", {})["Seed"] = seed
    loading = root.setdefault("Loading", {})
    loading["Maximum Control"] = CMOD_END
    loading["Stop Fraction"] = 0.01
    out = root.setdefault("Output", {})
    out["File"] = output
    out["Plot"] = False
    out["Checkpoint Interval"] = 5  # what a run stopped at the time limit had done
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
    if cmod.size == 0:  # stopped before any step (e.g. in the self-weight step)
        nan = float("nan")
        return {"status": status, "dofs": dofs, "seconds": nan, "peak": nan, "area": nan, "dissipated": nan,
                "crack": nan, "energy": energy, "reached": False}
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
        "energy": energy,
        "reached": cmod.max() >= CMOD_END * (1 - 1e-9),
    }


def crack_path_change(a, b):
    """Half the L1 distance between two distributions of dissipated energy over the same facets."""
    if a.shape != b.shape or a.sum() <= 0 or b.sum() <= 0:
        return float("nan")
    return 0.5 * float(np.abs(a / a.sum() - b / b.sum()).sum())


def same_input_key(doc):
    d = copy.deepcopy(doc)
    d["mesofrac"]["Output"].pop("File")
    return yaml.safe_dump(d, sort_keys=True)


def run(mesofrac, ranks, work, name, doc, timeout):
    output = doc["mesofrac"]["Output"]["File"]
    checkpoint = os.path.join(work, name + ".checkpoint.h5")
    if not os.path.exists(os.path.join(work, output)) and os.path.exists(checkpoint):
        r = measure(checkpoint)
        r["status"] = "time limit %.0f s" % timeout
        return r
    if not os.path.exists(os.path.join(work, output)):
        with open(os.path.join(work, name + ".yaml"), "w") as out:
            yaml.safe_dump(doc, out, sort_keys=False)
        command = [mesofrac, "run", name + ".yaml"]
        if ranks > 1:
            command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
        start = time.time()
        try:
            with open(os.path.join(work, name + ".log"), "w") as log:
                subprocess.run(command, cwd=work, stdout=log, stderr=subprocess.STDOUT, timeout=timeout)
        except subprocess.TimeoutExpired:
            print("%s: stopped after %.0f s" % (name, timeout), file=sys.stderr, flush=True)
            r = measure(checkpoint)
            r["status"] = "time limit %.0f s" % timeout
            return r
        print("%s: %.0f s" % (name, time.time() - start), file=sys.stderr, flush=True)
    return measure(os.path.join(work, output))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("base")
    p.add_argument("--mesofrac", default="build/bin/mesofrac")
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--work", default="speed_accuracy_runs")
    p.add_argument("--png", default="speed_accuracy.png")
    p.add_argument("--knobs", default=",".join(KNOBS))
    p.add_argument("--seeds", default="1", help="meso-structure seeds, comma-separated")
    p.add_argument("--jobs", type=int, default=1, help="runs at the same time")
    p.add_argument("--run-timeout", type=float, default=600, help="seconds before a run is stopped")
    p.add_argument("--values", action="append", default=[],
                   help="KNOB=V1,V2,... from coarsest to finest, replacing the knob's built-in values (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="SECTION/KEY=VALUE",
                   help="a change of the base input for every run, e.g. 'Loading/Damage Increment Target=0.8' (repeatable)")
    a = p.parse_args()
    for spec in a.values:
        knob, _, values = spec.partition("=")
        if knob not in KNOBS or not values:
            sys.exit("speed_accuracy.py: --values '%s': expected KNOB=V1,V2,... with KNOB one of %s" % (spec, ", ".join(KNOBS)))
        section, key, _, same_structure = KNOBS[knob]
        KNOBS[knob] = (section, key, [float(v) for v in values.split(",")], same_structure)
    base = yaml.safe_load(open(a.base))
    for spec in a.set:
        path, eq, value = spec.partition("=")
        section, slash, key = path.partition("/")
        if not eq or not slash or not section or not key:
            sys.exit("speed_accuracy.py: --set '%s': expected SECTION/KEY=VALUE" % spec)
        base["mesofrac"].setdefault(section, {})[key] = yaml.safe_load(value)
    seeds = [int(s) for s in a.seeds.split(",")]
    knobs = a.knobs.split(",")
    for knob in knobs:
        if knob not in KNOBS:
            sys.exit("speed_accuracy.py: unknown knob '%s' (allowed: %s)" % (knob, ", ".join(KNOBS)))
    os.makedirs(a.work, exist_ok=True)
    mesofrac = os.path.abspath(a.mesofrac)
    planned, unique = {}, {}  # (knob, value, seed) -> input key; input key -> (name, doc)
    for knob in knobs:
        section, key, values, _ = KNOBS[knob]
        for seed in seeds:
            for value in values:
                name = "%s_%g_seed%d" % (knob, value, seed)
                doc = variant(base, section, key, value, seed, name + ".h5",
                              max(values) if knob in SHARED_PLACEMENT else None)
                k = same_input_key(doc)
                planned[(knob, value, seed)] = k
                unique.setdefault(k, (name, doc))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {k: pool.submit(run, mesofrac, a.ranks, a.work, name, doc, a.run_timeout) for k, (name, doc) in unique.items()}
        measured = {k: f.result() for k, f in futures.items()}
    results = {case: measured[k] for case, k in planned.items()}

    print("| knob | value | seeds compared | DOFs (mean) | time [s] (mean) | peak P [N] | area to 0.15 mm [N mm] | "
          "dissipated at 0.15 mm [mJ] | error vs finest, mean over seeds: peak / area / energy | crack-path change | "
          "runs short of 0.15 mm |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    # One panel per quantity; the crack-path panel measures the facet-by-facet change for knobs that keep
    # the particles and the bottom position for those that change them, so each gets its own panel.
    panels = list(QUANTITIES)
    if any(KNOBS[k][3] for k in knobs):
        panels.append("path")
    if any(not KNOBS[k][3] for k in knobs):
        panels.append("position")
    fig, axes = plt.subplots(1, len(panels), figsize=(4.3 * len(panels), 4), constrained_layout=True)
    for knob in knobs:
        section, key, values, same_structure = KNOBS[knob]
        times, shown = [], []  # mean time and knob value of each plotted point
        errors, spreads = {q: [] for q in QUANTITIES + ("path",)}, {q: [] for q in QUANTITIES + ("path",)}
        for value in values:
            every = [results[(knob, value, s)] for s in seeds]
            # Paired errors only where both runs got to 0.15 mm (areas and energies are taken there).
            paired = [s for s in seeds if results[(knob, value, s)]["reached"] and results[(knob, values[-1], s)]["reached"]]
            rs = [results[(knob, value, s)] for s in paired]
            finest = [results[(knob, values[-1], s)] for s in paired]
            err = {q: [abs(r[q] - f[q]) / abs(f[q]) for r, f in zip(rs, finest)] for q in QUANTITIES}
            if same_structure:
                err["path"] = [crack_path_change(r["energy"], f["energy"]) for r, f in zip(rs, finest)]
                path = "%.3f" % np.mean(err["path"])
            else:
                err["path"] = [abs(r["crack"] - f["crack"]) * 1e3 for r, f in zip(rs, finest)]
                path = "%.2f mm (bottom position)" % np.mean(err["path"])
            if not rs:
                print("| %s | %g | 0 of %d | | | | | | | | no seed with both runs to 0.15 mm |" % (key, value, len(seeds)))
                continue
            mean = lambda q: np.mean([r[q] for r in rs])
            sd = lambda q: np.std([r[q] for r in rs], ddof=1) if len(rs) > 1 else 0.0
            short = ["%d (%s)" % (s, r["status"][:40]) for s, r in zip(seeds, every) if not r["reached"]]
            print("| %s | %g | %s | %.0f | %.0f | %.1f ± %.1f | %.2f ± %.2f | %.3f ± %.3f | %.2g / %.2g / %.2g | %s | %s |" %
                  (key, value, ",".join(str(s) for s in paired), mean("dofs"), mean("seconds"), mean("peak"), sd("peak"), mean("area") * 1e3,
                   sd("area") * 1e3, mean("dissipated") * 1e3, sd("dissipated") * 1e3, np.mean(err["peak"]),
                   np.mean(err["area"]), np.mean(err["dissipated"]), path,
                   "none" if not short else "seed " + ", ".join(short)))
            if value != values[-1]:
                times.append(mean("seconds"))
                shown.append("%g" % value)
                for q in errors:
                    errors[q].append(max(float(np.mean(err[q])), 1e-6))
                    spreads[q].append(float(np.std(err[q], ddof=1)) if len(rs) > 1 else 0.0)
        label = ("lean band, shared grains" if knob in SHARED_PLACEMENT else
                 key + ("" if same_structure else " (new particle set)"))
        for ax, panel in zip(axes, panels):
            if panel in ("path", "position") and (panel == "path") != same_structure:
                continue
            q = "path" if panel == "position" else panel
            ax.errorbar(times, errors[q], yerr=spreads[q], fmt="o-", capsize=3, label=label,
                        color="C%d" % list(KNOBS).index(knob))
            for t, e, v in zip(times, errors[q], shown):
                ax.annotate(v, (t, e), textcoords="offset points", xytext=(4, 4), fontsize=7,
                            color="C%d" % list(KNOBS).index(knob))
    # (An error of exactly 0 is drawn at 1e-6.)
    titles = {"peak": "peak load", "area": "area under load-CMOD to 0.15 mm",
              "dissipated": "dissipated energy at 0.15 mm", "path": "crack-path change (same particles)",
              "position": "crack position at the bottom (new particles)"}
    for ax, panel in zip(axes, panels):
        ax.set_xscale("log")
        ax.set_yscale("log")
        # Plain seconds on the time axis: the default log labels (8.4x10^2, ...) overlap.
        ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(nbins=4))
        ax.xaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.0f"))
        ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        ax.set_xlabel("wall time [s] (mean over seeds)")
        ax.set_ylabel("change [mm], mean ±1 sd over seeds" if panel == "position"
                      else "relative error vs the finest, mean ±1 sd")
        ax.set_title(titles[panel], fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("%s, seeds %s" % (os.path.basename(a.base), a.seeds), fontsize=9)
    fig.savefig(a.png, dpi=120)
    print("wrote " + a.png, file=sys.stderr)


if __name__ == "__main__":
    main()
