"""The findings of EVSB 2015 (section 4) checked on a study result: STEM_findings.md beside the figures.

Each field run is paired with the deterministic run of the same geometry and grain seed (realization i has
the grains of seed `First Seed` + i), so that a pair differs by the field alone. Per geometry and field:
- the paired relative change of P_max, P_field / P_deterministic - 1: mean, standard error, its 95 %
  confidence interval (Student's t) and the two-sided p-value of "no change";
- the scatter: the coefficients of variation of P_max and the one-sided F-test of "the field widens it";
- the crack positions at the bottom: their standard deviations and the Brown-Forsythe test of equal spread.
The verdicts follow the paper's three findings: deep notches (a0/D >= 0.15), the field leaves the mean
peak load unchanged and widens its scatter; unnotched beams, it lowers the mean and spreads the crack
positions; the deterministic scatter comes from the grain positions alone (the only random input of those
runs), reported as its coefficient of variation. Only runs used by the statistics (completed, or stopped
past their peak) enter. A finding is called seen only at the 5 % level; "same sign, not significant" says
what more runs would have to settle.

Over sizes (a study of several sizes, or several studies plotted as one), per notch ratio and kind: sigma_N
at each depth D and its change to the next smaller D (Welch's interval, one-sided p of "sigma_N falls with
size", the size effect every notched and unnotched series of the paper shows).
"""
import math
import os

import numpy as np
from scipy import stats

DEEP_NOTCH = 0.15  # a0/D from which a notch counts as deep (Hoover's a and b notches)
LEVEL = 0.05


def mean_interval(values):
    """(mean, standard error, half-width of the 95 % interval, two-sided p of mean 0, n) of a sample."""
    v = np.asarray(values, float)
    n = len(v)
    if n < 2:
        return (float(v.mean()) if n else math.nan, math.nan, math.nan, math.nan, n)
    se = v.std(ddof=1) / math.sqrt(n)
    half = stats.t.ppf(0.975, n - 1) * se
    p = 2 * stats.t.sf(abs(v.mean()) / se, n - 1) if se > 0 else (0.0 if v.mean() != 0 else 1.0)
    return float(v.mean()), float(se), float(half), float(p), n


def difference_of_means(field, deterministic):
    """Welch's comparison of all runs: (mean_f / mean_d - 1, half-width of its 95 % interval and, both relative to
    mean_d, the two-sided p of equal means). The pairs use only the realizations with a deterministic partner."""
    f, d = np.asarray(field, float), np.asarray(deterministic, float)
    if len(f) < 2 or len(d) < 2 or d.mean() == 0:
        return math.nan, math.nan, math.nan
    vf, vd = f.var(ddof=1) / len(f), d.var(ddof=1) / len(d)
    se = math.sqrt(vf + vd)
    if se == 0:
        return float(f.mean() / d.mean() - 1), 0.0, (1.0 if f.mean() == d.mean() else 0.0)
    dof = (vf + vd) ** 2 / (vf ** 2 / (len(f) - 1) + vd ** 2 / (len(d) - 1))
    difference = f.mean() - d.mean()
    p = 2 * stats.t.sf(abs(difference) / se, dof)
    return float(difference / d.mean()), float(stats.t.ppf(0.975, dof) * se / d.mean()), float(p)


def wider_scatter(field, deterministic):
    """(variance ratio, one-sided p of the F-test that the field's variance is the larger)."""
    f, d = np.asarray(field, float), np.asarray(deterministic, float)
    if len(f) < 3 or len(d) < 3 or d.var(ddof=1) == 0:
        return math.nan, math.nan
    ratio = f.var(ddof=1) / d.var(ddof=1)
    return float(ratio), float(stats.f.sf(ratio, len(f) - 1, len(d) - 1))


def equal_spread_p(a, b):
    """Two-sided p of the Brown-Forsythe test (Levene's about the medians) of equal spread. With two runs a
    side both deviations from the median are equal and the test degenerates (p -> 0): three at least."""
    if len(a) < 3 or len(b) < 3:
        return math.nan
    return float(stats.levene(a, b, center="median").pvalue)


def coefficient_of_variation(values):
    v = np.asarray(values, float)
    return float(v.std(ddof=1) / v.mean()) if len(v) > 1 and v.mean() != 0 else math.nan


def notch_ratio(item):
    return item["notch_depth"] / item["depth"] if item["depth"] > 0 else 0.0


