"""Figures of a study result (DIRECTORY/study.h5 of `mesofrac study`), after EVSB 2015 Figs. 3-11.

STEM_curves.png      sigma_N against the opening per geometry: every run, and the mean of each kind
STEM_size_effect.png sigma_N against D (log-log) per relative notch depth, mean +- sd, with Bazant's type 2
                     size-effect law sigma_N = B f / sqrt(1 + D / D0) fitted to the notched series; beside it
                     the coefficient of variation of sigma_N against D
STEM_cracks.png      macro-crack positions at the bottom (unnotched and shallow notches: Fig. 8)
STEM_profiles.png    g(y) at the peak and at the end, mean +- sd per geometry and kind (Figs. 9-10)
STEM_energies.png    energy dissipated within and beyond +-15 mm of the macro-crack in the bottom 20 mm (Fig. 11)
STEM_findings.md     the statistics, and the paper's findings checked on the runs (mesofrac_study_findings.py)
Deterministic runs (grain positions only) and each field library side by side.
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SCALARS = ["depth", "notch_depth", "peak_load", "nominal_strength", "peak_opening", "area", "dissipated_energy",
           "crack_position", "energy_inside", "energy_outside"]


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_study(f):
    """The completed items and the groups' statistics of an open study.h5."""
    items = []
    for name in sorted(f["/items"].keys()) if "/items" in f else []:
        g = f["/items/" + name]
        a = g["scalars"].attrs
        item = dict(zip(SCALARS, g["scalars"][...]))
        item.update({k: _text(a[k]) for k in ("item", "geometry", "kind", "status")})
        item["used"] = int(a["used"])
        for k in ("seed", "library", "realization"):  # absent in study results written before 2026-12-22
            if k in a:
                item[k] = int(a[k])
        for k in ("curve_opening", "curve_nominal_stress", "profile_heights", "profile_at_end", "profile_at_peak"):
            item[k] = g[k][...] if k in g else None
        items.append(item)
    groups = []
    for name in sorted(f["/groups"].keys()) if "/groups" in f else []:
        g = f["/groups/" + name]
        a = g["peak_load"].attrs
        group = {k: g[k][...] for k in g.keys()}
        group.update({k: _text(a[k]) for k in ("geometry", "kind")})
        group.update({k: float(a[k]) for k in ("depth", "notch_depth")})
        group.update({k: int(a[k]) for k in ("completed", "stopped", "failed", "used")})
        groups.append(group)
    return [i for i in items if i["used"]], groups


def kinds_of(items):
    kinds = []
    for i in items:
        if i["kind"] not in kinds:
            kinds.append(i["kind"])
    return sorted(kinds, key=lambda k: (k != "deterministic", k))


def colour(kind, kinds):
    return "C%d" % kinds.index(kind)


def size_effect_fit(depths, strengths):
    """Bazant's type 2 law sigma_N = B f / sqrt(1 + D / D0): 1 / sigma_N^2 is linear in D. (Bf, D0, R^2 of sigma_N)
    or None with fewer than two sizes or a fit that is not a size effect (slope <= 0)."""
    d, s = np.asarray(depths, float), np.asarray(strengths, float)
    if len(np.unique(d)) < 2:
        return None
    slope, intercept = np.polyfit(d, 1 / s ** 2, 1)
    if slope <= 0 or intercept <= 0:
        return None
    bf, d0 = 1 / math.sqrt(intercept), intercept / slope
    predicted = bf / np.sqrt(1 + d / d0)
    total = ((s - s.mean()) ** 2).sum()
    r2 = 1 - ((s - predicted) ** 2).sum() / total if total > 0 else 1.0
    return bf, d0, r2


