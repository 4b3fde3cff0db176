#!/usr/bin/python3
"""End-to-end checks of `mesofrac study` on the tiny study (study_tiny.yaml: 2 geometries x 2 seeds and 2
realizations of a field library, 8 runs of a few seconds each).

usage: study_tests.py MESOFRAC SOURCE_DIR WORK_DIR CASE [--mpirun 'mpirun -np 2 ...']
cases:
  field       build the field library of the study (field_tiny.h5 in WORK_DIR/field)
  run NAME [--ranks-per-run=N]   the whole study in WORK_DIR/NAME (on the ranks of --mpirun, if given)
  agree A B   the summaries of studies A and B are the same, field by field (the run times aside)
  statistics NAME   study.h5 and summaries.csv equal an independent computation from the summaries
  plot NAME SCRIPTS `mesofrac plot DIRECTORY/study.h5` writes the five figures and the findings; the size-effect
              fit recovers a known law; the paired changes equal a computation by hand from summaries.csv, the
              tests' statistics textbook values; two studies as one: the size-effect table's change and Welch
              interval as by hand (SCRIPTS: the directory of mesofrac_plot_study.py)
  resume      the study killed while a run has a checkpoint, then run again: the summaries of `run np1`
  kill-anywhere [N]  killed N times (default 8) anywhere, inside every kind of write too, and started again: the
              summaries and statistics of `run np1`, no torn or wrong summary after any kill
  disk-full   the study on a small file system that fills up: one line, exit 1, the items done kept; with room
              again it completes to the summaries of `run np1` (needs root to mount a tmpfs; else skipped, 77)
  items       every item alone (--item N), then --aggregate: the summaries and statistics of `run np1`
  failure     a study with an item that cannot run: it is recorded as failed with its reason, the rest completes
  lone-fault  (2 ranks, one group) a run that throws on one rank only: the study aborts with one line instead of
              hanging; thrown on both ranks it is the item's failure; run again, the study completes
  identify    synthetic "measured" means of beam_notched.yaml at the default f_t, G_t; `mesofrac identify` from
              15 % off (identify_start.yaml) recovers them within 2 %; bad identification input refused
  bad-input   unknown geometry, realization beyond the library, missing library, bad --item, a geometry that is
              not a run input: one line, exit 2, nothing written
"""
import csv
import glob
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "app"))
from kill_anywhere import kill_until_complete, partial_files  # noqa: E402 (the shared harness of tests/app)
from small_filesystem import small_filesystem  # noqa: E402

failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def prepare(src, work, name, study="study_tiny.yaml"):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for f in ("beam_notched.yaml", "beam_unnotched.yaml", "field_tiny.yaml", study):
        shutil.copy(os.path.join(src, f), d)
    shutil.copy(os.path.join(work, "field", "field_tiny.h5"), d)
    return d


def run(cmd, cwd, mpirun=None, env=None, timeout=None):
    full = (shlex.split(mpirun) if mpirun else []) + cmd
    p = subprocess.run(full, cwd=cwd, capture_output=True, text=True, env=env, timeout=timeout)
    sys.stdout.write(p.stdout)
    sys.stderr.write(p.stderr)
    return p


def read_summaries(directory):
    out = {}
    for path in sorted(glob.glob(os.path.join(directory, "items", "*.summary.h5"))):
        with h5py.File(path, "r") as f:
            g = f["/summary"]
            s = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in g.attrs.items()}
            for k in g.keys():
                if k != "format":
                    s[k] = g[k][...]
        out[s["item"]] = s
    return out


def list_states(listing):
    """{item name: state} from the rows of `mesofrac study --list` (its last column)."""
    return {l.split()[1]: l.split()[-1] for l in listing.stdout.splitlines() if l and not l.startswith("#")}


def same_summaries(a, b, what):
    check(sorted(a) == sorted(b), "%s: the same items (%d and %d)" % (what, len(a), len(b)))
    for item in sorted(set(a) & set(b)):
        differ = []
        for k in sorted(set(a[item]) | set(b[item])):
            if k == "seconds":
                continue
            x, y = a[item].get(k), b[item].get(k)
            equal = (x is not None and y is not None and np.array_equal(np.asarray(x), np.asarray(y)))
            if not equal:
                differ.append(k)
        check(not differ, "%s: %s identical%s" % (what, item, "" if not differ else " (differ: %s)" % ", ".join(differ)))


def case_field(mesofrac, src, work, args):
    d = os.path.join(work, "field")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    shutil.copy(os.path.join(src, "field_tiny.yaml"), d)
    p = run([mesofrac, "field", "field_tiny.yaml"], d)
    check(p.returncode == 0 and os.path.exists(os.path.join(d, "field_tiny.h5")), "the field library was built")