def comparisons(items):
    """One dict per geometry and field kind: the pairs with the deterministic runs and the tests above."""
    out = []
    geometries = sorted({i["geometry"] for i in items})
    for geometry in geometries:
        runs = [i for i in items if i["geometry"] == geometry]
        deterministic = {i["seed"]: i for i in runs if i["kind"] == "deterministic"}
        for kind in sorted({i["kind"] for i in runs} - {"deterministic"}):
            field = {i["seed"]: i for i in runs if i["kind"] == kind}
            seeds = sorted(set(field) & set(deterministic))
            change = [field[s]["peak_load"] / deterministic[s]["peak_load"] - 1 for s in seeds]
            pf = [i["peak_load"] for i in field.values()]
            pd = [i["peak_load"] for i in deterministic.values()]
            xf = [i["crack_position"] for i in field.values()]
            xd = [i["crack_position"] for i in deterministic.values()]
            mean, se, half, p, n = mean_interval(change)
            welch, welch_half, welch_p = difference_of_means(pf, pd)
            ratio, p_wider = wider_scatter(pf, pd)
            out.append(dict(geometry=geometry, kind=kind, notch_ratio=notch_ratio(runs[0]), pairs=n,
                            change=mean, change_se=se, change_half=half, change_p=p,
                            mean_change=welch, mean_change_half=welch_half, mean_change_p=welch_p,
                            field_runs=len(pf), deterministic_runs=len(pd),
                            cov_field=coefficient_of_variation(pf), cov_deterministic=coefficient_of_variation(pd),
                            variance_ratio=ratio, wider_p=p_wider,
                            crack_sd_field=float(np.std(xf, ddof=1)) if len(xf) > 1 else math.nan,
                            crack_sd_deterministic=float(np.std(xd, ddof=1)) if len(xd) > 1 else math.nan,
                            crack_max_field=float(np.max(np.abs(xf))) if xf else math.nan,
                            crack_max_deterministic=float(np.max(np.abs(xd))) if xd else math.nan,
                            spread_p=equal_spread_p(xf, xd)))
    return out


def size_steps(items):
    """One dict per notch ratio, kind and pair of consecutive depths (smaller first): sigma_N at both and the
    change of its mean (Welch, relative to the smaller size) with the one-sided p of a fall."""
    out = []
    series = sorted({(round(notch_ratio(i), 6), i["kind"]) for i in items}, key=lambda s: (-s[0], s[1] != "deterministic", s[1]))
    for ratio, kind in series:
        runs = [i for i in items if round(notch_ratio(i), 6) == ratio and i["kind"] == kind]
        depths = sorted({i["depth"] for i in runs})
        strength = {d: [i["nominal_strength"] for i in runs if i["depth"] == d] for d in depths}
        geometry = {d: sorted({i["geometry"] for i in runs if i["depth"] == d}) for d in depths}
        for small, large in zip(depths, depths[1:]):
            change, half, p = difference_of_means(strength[large], strength[small])
            fall_p = math.nan if math.isnan(p) else (p / 2 if change < 0 else 1 - p / 2)
            out.append(dict(notch_ratio=ratio, kind=kind, depths=(small, large),
                            geometries=(", ".join(geometry[small]), ", ".join(geometry[large])),
                            runs=(len(strength[small]), len(strength[large])),
                            mean=(float(np.mean(strength[small])), float(np.mean(strength[large]))),
                            sd=tuple(float(np.std(strength[d], ddof=1)) if len(strength[d]) > 1 else math.nan for d in (small, large)),
                            cov=(coefficient_of_variation(strength[small]), coefficient_of_variation(strength[large])),
                            change=change, change_half=half, fall_p=fall_p))
    return out