def plot_curves(items, kinds, path):
    geometries = sorted({i["geometry"] for i in items})
    cols = min(3, max(1, len(geometries)))
    rows = int(math.ceil(len(geometries) / cols)) if geometries else 1
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), constrained_layout=True, squeeze=False)
    for ax, geometry in zip(axes.flat, geometries):
        for kind in kinds:
            runs = [i for i in items if i["geometry"] == geometry and i["kind"] == kind and i["curve_opening"] is not None]
            for r in runs:
                ax.plot(r["curve_opening"] * 1e3, r["curve_nominal_stress"] / 1e6, color=colour(kind, kinds), lw=0.6, alpha=0.45)
            if runs:
                # The mean on a common opening grid (the path's running maximum, so that a snap-back does not fold
                # the interpolation), of the runs that reached each opening, up to the median of their largest
                # openings (so that one run stopped early does not cut the mean short).
                ends = [np.max(r["curve_opening"]) for r in runs]
                grid = np.linspace(0, float(np.median(ends)), 200)
                curves = np.array([np.where(grid <= end, np.interp(grid, np.maximum.accumulate(r["curve_opening"]),
                                                                    r["curve_nominal_stress"]), np.nan)
                                   for r, end in zip(runs, ends)])
                ax.plot(grid * 1e3, np.nanmean(curves, axis=0) / 1e6, color=colour(kind, kinds), lw=2,
                        label="%s (%d runs), mean" % (kind, len(runs)))
        ax.set_title(geometry, fontsize=9)
        ax.set_xlabel("opening [mm] (CMOD, or the largest gauge)")
        ax.set_ylabel("sigma_N [MPa]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(geometries):]:
        ax.axis("off")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def notch_ratio(group):
    return round(group["notch_depth"] / group["depth"], 4) if group["depth"] > 0 else 0.0


def plot_size_effect(groups, kinds, path):
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.4), constrained_layout=True)
    ratios = sorted({notch_ratio(g) for g in groups if g["used"] > 0}, reverse=True)
    lines = []
    for n, ratio in enumerate(ratios):
        for kind in kinds:
            gs = sorted((g for g in groups if notch_ratio(g) == ratio and g["kind"] == kind and g["used"] > 0),
                        key=lambda g: g["depth"])
            if not gs:
                continue
            d = np.array([g["depth"] for g in gs])
            mean = np.array([g["nominal_strength"][0] for g in gs])
            sd = np.array([g["nominal_strength"][1] for g in gs])
            style = dict(color="C%d" % n, marker="os^vD"[kinds.index(kind) % 5], ls="none", capsize=3)
            ax.errorbar(d * 1e3, mean / 1e6, yerr=sd / 1e6, label="a0/D = %g, %s" % (ratio, kind), **style)
            bx.plot(d * 1e3, np.where(mean > 0, sd / np.where(mean > 0, mean, 1), 0), ls="-", marker=style["marker"], color=style["color"],
                    label="a0/D = %g, %s" % (ratio, kind))
            fit = size_effect_fit(d, mean) if ratio > 0 else None
            if fit:
                bf, d0, r2 = fit
                dd = np.geomspace(d.min() / 1.5, d.max() * 1.5, 50)
                ax.plot(dd * 1e3, bf / np.sqrt(1 + dd / d0) / 1e6, color=style["color"], lw=0.8,
                        ls="-" if kind == "deterministic" else "--")
                lines.append("a0/D %g, %s: Bf = %.3g MPa, D0 = %.3g mm, R^2 = %.3f" % (ratio, kind, bf / 1e6, d0 * 1e3, r2))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("D [mm]")
    ax.set_ylabel("sigma_N [MPa], mean +- sd")
    ax.set_title("size effect" + ("" if lines else " (a fit needs two sizes of a notched series)"), fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    if lines:
        ax.text(0.02, 0.02, "\n".join(lines), transform=ax.transAxes, fontsize=6.5, va="bottom")
    bx.set_xscale("log")
    bx.set_xlabel("D [mm]")
    bx.set_ylabel("coefficient of variation of sigma_N")
    bx.grid(alpha=0.3, which="both")
    bx.legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return lines


def plot_cracks(items, kinds, path):
    shallow = sorted({i["geometry"] for i in items if i["depth"] > 0 and i["notch_depth"] / i["depth"] <= 0.0251})
    geometries = shallow or sorted({i["geometry"] for i in items})
    fig, ax = plt.subplots(figsize=(max(5, 1.4 * len(geometries) + 2), 4), constrained_layout=True)
    for k, kind in enumerate(kinds):
        for n, geometry in enumerate(geometries):
            x = [i["crack_position"] * 1e3 for i in items if i["geometry"] == geometry and i["kind"] == kind]
            ax.plot(np.full(len(x), n + 0.15 * (k - (len(kinds) - 1) / 2)), x, "o", color=colour(kind, kinds), ms=4,
                    label=kind if n == 0 else None)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks(range(len(geometries)))
    ax.set_xticklabels(geometries, fontsize=8)
    ax.set_ylabel("macro-crack position at the bottom, x [mm]")
    ax.set_title("crack positions" + (" (unnotched and shallow notches)" if shallow else ""), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_profiles(groups, kinds, path):
    shown = [g for g in groups if "profile_at_end_mean" in g]
    geometries = sorted({g["geometry"] for g in shown})
    cols = max(1, len(geometries))
    fig, axes = plt.subplots(1, cols, figsize=(3.6 * cols + 1, 4), constrained_layout=True, squeeze=False)
    for ax, geometry in zip(axes.flat, geometries):
        for g in (g for g in shown if g["geometry"] == geometry):
            y = g["profile_heights"] * 1e3
            c = colour(g["kind"], kinds)
            for key, ls, when in (("profile_at_end", "-", "end"), ("profile_at_peak", ":", "peak")):
                if key + "_mean" not in g:
                    continue
                m, s = g[key + "_mean"], g[key + "_sd"]
                ax.plot(m, y, ls=ls, color=c, label="%s, %s (%d)" % (g["kind"], when, g["used"]))
                ax.fill_betweenx(y, m - s, m + s, color=c, alpha=0.12)
        ax.set_title(geometry, fontsize=9)
        ax.set_xlabel("g(y) [J/m^2], mean +- sd")
        ax.set_ylabel("distance from the notch tip [mm]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6.5)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_energies(groups, kinds, path):
    shown = [g for g in groups if g["used"] > 0]
    fig, ax = plt.subplots(figsize=(max(5, 1.1 * len(shown) + 2), 4), constrained_layout=True)
    x = np.arange(len(shown))
    inside = np.array([g["energy_inside"][0] for g in shown]) * 1e3
    outside = np.array([g["energy_outside"][0] for g in shown]) * 1e3
    ax.bar(x - 0.2, inside, 0.4, yerr=[g["energy_inside"][1] * 1e3 for g in shown], label="within +-15 mm of the crack", capsize=2)
    ax.bar(x + 0.2, outside, 0.4, yerr=[g["energy_outside"][1] * 1e3 for g in shown], label="farther", capsize=2)
    ax.set_xticks(x)
    ax.set_xticklabels(["%s\n%s" % (g["geometry"], g["kind"]) for g in shown], fontsize=7)
    ax.set_ylabel("dissipated energy in the bottom 20 mm [mJ], mean +- sd")
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def read_studies(files):
    """The items and groups of several study results (studies of other geometries grown apart, e.g. one per
    size), as one study; a geometry and kind in two of them is refused (which one would be meant?)."""
    items, groups, origin = [], [], {}
    for f in files:
        its, gs = read_study(f)
        for g in gs:
            key = (g["geometry"], g["kind"])
            if key in origin:
                raise SystemExit("mesofrac plot: %s (%s) is in both %s and %s: combine studies of different geometries"
                                 % (key[0], key[1], origin[key], f.filename))
            origin[key] = f.filename
        items += its
        groups += gs
    return items, groups


def plot_study(f, stem):
    """Writes the figures of one study result (or of several: a list of open files); returns their file names."""
    files = f if isinstance(f, list) else [f]
    items, groups = read_studies(files)
    if not items:
        raise SystemExit("mesofrac plot: the study has no run past its peak to plot")
    kinds = kinds_of(items)
    written = []
    for name, draw in (("curves", lambda p: plot_curves(items, kinds, p)),
                       ("size_effect", lambda p: plot_size_effect(groups, kinds, p)),
                       ("cracks", lambda p: plot_cracks(items, kinds, p)),
                       ("profiles", lambda p: plot_profiles(groups, kinds, p)),
                       ("energies", lambda p: plot_energies(groups, kinds, p))):
        path = "%s_%s.png" % (stem, name)
        result = draw(path)
        if name == "size_effect":
            for line in result or []:
                print("mesofrac plot: size effect, " + line)
        written.append(path)
    import mesofrac_study_findings
    findings = mesofrac_study_findings.write_findings(items, groups, " and ".join(x.filename for x in files), "%s_findings.md" % stem)
    return written + ([findings] if findings else [])