def case_run(mesofrac, src, work, args):
    name = args.pop(0)
    d = prepare(src, work, name)
    if args and args[0].startswith("--ranks-per-run="):
        with open(os.path.join(d, "study_tiny.yaml"), "a") as f:
            f.write("    Ranks Per Run: %d\n" % int(args.pop(0).split("=")[1]))
    p = run([mesofrac, "study", "study_tiny.yaml"], d, args.mpirun)
    check(p.returncode == 0, "the study ran (exit %d)" % p.returncode)
    s = read_summaries(os.path.join(d, "study_tiny"))
    check(len(s) == 8, "8 summaries (%d)" % len(s))
    for item, x in sorted(s.items()):
        check(x["status"] == "completed", "%s completed (%s: %s)" % (item, x["status"], x["reason"]))
        check(x["peak_state_step"] == x["peak_step"] and x["peak_step"] > 0,
              "%s: g(y) at the peak is of the peak step's state (%d, %d)" % (item, x["peak_state_step"], x["peak_step"]))
        check(np.all(np.isfinite([v for k, v in x.items() if isinstance(v, (float, np.floating))])), "%s: finite numbers" % item)
    lines = [l for l in p.stdout.splitlines() if l.startswith("study: [")]
    check(len(lines) == 8, "one progress line per run (%d)" % len(lines))
    check(not glob.glob(os.path.join(d, "study_tiny", "items", "*.checkpoint.h5")), "no checkpoint left behind")
    # The library the study built from its field input is the one `mesofrac field` builds.
    with h5py.File(os.path.join(d, "study_tiny", "fields", "field_tiny.h5"), "r") as a, \
            h5py.File(os.path.join(work, "field", "field_tiny.h5"), "r") as b:
        names = []
        b["/field"].visit(lambda n: names.append(n) if isinstance(b["/field/" + n], h5py.Dataset) else None)
        same = all(np.array_equal(a["/field/" + n][...], b["/field/" + n][...]) for n in names)
        check(len(names) > 3 and same, "the study's field library equals mesofrac field's (%d datasets)" % len(names))
    check(not glob.glob(os.path.join(d, "study_tiny", "items", "*_s4.h5")), "result files not kept (Keep Result Files: false)")


def case_agree(mesofrac, src, work, args):
    a, b = args.pop(0), args.pop(0)
    same_summaries(read_summaries(os.path.join(work, a, "study_tiny")), read_summaries(os.path.join(work, b, "study_tiny")),
                   "%s against %s" % (a, b))


