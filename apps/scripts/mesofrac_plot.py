#!/usr/bin/python3
"""Plots of mesofrac result files (PNG, matplotlib).

Field results: a z-slice of the first evaluated realization, Gaussian field and H side by side
(grid evaluations), or the points near the plane z (points-file evaluations).
Mesh results: the grains cut by the plane z and the traces of the facets (power-cell faces).
Run results: RESULT_load.png (load against CMOD, or deflection without a notch, with the energy
balance), RESULT_damage.png (damaged contacts of the last saved state seen along z, EVSB 2015
Fig. 4), RESULT_energy.png (dissipated energy profile g(y) in strips 2 tau = 10 mm from the notch
tip, Eq. 10, and the energy dissipated inside and outside +-15 mm of the macro-crack, Fig. 11).
Study results (study.h5 of `mesofrac study`): the figures of mesofrac_plot_study.py (STUDY_curves.png,
STUDY_size_effect.png, STUDY_cracks.png, STUDY_profiles.png, STUDY_energies.png).

Several study results (e.g. one study per size) are plotted as one with --output STEM.

usage: mesofrac_plot.py RESULT.h5 [--output PNG] [--z Z] [--realization INDEX]
       mesofrac_plot.py STUDY1.h5 STUDY2.h5 ... --output STEM
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def attribute(obj, name, default=""):
    """An HDF5 string attribute as str (h5py returns bytes or numpy strings)."""
    value = obj.attrs.get(name, default)
    if isinstance(value, bytes):
        value = value.decode()
    return str(value)


def realization_names(f, index):
    names = sorted(f["/evaluation/transformed"].keys())
    if index is None:
        return names[0]
    wanted = "realization_%04d" % index
    if wanted not in names:
        sys.exit("mesofrac plot: realization %d was not evaluated (have: %s)" % (index, ", ".join(names)))
    return wanted


def plot_field(f, output, z, index):
    name = realization_names(f, index)
    gaussian = f["/evaluation/gaussian/" + name][...]
    transformed = f["/evaluation/transformed/" + name][...]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    if attribute(f["/evaluation"], "points") == "grid":
        origin = f["/evaluation/grid/origin"][...]
        spacing = f["/evaluation/grid/spacing"][...]
        counts = f["/evaluation/grid/counts"][...]
        k = int(round((z - origin[2]) / spacing[2])) if counts[2] > 1 else 0
        k = min(max(k, 0), counts[2] - 1)
        extent = [origin[0], origin[0] + spacing[0] * (counts[0] - 1),
                  origin[1], origin[1] + spacing[1] * (counts[1] - 1)]
        z_used = origin[2] + k * spacing[2]
        for ax, data, title, cmap in ((axes[0], gaussian[k], "Gaussian field", "RdBu_r"),
                                      (axes[1], transformed[k], "H (transformed)", "viridis")):
            im = ax.imshow(data, origin="lower", extent=extent, cmap=cmap, aspect="equal")
            ax.set_title("%s, %s, z = %.4g m" % (title, name.replace("_", " "), z_used))
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            fig.colorbar(im, ax=ax, shrink=0.8)
    else:
        points = f["/evaluation/points"][...]
        zs = points[:, 2]
        tolerance = max(1e-3, 0.02 * (zs.max() - zs.min()))
        near = np.abs(zs - z) <= tolerance
        if not near.any():
            near = np.abs(zs - zs[np.argmin(np.abs(zs - z))]) <= tolerance
        for ax, data, title, cmap in ((axes[0], gaussian, "Gaussian field", "RdBu_r"),
                                      (axes[1], transformed, "H (transformed)", "viridis")):
            sc = ax.scatter(points[near, 0], points[near, 1], c=data[near], s=6, cmap=cmap)
            ax.set_title("%s, %s, |z - %.4g| <= %.2g m" % (title, name.replace("_", " "), z, tolerance))
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.set_aspect("equal")
            fig.colorbar(sc, ax=ax, shrink=0.8)
    fig.savefig(output, dpi=110)
    plt.close(fig)


def plot_mesh(f, output, z):
    """Slice z = const of a meso-structure: grains cut by the plane, and the facets' traces."""
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle

    box = f["/specimen/discrete_box"][...]
    positions = f["/generators/positions"][...]
    radii = f["/generators/radii"][...]
    kinds = f["/generators/kind"][...]
    vertices = f["/facets/polygon_vertices"][...]
    offsets = f["/facets/polygon_offsets"][...]
    segments = []
    for k in range(len(offsets) - 1):
        poly = vertices[offsets[k]:offsets[k + 1]]
        dz = poly[:, 2] - z
        points = []
        for a in range(len(poly)):
            b = (a + 1) % len(poly)
            if (dz[a] < 0) != (dz[b] < 0):
                t = dz[a] / (dz[a] - dz[b])
                points.append(poly[a, :2] + t * (poly[b, :2] - poly[a, :2]))
        if len(points) == 2:
            segments.append(points)
    width = box[3] - box[0]
    height = box[4] - box[1]
    fig, ax = plt.subplots(figsize=(min(14, 2 + 9 * width / max(width, height)), min(12, 2 + 9 * height / max(width, height))),
                           constrained_layout=True)
    ax.add_collection(LineCollection(segments, colors="0.35", linewidths=0.4))
    for p, r in zip(positions[kinds == 0], radii[kinds == 0]):
        dz = abs(p[2] - z)
        if dz < r:
            ax.add_patch(Circle((p[0], p[1]), (r * r - dz * dz) ** 0.5, facecolor="#c8a165", edgecolor="#7a5a2a", lw=0.4))
    nodes = (kinds > 0) & (np.abs(positions[:, 2] - z) < 0.5e-3)
    ax.plot(positions[nodes, 0], positions[nodes, 1], ".", ms=1.5, color="tab:blue")
    sizes = f["/specimen/sizes"][...]
    if sizes[5] > 0:
        ax.plot([0, 0], [0, sizes[5]], color="red", lw=1.2, label="notch")
        ax.legend(loc="upper right")
    ax.set_xlim(box[0], box[3])
    ax.set_ylim(box[1], box[4])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("meso-structure at z = %.4g m: %d grains, %d contacts" % (z, int((kinds == 0).sum()), len(offsets) - 1))
    fig.savefig(output, dpi=130)
    plt.close(fig)