def size_effect_markdown(items):
    """The size-effect table and verdicts; none if the study has one size only."""
    steps = size_steps(items)
    if not steps:
        return []
    lines = ["## Size effect", "",
             "sigma_N (Eq. 9) of the runs used at consecutive depths D of the same notch ratio and kind: mean +- sd "
             "(CoV, runs); change: the larger size's mean / the smaller's - 1 with Welch's 95 % interval; p: one-sided, "
             "of a fall with size.", "",
             "| a0/D | kind | D [mm] | geometries | sigma_N smaller D [MPa] | sigma_N larger D [MPa] | change [95 %] | p of a fall | verdict |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s in steps:
        enough = min(s["runs"]) >= 2 and not math.isnan(s["fall_p"])
        verdict = "too few runs" if not enough else (
            "falls (seen)" if s["change"] < 0 and s["fall_p"] < LEVEL else
            "falls, not significant" if s["change"] < 0 else "does not fall")
        cells = ["%.3g" % s["notch_ratio"], s["kind"], "%.0f -> %.0f" % (1e3 * s["depths"][0], 1e3 * s["depths"][1]),
                 "%s -> %s" % s["geometries"]]
        for k in (0, 1):
            cells.append("%.2f +- %s (%s, %d)" % (s["mean"][k] / 1e6, _number("%.2f", s["sd"][k] / 1e6),
                                                   _number("%.3f", s["cov"][k]), s["runs"][k]))
        cells += ["-" if math.isnan(s["change_half"]) else "%+.1f %% [%+.1f, %+.1f]" % (
                      100 * s["change"], 100 * (s["change"] - s["change_half"]), 100 * (s["change"] + s["change_half"])),
                  _number("%.2g", s["fall_p"]), verdict]
        lines.append("| " + " | ".join(cells) + " |")
    return lines + [""]


def _number(fmt, value):
    """A table cell: '-' where a statistic needs more runs than there are."""
    return "-" if value is None or math.isnan(value) else fmt % value


def _mean_verdict(change, half, p, enough, expected_sign):
    """Verdict on a change of the mean P_max (with its 95 % half-width and two-sided p): expected_sign 0
    (unchanged) or -1 (lowered)."""
    if not enough or math.isnan(p):
        return "too few runs"
    if expected_sign == 0:
        interval = "the 95 %% interval %+.1f..%+.1f %%" % (100 * (change - half), 100 * (change + half))
        return ("seen (%s holds 0)" if change - half <= 0 <= change + half else "not seen (%s excludes 0)") % interval
    one_sided = p / 2 if change < 0 else 1 - p / 2
    if one_sided < LEVEL:
        return "seen (one-sided p = %.2g)" % one_sided
    if change < 0:
        return "same sign, not significant (one-sided p = %.2g)" % one_sided
    return "not seen (the mean rose)" if p < LEVEL else "not seen (a rise, not significant)"


def _both_mean_verdicts(c, expected_sign):
    return "all runs %+.1f %%: %s; paired (%d): %s" % (
        100 * c["mean_change"], _mean_verdict(c["mean_change"], c["mean_change_half"], c["mean_change_p"],
                                              c["field_runs"] >= 3 and c["deterministic_runs"] >= 3, expected_sign),
        c["pairs"], _mean_verdict(c["change"], c["change_half"], c["change_p"], c["pairs"] >= 3, expected_sign))


def _spread_verdict(larger, p):
    if math.isnan(p):
        return "too few runs (3 a side at least)"
    if larger and p < LEVEL:
        return "seen (p = %.2g)" % p
    return ("wider, not significant (p = %.2g)" % p) if larger else ("not seen (p = %.2g)" % p)


def statistics_markdown(groups):
    """The statistics of each geometry and kind (study.h5's groups), as the tables of doc/validation.md."""
    lines = ["| geometry | kind | runs used (completed, stopped, failed) | P_max [N] | CoV | sigma_N [MPa] | area [N mm] "
             "| dissipated [mJ] | crack: mean abs x / sd of x [mm] |", "|---|---|---|---|---|---|---|---|---|"]
    for g in sorted(groups, key=lambda g: (g["geometry"], g["kind"] != "deterministic", g["kind"])):
        p, s = g["peak_load"], g["nominal_strength"]
        lines.append("| %s | %s | %d (%d, %d, %d) | %.0f +- %.0f | %s | %.2f +- %.2f | %.0f +- %.0f | %.1f +- %.1f | %.1f / %.1f |" % (
            g["geometry"], g["kind"], g["used"], g["completed"], g["stopped"], g["failed"], p[0], p[1],
            _number("%.3f", p[1] / p[0] if p[0] > 0 and g["used"] > 1 else math.nan), s[0] / 1e6, s[1] / 1e6,
            1e3 * g["area"][0], 1e3 * g["area"][1], 1e3 * g["dissipated_energy"][0], 1e3 * g["dissipated_energy"][1],
            1e3 * g["crack_distance"][0], 1e3 * g["crack_position"][1]))
    return lines


def findings_markdown(items, source, groups=()):
    cs = comparisons(items)
    lines = ["# Findings of EVSB 2015 on %s" % source, ""]
    if groups:
        lines += ["## Statistics", "", "Mean +- sample sd over the runs used (completed, or stopped past the peak); the "
                  "area under load-opening to 0.15 mm (or the run's end).", ""] + statistics_markdown(groups) + [
                  "", "## Field against deterministic", ""]
    lines += ["All runs: the mean P_max of the field runs / that of the deterministic runs - 1, Welch's 95 %% interval "
             "and p of equal means. Paired: each field run against the deterministic run of its geometry and grain seed "
             "(the realizations with a deterministic partner); change: P_max field / deterministic - 1, mean +- "
             "standard error [95 %% interval], p of no change. CoV of P_max over "
             "all runs used; F: variance ratio field / deterministic, one-sided p. Crack x at the bottom: sd [mm], "
             "largest |x| [mm], Brown-Forsythe p of equal spread. Verdicts at the %g %% level." % (100 * LEVEL), "",
             "| geometry | a0/D | field | runs field / det | mean P_max change, all runs [95 %] (p) | pairs | paired P_max change | p "
             "| CoV det / field | F (p) | crack sd det / field [mm] | largest abs x det / field [mm] | spread p |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cs:
        change = "-" if c["pairs"] < 2 else "%+.1f %% +- %.1f [%+.1f, %+.1f]" % (
            100 * c["change"], 100 * c["change_se"], 100 * (c["change"] - c["change_half"]),
            100 * (c["change"] + c["change_half"]))
        welch = "-" if math.isnan(c["mean_change_p"]) else "%+.1f %% [%+.1f, %+.1f] (%.2g)" % (
            100 * c["mean_change"], 100 * (c["mean_change"] - c["mean_change_half"]),
            100 * (c["mean_change"] + c["mean_change_half"]), c["mean_change_p"])
        cells = [c["geometry"], "%.3g" % c["notch_ratio"], c["kind"], "%d / %d" % (c["field_runs"], c["deterministic_runs"]), welch,
                 "%d" % c["pairs"], change,
                 _number("%.2g", c["change_p"]),
                 "%s / %s" % (_number("%.3f", c["cov_deterministic"]), _number("%.3f", c["cov_field"])),
                 "%s (%s)" % (_number("%.2f", c["variance_ratio"]), _number("%.2g", c["wider_p"])),
                 "%s / %s" % (_number("%.2f", 1e3 * c["crack_sd_deterministic"]), _number("%.2f", 1e3 * c["crack_sd_field"])),
                 "%s / %s" % (_number("%.1f", 1e3 * c["crack_max_deterministic"]), _number("%.1f", 1e3 * c["crack_max_field"])),
                 _number("%.2g", c["spread_p"])]
        lines.append("| " + " | ".join(cells) + " |")
    lines += [""] + size_effect_markdown(items) + ["## The paper's findings", ""]
    deep = [c for c in cs if c["notch_ratio"] >= DEEP_NOTCH]
    unnotched = [c for c in cs if c["notch_ratio"] == 0]
    for c in deep:
        lines.append("- %s (deep notch), %s: mean P_max unchanged: %s; scatter widened (CoV %s -> %s): %s" % (
            c["geometry"], c["kind"], _both_mean_verdicts(c, 0), _number("%.3f", c["cov_deterministic"]), _number("%.3f", c["cov_field"]),
            _spread_verdict(c["variance_ratio"] > 1, c["wider_p"])))
    for c in unnotched:
        lines.append("- %s (unnotched), %s: mean P_max lowered: %s; crack positions spread (sd %s -> %s mm): %s" % (
            c["geometry"], c["kind"], _both_mean_verdicts(c, -1),
            _number("%.1f", 1e3 * c["crack_sd_deterministic"]), _number("%.1f", 1e3 * c["crack_sd_field"]), _spread_verdict(c["crack_sd_field"] > c["crack_sd_deterministic"], c["spread_p"])))
    for geometry in sorted({i["geometry"] for i in items if notch_ratio(i) >= DEEP_NOTCH}):
        p = [i["peak_load"] for i in items if i["geometry"] == geometry and i["kind"] == "deterministic"]
        if len(p) > 1:
            lines.append("- %s (deep notch), deterministic: the scatter of the grain positions alone, CoV of P_max %.3f "
                         "over %d seeds" % (geometry, coefficient_of_variation(p), len(p)))
    if not deep and not unnotched:
        lines.append("- no deep-notch or unnotched geometry with field runs: nothing to check")
    return "\n".join(lines) + "\n", cs


def write_findings(items, groups, source, path):
    """Writes the findings if the items carry their grain seeds; returns the path or None."""
    if any("seed" not in i for i in items):
        print("mesofrac plot: no findings (study.h5 without grain seeds: run `mesofrac study FILE --aggregate` again)")
        return None
    text, _ = findings_markdown(items, source, groups)
    temporary = path + ".part"
    with open(temporary, "w") as f:
        f.write(text)
    os.replace(temporary, path)
    return path