def case_statistics(mesofrac, src, work, args):
    d = os.path.join(work, args.pop(0), "study_tiny")
    s = read_summaries(d)
    labels = {-1: "deterministic", 0: "field_tiny"}
    groups = {}
    with h5py.File(os.path.join(d, "study.h5"), "r") as f:
        stored = {}
        for g in f["/groups"].keys():
            a = f["/groups/" + g + "/peak_load"].attrs
            key = (a["geometry"].decode() if isinstance(a["geometry"], bytes) else a["geometry"],
                   a["kind"].decode() if isinstance(a["kind"], bytes) else a["kind"])
            stored[key] = {k: f["/groups/" + g + "/" + k][...] for k in f["/groups/" + g].keys()}
            stored[key]["used"] = int(a["used"])
        for name in f["/items"].keys():
            a = f["/items/" + name + "/scalars"].attrs
            x = s[a["item"].decode() if isinstance(a["item"], bytes) else a["item"]]
            check(all(int(a[k]) == int(x[k]) for k in ("seed", "library", "realization")),
                  "study.h5 item %s: seed, library and realization of its summary" % name)
    for x in s.values():
        groups.setdefault((x["geometry"], labels[int(x["library"])]), []).append(x)
    check(sorted(groups) == sorted(stored), "the same groups (%s)" % sorted(stored))
    for key, runs in groups.items():
        if key not in stored:
            continue
        # The runs used: completed, or stopped with the last load at most 90 % of the peak.
        done = [r for r in runs if r["status"] == "completed" or (r["status"] == "stopped" and r["end_load"] <= 0.9 * r["peak_load"])]
        check(stored[key]["used"] == len(done), "%s: %d runs used" % (key, len(done)))
        for q in ("peak_load", "nominal_strength", "peak_opening", "area", "dissipated_energy", "crack_position", "energy_inside",
                  "energy_outside"):
            v = np.array([r[q] for r in done], dtype=float)
            mean, sd = v.mean(), (v.std(ddof=1) if len(v) > 1 else 0.0)
            got = stored[key][q]
            check(abs(got[0] - mean) <= 1e-12 * abs(mean) + 1e-300 and abs(got[1] - sd) <= 1e-9 * abs(sd) + 1e-300,
                  "%s %s: mean %.6g sd %.6g (stored %.6g %.6g)" % (key, q, mean, sd, got[0], got[1]))
        profiles = np.array([r["profile_at_end"] for r in done])
        check(np.allclose(stored[key]["profile_at_end_mean"], profiles.mean(axis=0), rtol=1e-12, atol=0),
              "%s: g(y) at the end, mean" % (key,))
        check(np.allclose(stored[key]["profile_at_end_sd"], profiles.std(axis=0, ddof=1), rtol=1e-9, atol=1e-300),
              "%s: g(y) at the end, sd" % (key,))
    with open(os.path.join(d, "summaries.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == len(s), "summaries.csv: a row per summary (%d)" % len(rows))
    for r in rows:
        x = s[r["item"]]
        ok = all(float(r[q]) == float(x[q]) for q in ("peak_load", "area", "dissipated_energy", "crack_position", "seconds"))
        check(ok and r["status"] == x["status"] and r["reason"] == x["reason"], "summaries.csv: %s as its summary" % r["item"])


def case_plot(mesofrac, src, work, args):
    d = os.path.join(work, args.pop(0))
    sys.path.insert(0, args.pop(0))
    import mesofrac_plot_study
    p = run([mesofrac, "plot", os.path.join("study_tiny", "study.h5")], d)
    check(p.returncode == 0, "mesofrac plot of the study (exit %d)" % p.returncode)
    for name in ("curves", "size_effect", "cracks", "profiles", "energies"):
        png = os.path.join(d, "study_tiny", "study_%s.png" % name)
        check(os.path.exists(png) and os.path.getsize(png) > 10000, "%s written" % os.path.basename(png))
    depths = np.array([0.04, 0.093, 0.215, 0.5])
    law = 3.1e6 / np.sqrt(1 + depths / 0.12)
    bf, d0, r2 = mesofrac_plot_study.size_effect_fit(depths, law)
    check(abs(bf / 3.1e6 - 1) < 1e-9 and abs(d0 / 0.12 - 1) < 1e-9 and abs(r2 - 1) < 1e-12,
          "the type 2 fit recovers Bf = 3.1 MPa, D0 = 120 mm (%.6g, %.6g, R^2 %.6f)" % (bf, d0, r2))
    check(mesofrac_plot_study.size_effect_fit([0.04, 0.04], [2e6, 2.1e6]) is None, "no fit from one size")
    check_findings(os.path.join(d, "study_tiny"))
    check_combined_plot(mesofrac, d)


def check_combined_plot(mesofrac, d):
    """Two study results plotted as one: a copy of the study as if of beams twice as deep (other names), so
    that the notched series has two sizes and the size-effect law is fitted; the same study twice refused."""
    big = os.path.join(d, "study_big.h5")
    shutil.copy(os.path.join(d, "study_tiny", "study.h5"), big)
    with h5py.File(big, "r+") as f:
        for name in list(f["/groups"].keys()):
            a = f["/groups/" + name + "/peak_load"].attrs
            a["geometry"] = np.bytes_(_text(a["geometry"]).replace(".yaml", "_big.yaml"))
            a["depth"] = 2 * a["depth"]
            a["notch_depth"] = 2 * a["notch_depth"]
            strength = f["/groups/" + name + "/nominal_strength"]
            strength[...] = strength[...] * np.array([0.8, 0.8])  # a size effect: sigma_N lower at twice the depth
        names = __import__("mesofrac_plot_study").SCALARS
        for name in list(f["/items"].keys()):
            scalars = f["/items/" + name + "/scalars"]
            a = scalars.attrs
            a["geometry"] = np.bytes_(_text(a["geometry"]).replace(".yaml", "_big.yaml"))
            a["item"] = np.bytes_(_text(a["item"]) + "_big")
            values = scalars[...]
            for key, factor in (("depth", 2), ("notch_depth", 2), ("nominal_strength", 0.8)):
                values[names.index(key)] *= factor
            scalars[...] = values
    p = run([mesofrac, "plot", os.path.join("study_tiny", "study.h5"), "study_big.h5", "--output", "combined"], d)
    check(p.returncode == 0 and os.path.exists(os.path.join(d, "combined_size_effect.png")),
          "two study results plotted as one (exit %d)" % p.returncode)
    check("size effect, a0/D 0.3, deterministic: Bf" in p.stdout, "the size-effect law fitted over the two sizes")
    text = open(os.path.join(d, "combined_findings.md")).read() if os.path.exists(os.path.join(d, "combined_findings.md")) else ""
    check(all(text.count("| %s | %s |" % (g, r)) == 1 for g, r in (("beam_notched.yaml", "0.3"), ("beam_notched_big.yaml", "0.3"),
                                                                    ("beam_unnotched.yaml", "0"), ("beam_unnotched_big.yaml", "0"))),
          "the findings of both, a row per geometry")
    check(all(text.count("| %s | %s |" % (g, k)) == 1 for g in ("beam_notched.yaml", "beam_notched_big.yaml")
              for k in ("deterministic", "field_tiny")), "the statistics of both, a row per geometry and kind")
    check_size_effect_table(d, text)
    p = run([mesofrac, "plot", os.path.join("study_tiny", "study.h5"), os.path.join("study_tiny", "study.h5"), "--output", "twice"], d)
    check(p.returncode != 0 and "is in both" in p.stdout + p.stderr, "the same geometry in two study results refused")
    p = run([mesofrac, "plot", os.path.join("study_tiny", "study.h5"), "study_big.h5"], d)
    check(p.returncode != 0 and "needs --output" in p.stdout + p.stderr, "combining without --output refused")


def check_size_effect_table(d, text):
    """The findings' size-effect rows of the combined study: sigma_N of the copy is 0.8 times the study's, at
    twice the depth, so the change is -20 % for every series, and Welch's interval is that of the values by hand."""
    with open(os.path.join(d, "study_tiny", "summaries.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "completed" or float(r["end_load"]) <= 0.9 * float(r["peak_load"])]
    from scipy import stats
    for geometry, ratio in (("beam_notched.yaml", "0.3"), ("beam_unnotched.yaml", "0")):
        small = np.array([float(r["nominal_strength"]) for r in rows if r["geometry"] == geometry and r["library"] == "-1"])
        large = 0.8 * small
        vs, vl = small.var(ddof=1) / len(small), large.var(ddof=1) / len(large)
        dof = (vs + vl) ** 2 / (vs ** 2 / (len(small) - 1) + vl ** 2 / (len(large) - 1))
        half = stats.t.ppf(0.975, dof) * np.sqrt(vs + vl) / small.mean()
        depth = 1e3 * float(next(r["depth"] for r in rows if r["geometry"] == geometry))
        row = "| %s | deterministic | %.0f -> %.0f | %s -> %s |" % (ratio, depth, 2 * depth, geometry, geometry.replace(".yaml", "_big.yaml"))
        cells = "| -20.0 %% [%+.1f, %+.1f] |" % (100 * (-0.2 - half), 100 * (-0.2 + half))
        line = next((l for l in text.splitlines() if l.startswith(row)), "")
        check(cells in line, "size effect, %s deterministic: %s... %s (Welch by hand: %s)" % (ratio, row, line[len(row):], cells))


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def check_findings(d):
    """study_findings.md and its numbers: the paired changes from summaries.csv by hand, the tests' statistics
    against textbook values."""
    import mesofrac_study_findings as sf
    text = open(os.path.join(d, "study_findings.md")).read()
    check("| beam_notched.yaml | 0.3 | field_tiny | 2 / 2 |" in text and "| beam_unnotched.yaml | 0 | field_tiny | 2 / 2 |" in text,
          "study_findings.md: a row per geometry and field, 2 runs of each kind")
    check("nan" not in text.lower() and "paired (2): too few runs" in text, "study_findings.md: no NaN; 2 pairs called too few")
    with h5py.File(os.path.join(d, "study.h5"), "r") as f:
        for g in f["/groups"].keys():
            a = f["/groups/" + g + "/peak_load"].attrs
            mean, sd = f["/groups/" + g + "/peak_load"][...]
            row = "| %s | %s | %d (%d, %d, %d) | %.0f +- %.0f |" % (_text(a["geometry"]), _text(a["kind"]), a["used"], a["completed"],
                                                                  a["stopped"], a["failed"], mean, sd)
            check(row in text, "study_findings.md: the statistics row %s" % row)
    with open(os.path.join(d, "summaries.csv")) as f:
        rows = list(csv.DictReader(f))
    with h5py.File(os.path.join(d, "study.h5"), "r") as f:
        items, _ = __import__("mesofrac_plot_study").read_study(f)
    computed = {(c["geometry"], c["kind"]): c for c in sf.comparisons(items)}
    for geometry in ("beam_notched.yaml", "beam_unnotched.yaml"):
        det = {r["seed"]: float(r["peak_load"]) for r in rows if r["geometry"] == geometry and r["library"] == "-1"}
        fld = {r["seed"]: float(r["peak_load"]) for r in rows if r["geometry"] == geometry and r["library"] == "0"}
        change = np.array([fld[s] / det[s] - 1 for s in sorted(fld)])
        se = change.std(ddof=1) / np.sqrt(len(change))
        c = computed[(geometry, "field_tiny")]
        # t(0.975, 1 degree of freedom) = 12.7062 (tables)
        check(c["pairs"] == 2 and abs(c["change"] - change.mean()) < 1e-14 and abs(c["change_se"] - se) < 1e-14
              and abs(c["change_half"] / (12.7062 * se) - 1) < 1e-5,
              "%s: paired change %.6f +- %.6f as by hand (%.6f +- %.6f)" % (geometry, c["change"], c["change_se"], change.mean(), se))
    # Welch: field [1..5] (mean 3, var/n 0.5), deterministic [1, 1.5, 2] (mean 1.5, var/n 1/12): se^2 = 7/12,
    # dof = (7/12)^2 / (0.5^2 / 4 + (1/12)^2 / 2) = 5.1579; t = 1.5 / sqrt(7/12)
    change, half, p = sf.difference_of_means([1, 2, 3, 4, 5], [1, 1.5, 2])
    dof = (7 / 12) ** 2 / (0.25 / 4 + (1 / 144) / 2)
    from scipy import stats
    check(abs(change - 1) < 1e-15 and abs(half - stats.t.ppf(0.975, dof) * np.sqrt(7 / 12) / 1.5) < 1e-12
          and abs(p - 2 * stats.t.sf(1.5 / np.sqrt(7 / 12), dof)) < 1e-12 and abs(dof - 5.1579) < 1e-4,
          "difference_of_means: Welch by hand (dof %.4f, p %.6f)" % (dof, p))
    mean, se, half, p, n = sf.mean_interval([1, 2, 3, 4, 5])
    # t(0.975, 4) = 2.776445; t = 3 / sqrt(0.5) = 4.2426 with 4 degrees of freedom: two-sided p = 0.013236
    check(n == 5 and mean == 3 and abs(se - np.sqrt(0.5)) < 1e-15 and abs(half - 2.776445 * np.sqrt(0.5)) < 1e-6
          and abs(p - 0.013236) < 1e-6, "mean_interval: textbook values (half-width %.6f, p %.6f)" % (half, p))
    # F(4, 2): P(F > x) = 1 - (4x / (4x + 2))^2 exactly; variances 2.5 and 0.25, ratio 10
    ratio, p = sf.wider_scatter([1, 2, 3, 4, 5], [1, 1.5, 2])
    check(abs(ratio - 10) < 1e-12 and abs(p - (1 - (40 / 42) ** 2)) < 1e-12, "wider_scatter: F = %.6g, p = %.6g exact" % (ratio, p))
    a, b = [0.0, 1.0, 2.0, 3.0, 10.0], [0.0, 0.1, 0.2, 0.3, 0.4]
    za, zb = np.abs(np.subtract(a, np.median(a))), np.abs(np.subtract(b, np.median(b)))
    z = np.concatenate([za, zb])
    between = 5 * ((za.mean() - z.mean()) ** 2 + (zb.mean() - z.mean()) ** 2)
    within = ((za - za.mean()) ** 2).sum() + ((zb - zb.mean()) ** 2).sum()
    check(abs(sf.equal_spread_p(a, b) - stats.f.sf(between / (within / 8), 1, 8)) < 1e-12 and np.isnan(sf.equal_spread_p(a[:2], b[:2])),
          "equal_spread_p: the ANOVA of the deviations from the medians (Brown-Forsythe); none from two runs a side")


def case_resume(mesofrac, src, work, args):
    d = prepare(src, work, "resume")
    items = os.path.join(d, "study_tiny", "items")
    p = subprocess.Popen([mesofrac, "study", "study_tiny.yaml"], cwd=d, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    killed_in = None
    deadline = time.time() + 300
    while p.poll() is None and time.time() < deadline:
        summaries = glob.glob(os.path.join(items, "*.summary.h5"))
        checkpoints = glob.glob(os.path.join(items, "*.checkpoint.h5"))
        if len(summaries) >= 3 and checkpoints:
            killed_in = os.path.basename(checkpoints[0]).replace(".checkpoint.h5", "")
            p.send_signal(signal.SIGKILL)
            break
        time.sleep(0.02)
    p.wait()
    check(killed_in is not None, "killed while %s had a checkpoint" % killed_in)
    before = len(glob.glob(os.path.join(items, "*.summary.h5")))
    listing = run([mesofrac, "study", "study_tiny.yaml", "--list"], d)
    states = list_states(listing)
    with h5py.File(os.path.join(items, "%s.checkpoint.h5" % killed_in), "r") as f:
        step = int(f["/checkpoint/scalars"][0])
    check(states.get(killed_in) == "checkpoint_at_step_%d" % step and step > 0,
          "--list: the killed item at its checkpoint's step %d (%s)" % (step, states.get(killed_in)))
    check(sum(1 for v in states.values() if v in ("completed", "stopped")) == before and
          sum(1 for v in states.values() if v == "to_run") == 8 - before - 1, "--list: %d done, the others to run" % before)
    q = run([mesofrac, "study", "study_tiny.yaml"], d)
    check(q.returncode == 0, "the resumed study ran (exit %d)" % q.returncode)
    check("%d item(s) done before" % before in q.stdout, "the %d finished items were skipped" % before)
    if killed_in:
        with open(os.path.join(items, killed_in + ".log")) as f:
            check("continuing from" in f.read(), "%s continued from its checkpoint" % killed_in)
    same_summaries(read_summaries(os.path.join(d, "study_tiny")), read_summaries(os.path.join(work, "np1", "study_tiny")),
                   "resumed against uninterrupted")


def case_kill_anywhere(mesofrac, src, work, args):
    """Kill anywhere: the study killed (SIGKILL) at random moments and inside the writes of its field
    library, run checkpoints, run results, summaries and statistics, and started again each time: the
    summaries and statistics of `run np1`; after every kill each summary present reads back whole and
    equals the uninterrupted one (a torn or wrong summary would be taken for a finished item)."""
    kills = int(args[0]) if args else 8
    d = prepare(src, work, "kill_anywhere")
    study_dir = os.path.join(d, "study_tiny")
    items, fields = os.path.join(study_dir, "items"), os.path.join(study_dir, "fields")
    reference = read_summaries(os.path.join(work, "np1", "study_tiny"))
    per_item = sum(float(s["seconds"]) for s in reference.values()) / len(reference)

    def remaining():  # kills at random moments within the next item or two
        return 1.0 + 0.5 * per_item

    def after_kill():
        try:
            now = read_summaries(study_dir)
        except Exception as e:
            check(False, "every summary left by a kill reads back (%s)" % e)
            return "a torn summary"
        for item, s in now.items():
            r = reference.get(item, {})
            differ = [k for k in r if k != "seconds" and not np.array_equal(np.asarray(s.get(k)), np.asarray(r[k]))]
            if differ:
                check(False, "after a kill: %s differs from the uninterrupted one (%s)" % (item, ", ".join(differ)))
        return "%d of %d summaries" % (len(now), len(reference))

    writes = [".summary.h5.partial.", ".checkpoint.h5.partial.", "time"]
    plan = ["field_tiny.h5.partial."] + [(["time"] + writes)[k % 4] for k in range(max(0, kills - 2))] + ["study.h5.partial."]
    # On an idle machine a small write can finish between seeing its temporary file and the kill; then
    # the whole sequence is run again from scratch with other random moments (three rounds at most).
    for seed in (11, 12, 13):
        if seed != 11:
            d = prepare(src, work, "kill_anywhere")
        events, status = kill_until_complete(lambda: [mesofrac, "study", "study_tiny.yaml"], d, [study_dir, items, fields],
                                             plan[:kills], seed, remaining, after_kill, max_occurrence=2)
        for what, seconds, left, note in events:
            print("kill: %-28s after %6.2f s, %s; temporary files then: %s" % (what, seconds, note, ", ".join(left) or "none"))
        done = sum(1 for what, _, _, _ in events if not what.startswith("completed"))
        inside = sum(1 for what, _, left, _ in events if what != "time" and left)
        if inside >= 1:
            break
        print("kill: round %d had no kill inside a write (each write finished first): again" % (seed - 10))
    check(done >= (min(kills, len(plan)) + 1) // 2 and inside >= 1,
          "at least half of %d kills, one inside a write (%d done, %d inside)" % (min(kills, len(plan)), done, inside))
    check(status == 0, "the study completed after the kills (status %d)" % status)
    left = partial_files([d, study_dir, items, fields])
    check(not left, "no temporary file is left (%s)" % ", ".join(left))
    same_summaries(read_summaries(study_dir), reference, "killed %d times against uninterrupted" % done)
    with h5py.File(os.path.join(study_dir, "study.h5"), "r") as a, \
            h5py.File(os.path.join(work, "np1", "study_tiny", "study.h5"), "r") as b:
        for g in b["/groups"].keys():
            for k in b["/groups/" + g].keys():
                check(np.array_equal(a["/groups/" + g + "/" + k][...], b["/groups/" + g + "/" + k][...]),
                      "study.h5 /groups/%s/%s as the uninterrupted study's" % (g, k))


def case_disk_full(mesofrac, src, work, args):
    """The study's directory on a small file system that fills up: one line naming
    the file and the full disk, exit status 1, the summaries done kept (none recorded as failed);
    with room again the study continues to the summaries of `run np1`."""
    d = prepare(src, work, "disk_full")
    disk = os.path.join(d, "disk")
    text = open(os.path.join(d, "study_tiny.yaml")).read().replace("Directory: study_tiny", "Directory: disk/study_tiny")
    open(os.path.join(d, "study_tiny.yaml"), "w").write(text)
    with small_filesystem(disk, 3600):  # the library, a checkpoint (about 1 MB) and a few summaries
        p = run([mesofrac, "study", "study_tiny.yaml"], d)
        lines = [l for l in p.stderr.splitlines() if l.startswith("mesofrac:")]
        check(p.returncode == 1, "full disk: exit status 1 (got %d)" % p.returncode)
        check(len(lines) == 1 and "No space left on device" in lines[0] and "the study stops" in lines[0],
              "full disk: one line naming the full disk (%s)" % (lines[0] if lines else p.stderr))
        done = read_summaries(os.path.join(disk, "study_tiny"))
        check(all(s["status"] != "failed" for s in done.values()), "full disk: no item recorded as failed (%d done)" % len(done))
        subprocess.run(["mount", "-o", "remount,size=65536k", disk], check=True)
        q = run([mesofrac, "study", "study_tiny.yaml"], d)
        check(q.returncode == 0, "with room again the study completes (exit %d)" % q.returncode)
        same_summaries(read_summaries(os.path.join(disk, "study_tiny")),
                       read_summaries(os.path.join(work, "np1", "study_tiny")), "after the full disk against uninterrupted")


def case_items(mesofrac, src, work, args):
    d = prepare(src, work, "items")
    listing = run([mesofrac, "study", "study_tiny.yaml", "--list"], d)
    rows = [l.split() for l in listing.stdout.splitlines() if l and not l.startswith("#")]
    check(len(rows) == 8, "--list: 8 items")
    check(all(r[-1] == "to_run" for r in rows) and "# 0 completed, 0 stopped, 0 failed, 0 with a checkpoint" in listing.stdout
          and "8 to run" in listing.stdout, "--list before any run: every item to run")
    for r in rows:
        p = run([mesofrac, "study", "study_tiny.yaml", "--item", r[0]], d)
        check(p.returncode == 0, "--item %s (%s) ran" % (r[0], r[1]))
    done = read_summaries(os.path.join(d, "study_tiny"))
    listing = run([mesofrac, "study", "study_tiny.yaml", "--list"], d)
    states = list_states(listing)
    check(states == {name: s["status"] for name, s in done.items()}, "--list after the runs: each item's summary status (%s)" % states)
    p = run([mesofrac, "study", "study_tiny.yaml", "--aggregate"], d)
    check(p.returncode == 0 and "statistics of 8 of 8 items" in p.stdout, "--aggregate over 8 items")
    same_summaries(read_summaries(os.path.join(d, "study_tiny")), read_summaries(os.path.join(work, "np1", "study_tiny")),
                   "--item runs against the whole study")
    with h5py.File(os.path.join(d, "study_tiny", "study.h5"), "r") as a, \
            h5py.File(os.path.join(work, "np1", "study_tiny", "study.h5"), "r") as b:
        for g in b["/groups"].keys():
            for k in b["/groups/" + g].keys():
                check(np.array_equal(a["/groups/" + g + "/" + k][...], b["/groups/" + g + "/" + k][...]),
                      "study.h5 /groups/%s/%s as the whole study's" % (g, k))


def case_failure(mesofrac, src, work, args):
    d = prepare(src, work, "failure", "study_failure.yaml")
    shutil.copy(os.path.join(src, "beam_off_field.yaml"), d)
    p = run([mesofrac, "study", "study_failure.yaml"], d)
    check(p.returncode == 1, "exit 1 when an item failed (%d)" % p.returncode)
    s = read_summaries(os.path.join(d, "study_failure"))
    check(len(s) == 4, "every item has a summary (%d)" % len(s))
    failed = [x for x in s.values() if x["status"] == "failed"]
    check(len(failed) == 1 and failed[0]["item"] == "beam_off_field_f0_r0", "one failed: the stochastic run off the field grid")
    if failed:
        check("outside the field grid" in failed[0]["reason"], "its reason is recorded: %s" % failed[0]["reason"])
    check(all(x["status"] == "completed" for x in s.values() if x["status"] != "failed"), "the others completed")
    with h5py.File(os.path.join(d, "study_failure", "study.h5"), "r") as f:
        counts = [(f["/groups/" + g + "/peak_load"].attrs["failed"]) for g in f["/groups"].keys()]
    check(sum(counts) == 1, "study.h5 counts the failure")
    listing = run([mesofrac, "study", "study_failure.yaml", "--list"], d)
    states = list_states(listing)
    check(states.get("beam_off_field_f0_r0") == "failed" and "# 3 completed, 0 stopped, 1 failed" in listing.stdout,
          "--list: the failed item and the counts (%s)" % states)
    again = run([mesofrac, "study", "study_failure.yaml"], d)
    check(again.returncode == 0 and "4 item(s) done before" in again.stdout, "run again: nothing to do (a failure is a result)")


def case_lone_fault(mesofrac, src, work, args):
    """A group of 2 ranks whose run throws on one rank only: the study aborts after the group's wait (it used to
    hang, the other rank inside the run's collectives); the same fault on both ranks is the group's, recorded
    as the item's failure. Then the study completes: the other summaries are those of `run np1`."""
    d = prepare(src, work, "lone_fault")
    with open(os.path.join(d, "study_tiny.yaml"), "a") as f:
        f.write("    Ranks Per Run: 2\n")
    def study_with_fault(fault):
        return run([mesofrac, "study", "study_tiny.yaml"], d, args.mpirun, timeout=300,
                   env=dict(os.environ, MESOFRAC_TEST_ITEM_FAULT=fault))
    started = time.time()
    try:
        p = study_with_fault("beam_notched_s5:1")
    except subprocess.TimeoutExpired:
        check(False, "the study with a fault on one rank ended (it hung for 300 s)")
        return
    lines = [l for l in p.stderr.splitlines() if "failed on rank 1 of its group alone" in l]
    check(p.returncode != 0, "a fault on one rank of a group: the study aborts (exit %d, after %.0f s)" % (p.returncode, time.time() - started))
    check(len(lines) == 1 and "item beam_notched_s5" in lines[0] and "a test fault" in lines[0] and "run it again" in lines[0],
          "one line names the item, the rank and the error: %s" % (lines[0] if lines else "none"))
    s = read_summaries(os.path.join(d, "study_tiny"))
    check(sorted(s) == ["beam_notched_s4", "beam_unnotched_s4"], "the items done before are kept, no other summary (%s)" % sorted(s))
    p = study_with_fault("beam_notched_s5:all")
    s = read_summaries(os.path.join(d, "study_tiny"))
    check(p.returncode == 1 and len(s) == 8, "the fault on both ranks: exit 1 (an item failed), 8 summaries (exit %d, %d)" % (p.returncode, len(s)))
    failed = s.get("beam_notched_s5", {})
    check(failed.get("status") == "failed" and "a test fault" in failed.get("reason", ""),
          "the item failed on the whole group is recorded with its reason (%s)" % failed.get("reason"))
    s.pop("beam_notched_s5", None)
    reference = read_summaries(os.path.join(work, "np1", "study_tiny"))
    reference.pop("beam_notched_s5", None)
    same_summaries(s, reference, "after the faults, against np1")


IDENTIFY = """mesofrac:
  Job: identify
  Identify:
    Geometries: [identify_start.yaml]
    Seeds: [4]
    Measured File: measured.csv
    Area Opening: 0.00005
    Maximum Evaluations: 60
    Relative Tolerance: 0.001
"""


def case_identify(mesofrac, src, work, args):
    d = prepare(src, work, "identify", "study_tiny.yaml")
    shutil.copy(os.path.join(src, "identify_start.yaml"), d)
    with open(os.path.join(d, "truth.yaml"), "w") as f:
        f.write("mesofrac:\n  Job: study\n  Study:\n    Geometries: [beam_notched.yaml]\n    Seeds: [4]\n"
                "    Area Opening: 0.00005\n    Directory: truth\n")
    p = run([mesofrac, "study", "truth.yaml"], d)
    check(p.returncode == 0, "the synthetic measurement ran")
    truth = list(csv.DictReader(open(os.path.join(d, "truth", "summaries.csv"))))[0]
    check(float(truth["area_end"]) == 5e-5, "the area reaches the Area Opening (%s)" % truth["area_end"])
    with open(os.path.join(d, "measured.csv"), "w") as f:
        f.write("geometry,mean_peak_load,mean_area,count\nidentify_start.yaml,%s,%s,1\n" % (truth["peak_load"], truth["area"]))
    with open(os.path.join(d, "identify.yaml"), "w") as f:
        f.write(IDENTIFY)
    p = run([mesofrac, "identify", "identify.yaml"], d)
    check(p.returncode == 0, "mesofrac identify ran (exit %d)" % p.returncode)
    best = {}
    for line in p.stdout.splitlines():
        for name in ("Tensile Strength", "Tensile Fracture Energy"):
            if line.strip().startswith(name + ":"):
                best[name] = float(line.split(":")[1].split("(")[0])
    for name, value in (("Tensile Strength", 2.5e6), ("Tensile Fracture Energy", 30.0)):
        got = best.get(name, float("nan"))
        check(abs(got / value - 1) <= 0.02, "%s recovered within 2 %%: %.6g against %.6g (started 15 %% off)" % (name, got, value))
    rows = list(csv.DictReader(open(os.path.join(d, "identification.csv"))))
    check(len(rows) >= 3 and "objective" in rows[0], "identification.csv has every evaluation (%d)" % len(rows))
    # Bad identification input: one line, exit 2, before any run.
    for what, text, measured, expected in (
            ("a geometry not in the measured file", IDENTIFY, "geometry,mean_peak_load,mean_area,count\nDa,1200,0.2,3\n",
             "measured file"),
            ("a measured value that is not a number", IDENTIFY, "geometry,mean_peak_load,mean_area,count\nidentify_start.yaml,x,0.2,3\n",
             "line 2 column 2"),
            ("an unknown parameter", IDENTIFY.replace("    Seeds: [4]\n", "    Seeds: [4]\n    Parameters: [Density]\n"), None,
             "Parameters")):
        with open(os.path.join(d, "bad.yaml"), "w") as f:
            f.write(text)
        if measured:
            with open(os.path.join(d, "bad.csv"), "w") as f:
                f.write(measured)
            with open(os.path.join(d, "bad.yaml"), "w") as f:
                f.write(text.replace("measured.csv", "bad.csv"))
        q = run([mesofrac, "identify", "bad.yaml"], d)
        lines = [l for l in q.stderr.splitlines() if l.strip()]
        check(q.returncode == 2 and len(lines) == 1 and expected in lines[0], "%s: exit 2, one line (%s)" % (what, " | ".join(lines)))


def case_bad_input(mesofrac, src, work, args):
    d = prepare(src, work, "bad")
    shutil.copy(os.path.join(src, "field_tiny.yaml"), d)
    base = open(os.path.join(d, "study_tiny.yaml")).read()
    cases = [
        ("unknown geometry", base.replace("[beam_notched.yaml, beam_unnotched.yaml]", "[Xa]"), [], "Geometries[0]"),
        ("Hoover geometry without a base input", base.replace("[beam_notched.yaml, beam_unnotched.yaml]", "[Da]"), [],
         "Base Input"),
        ("realization beyond the library", base.replace("Realizations: 2", "Realizations: 9"), [], "holds 8 realizations"),
        ("missing library", base.replace("Field Inputs: [field_tiny.yaml]", "Libraries: [missing.h5]"), [], "missing.h5"),
        ("missing field input", base.replace("[field_tiny.yaml]", "[missing.yaml]"), [], "missing.yaml"),
        ("a field input that is a run input", base.replace("[field_tiny.yaml]", "[beam_notched.yaml]"), [], "Field Inputs[0]"),
        ("a geometry that is not a run input", base.replace("[beam_notched.yaml, beam_unnotched.yaml]",
                                                            "[beam_notched.yaml, field_tiny.yaml]"), [], "Job: run"),
        ("no runs", base.replace("    Seeds: [4, 5]\n", "").replace("Realizations: 2", "Realizations: 0")
         .replace("      Field Inputs: [field_tiny.yaml]  # the study builds the library once (study_tiny/fields/field_tiny.h5)\n", ""),
         [], "a study needs runs"),
        ("item out of range", base, ["--item", "8"], "0..7"),
        ("unknown flag", base, ["--frobnicate"], "--list"),
    ]
    for what, text, flags, expected in cases:
        with open(os.path.join(d, "bad.yaml"), "w") as f:
            f.write(text)
        p = run([mesofrac, "study", "bad.yaml"] + flags, d)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        check(p.returncode == 2, "%s: exit 2 (%d)" % (what, p.returncode))
        check(len(lines) == 1 and expected in lines[0], "%s: one line naming it (%s)" % (what, " | ".join(lines)))
        check(not os.path.exists(os.path.join(d, "study_tiny")), "%s: nothing written" % what)


def main():
    argv = sys.argv[1:]
    mpirun = None
    if "--mpirun" in argv:
        i = argv.index("--mpirun")
        mpirun = argv[i + 1]
        del argv[i:i + 2]
    mesofrac, src, work, case = argv[:4]

    class Args(list):
        pass
    args = Args(argv[4:])
    args.mpirun = mpirun
    os.makedirs(work, exist_ok=True)
    {"field": case_field, "run": case_run, "plot": case_plot, "identify": case_identify, "agree": case_agree, "statistics": case_statistics, "resume": case_resume, "kill-anywhere": case_kill_anywhere, "disk-full": case_disk_full,
     "items": case_items, "failure": case_failure, "lone-fault": case_lone_fault, "bad-input": case_bad_input}[case](os.path.abspath(mesofrac), src, work, args)
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