def plot_run(f, output):
    """Load-CMOD curve, damage pattern, dissipated-energy profile of a run result."""
    stem = output[:-len("_load.png")] if output.endswith("_load.png") else os.path.splitext(output)[0]
    h = {k: f["/history/" + k][...] for k in f["/history"].keys()}
    sizes = f["/specimen/sizes"][...]
    depth, thickness, span, notch = sizes[0], sizes[1], sizes[2], sizes[5]
    status = attribute(f["/input"], "status")
    if h["load"].size == 0:
        raise SystemExit("mesofrac plot: the run has no converged step to plot (%s)" % status)
    # Notched: load against CMOD; unnotched: nominal stress sigma_N = 3 P S / (2 b D^2) against the
    # finite-base gauge across mid-span (and the largest of the control gauges, if any).
    x = h["cmod"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    if notch > 0:
        ax.plot(x * 1e3, h["load"] / 1e3, ".-", ms=3)
        ax.set_xlabel("CMOD [mm]")
        ax.set_ylabel("load P [kN]")
    else:
        sigma = 1.5 * h["load"] * span / (thickness * depth ** 2) / 1e6
        ax.plot(x * 1e3, sigma, ".-", ms=3, label="mid-span gauge (CMOD Gauge Length)")
        if "gauges" in h:
            ax.plot(h["gauges"].max(axis=1) * 1e3, sigma, ".-", ms=3, label="largest control gauge")
            ax.legend(fontsize=8)
        ax.set_xlabel("bottom gauge opening [mm]")
        ax.set_ylabel("nominal stress sigma_N [MPa]")
    ax.set_title("peak %.4g kN; %s" % (h["load"].max() / 1e3, status[:60]), fontsize=9)
    ax.grid(alpha=0.3)
    bx.plot(x * 1e3, h["external_work"], label="external work")
    bx.plot(x * 1e3, h["elastic_energy"], label="elastic")
    bx.plot(x * 1e3, h["dissipated_energy"], label="dissipated")
    bx.plot(x * 1e3, h["elastic_energy"] + h["dissipated_energy"], "k:", label="elastic + dissipated")
    bx.set_xlabel("CMOD [mm]" if notch > 0 else "mid-span gauge opening [mm]")
    bx.set_ylabel("energy [J]")
    bx.legend(fontsize=8)
    bx.grid(alpha=0.3)
    fig.savefig(output, dpi=130)
    plt.close(fig)
    written = [output]

    steps = [k for k in f["/states"].keys() if k != "steps"]
    if steps:
        last = f["/states/" + sorted(steps)[-1]]
        damage = last["damage"][...]
        energy = last["dissipated_energy"][...]
        centroid = f["/facets/centroid"][...]
        area = f["/facets/area"][...]
        box = f["/specimen/discrete_box"][...]
        width = box[3] - box[0]
        scale = 7.0 / max(width, depth)
        fig, ax = plt.subplots(figsize=(max(3.5, scale * width) + 1.8, max(3.0, scale * depth) + 0.8), constrained_layout=True)
        ax.locator_params(axis="x", nbins=5)
        order = np.argsort(damage)
        shown = order[damage[order] > 0.01]
        sc = ax.scatter(centroid[shown, 0], centroid[shown, 1], c=damage[shown], s=2e5 * area[shown], cmap="inferno_r",
                        vmin=0, vmax=1)
        fig.colorbar(sc, ax=ax, label="damage D")
        if notch > 0:
            ax.plot([0, 0], [0, notch], color="tab:blue", lw=1.5)
        ax.set_xlim(box[0], box[3])
        ax.set_ylim(0, depth)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("contacts with D > 0.01, step %d (P = %.4g kN)" % (last.attrs["step"], last.attrs["load"] / 1e3), fontsize=9)
        fig.savefig(stem + "_damage.png", dpi=130)
        plt.close(fig)
        written.append(stem + "_damage.png")

        # g(y): dissipated energy per unit ligament area in strips of 2 tau = 10 mm from the notch tip.
        tau = 0.005
        edges = np.arange(notch, depth + 2 * tau, 2 * tau)
        g = [energy[(centroid[:, 1] >= a) & (centroid[:, 1] < b)].sum() / (thickness * (b - a)) for a, b in zip(edges[:-1], edges[1:])]
        bottom = centroid[:, 1] < notch + 0.1 * depth
        crack = (energy[bottom] * centroid[bottom, 0]).sum() / max(energy[bottom].sum(), 1e-300)
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
        ax.step(g, 0.5 * (edges[:-1] + edges[1:]) - notch, where="mid")
        ax.set_xlabel("g(y) [J/m^2] (strips of 10 mm)")
        ax.set_ylabel("distance from the notch tip [m]")
        ax.set_title("macro-crack at the bottom: x = %.3g mm" % (crack * 1e3), fontsize=9)
        ax.grid(alpha=0.3)
        inside, outside, opening = [], [], []
        for k in sorted(steps):
            st = f["/states/" + k]
            e = st["dissipated_energy"][...]
            near = np.abs(centroid[:, 0] - crack) <= 0.015
            inside.append(e[near].sum())
            outside.append(e[~near].sum())
            opening.append(st.attrs["cmod"])
        bx.plot(np.array(opening) * 1e3, inside, "o-", label="within 15 mm of the crack")
        bx.plot(np.array(opening) * 1e3, outside, "s-", label="farther")
        bx.set_xlabel(("CMOD" if notch > 0 else "mid-span gauge opening") + " [mm]")
        bx.set_ylabel("dissipated energy [J]")
        bx.legend(fontsize=8)
        bx.grid(alpha=0.3)
        fig.savefig(stem + "_energy.png", dpi=130)
        plt.close(fig)
        written.append(stem + "_energy.png")
    return written


def is_study_result(f):
    if "/format" not in f or not isinstance(f["/format"], h5py.Dataset):
        return False
    value = f["/format"][()]
    return (value.decode() if isinstance(value, bytes) else str(value)).startswith("mesofrac study result")


def plot_combined_studies(names, output):
    """The figures of several study results as one study (e.g. the D and the C beams: the size effect)."""
    if not output:
        sys.exit("mesofrac plot: combining %d study results needs --output STEM (the figures' common stem)" % len(names))
    files = [h5py.File(name, "r") for name in names]
    try:
        for name, f in zip(names, files):
            if not is_study_result(f):
                sys.exit("mesofrac plot: '%s' is not a study result (only study results can be combined)" % name)
        import mesofrac_plot_study
        print("mesofrac plot: wrote %s" % ", ".join(mesofrac_plot_study.plot_study(files, os.path.splitext(output)[0])))
    finally:
        for f in files:
            f.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("result", nargs="+", help="a result file; or several study results (study.h5) to combine, "
                        "with --output STEM")
    parser.add_argument("--output", help="PNG file (default: RESULT_slice.png); for study results the stem of the figures")
    parser.add_argument("--z", type=float, default=0.0, help="z of the slice, m")
    parser.add_argument("--realization", type=int, help="realization index (default: the first evaluated)")
    args = parser.parse_args()
    for name in args.result:
        if not os.path.exists(name):
            sys.exit("mesofrac plot: no file '%s'" % name)
    if len(args.result) > 1:
        plot_combined_studies(args.result, args.output)
        return
    args.result = args.result[0]
    output = args.output or os.path.splitext(args.result)[0] + "_slice.png"
    with h5py.File(args.result, "r") as f:
        if is_study_result(f):
            import mesofrac_plot_study
            stem = os.path.splitext(args.output)[0] if args.output else os.path.splitext(args.result)[0]
            print("mesofrac plot: wrote %s" % ", ".join(mesofrac_plot_study.plot_study(f, stem)))
            return
        if "/input" not in f:
            sys.exit("mesofrac plot: '%s' is not a mesofrac result file" % args.result)
        fmt = attribute(f["/input"], "format")
        if fmt.startswith("mesofrac field result"):
            plot_field(f, output, args.z, args.realization)
        elif fmt.startswith("mesofrac mesh result"):
            plot_mesh(f, output, args.z)
        elif fmt.startswith("mesofrac run result"):
            if not args.output:
                output = os.path.splitext(args.result)[0] + "_load.png"
            output = ", ".join(plot_run(f, output))
        else:
            sys.exit("mesofrac plot: '%s' is not a mesofrac result file (format '%s')" % (args.result, fmt))
    print("mesofrac plot: wrote %s" % output)


if __name__ == "__main__":
    main()
