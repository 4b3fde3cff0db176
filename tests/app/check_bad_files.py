#!/usr/bin/python3
"""Damaged and foreign files: checkpoints and field libraries that are truncated, have flipped bytes,
are of another kind, of a newer format, or (a checkpoint) of another model are refused with exit
status 2 and one line naming the file, and nothing is written; a flipped byte that HDF5 never reads
(free space) may pass, but then what is read equals the undamaged file (never valid but wrong).

usage: check_bad_files.py MESOFRAC RUN_INPUT.yaml STUDY_SOURCE_DIR   (in a scratch directory)
"""
import os
import random
import re
import shutil
import subprocess
import sys

import h5py
import numpy as np
from result_checks import check, compare_histories, failures, report

RESTART_STEPS, FULL_STEPS = 3, 5


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def refused(what, status, err, name, extra=""):
    lines = [l for l in err.splitlines() if l.startswith("mesofrac:")]
    ok = status == 2 and len(lines) == 1 and len(err.strip().splitlines()) == 1 and name in lines[0] and extra in lines[0]
    check(ok, "%s: refused with exit 2 and one line naming %s (exit %d: %s)" % (what, name, status, err.strip()))
    left = [f for f in os.listdir(".") if ".partial." in f]
    check(not left, "%s: no temporary file left (%s)" % (what, ", ".join(left)))
    return lines[0] if lines else err.strip()


def utf8(text):
    """A fixed-length UTF-8 string as mesofrac writes them (HDF5 does not convert ASCII to UTF-8)."""
    b = text.encode()
    return np.array(b, dtype=h5py.string_dtype("utf-8", len(b)))


def set_source(path, change):
    """Replaces the input stored in a checkpoint (without its checksum: read unchecked, as files written
    before checksums are)."""
    with h5py.File(path, "r+") as f:
        source = change(f["/input/source"][()].decode())
        del f["/input/source"]
        f["/input/source"] = utf8(source)


def damaged_copy(source, target, edit):
    data = bytearray(open(source, "rb").read())
    open(target, "wb").write(edit(data))


def datasets(path):
    """Every dataset and attribute of an HDF5 file, by name (to tell a harmless flip from a harmful one)."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for k, v in obj.attrs.items():
                out[name + "@" + k] = np.asarray(v)
            if isinstance(obj, h5py.Dataset):
                out[name] = np.asarray(obj[...])
        f.visititems(visit)
    return out


def same_content(a, b, prefix=""):
    """The datasets and attributes under `prefix` are the same in both files (what a reader reads)."""
    try:
        x, y = datasets(a), datasets(b)
    except Exception:
        return False
    x = {k: v for k, v in x.items() if k.startswith(prefix)}
    y = {k: v for k, v in y.items() if k.startswith(prefix)}
    return x.keys() == y.keys() and all(np.array_equal(x[k], y[k]) for k in x)


def main():
    mesofrac, run_input, study_src = sys.argv[1:4]
    rng = random.Random(5)
    text = open(run_input).read().replace("    Stop Fraction: 0.7", "    Stop Fraction: 0.7\n    Maximum Steps: %d" % FULL_STEPS)
    text = re.sub(r"\n\s*Plot: true", "", text)
    open("full.yaml", "w").write(text.replace("File: run_tiny.h5", "File: full.h5"))
    open("part.yaml", "w").write(text.replace("Maximum Steps: %d" % FULL_STEPS, "Maximum Steps: %d" % RESTART_STEPS)
                                 .replace("File: run_tiny.h5", "File: part.h5"))
    for name in ("full", "part"):
        status, _, err = run([mesofrac, "run", name + ".yaml"])
        check(status == 0, "%s run (status %d %s)" % (name, status, err.strip()))
    good = "part.checkpoint.h5"  # after step 3 of a run of 5 (its input says 3: resumed, it stops there)
    # A checkpoint whose input asks for 5 steps: the resumed run goes on to step 5, as the full run did.
    shutil.copy(good, "resume.checkpoint.h5")
    set_source("resume.checkpoint.h5", lambda t: t.replace("Maximum Steps: %d" % RESTART_STEPS, "Maximum Steps: %d" % FULL_STEPS)
               .replace("File: part.h5", "File: resumed.h5"))
    status, _, err = run([mesofrac, "run", "--restart", "resume.checkpoint.h5"])
    check(status == 0, "the edited checkpoint resumes (status %d %s)" % (status, err.strip()))
    with h5py.File("resumed.h5", "r") as f, h5py.File("full.h5", "r") as g:
        compare_histories(f, g, check, 0.0)
    os.remove("resumed.h5")
    pristine = "resume.checkpoint.h5"

    def restart_refused(what, path, extra=""):
        for f in ("resumed.h5",):
            if os.path.exists(f):
                os.remove(f)
        status, _, err = run([mesofrac, "run", "--restart", path])
        line = refused(what, status, err, path, extra)
        check(not os.path.exists("resumed.h5"), "%s: no result written" % what)
        return line

    # Truncated at ten places.
    size = os.path.getsize(pristine)
    for k, cut in enumerate(sorted(rng.randrange(1, size) for _ in range(10))):
        damaged_copy(pristine, "cut.h5", lambda d: d[:cut])
        line = restart_refused("checkpoint truncated to %d of %d bytes" % (cut, size), "cut.h5")
        if k == 0:
            print("truncated:", line)
    # Single flipped bytes anywhere: refused, or harmless (then the resumed run equals the full one).
    refusals = harmless = 0
    for k in range(24):
        at = rng.randrange(size)
        damaged_copy(pristine, "flip.h5", lambda d: d[:at] + bytes([d[at] ^ (1 << rng.randrange(8))]) + d[at + 1:])
        if os.path.exists("resumed.h5"):
            os.remove("resumed.h5")
        status, _, err = run([mesofrac, "run", "--restart", "flip.h5"])
        if status == 2:
            refused("checkpoint with byte %d flipped" % at, status, err, "flip.h5")
            refusals += 1
            continue
        check(status == 0 and os.path.exists("resumed.h5"),
              "checkpoint with byte %d flipped: refused or resumed (status %d %s)" % (at, status, err.strip()))
        if status == 0:
            with h5py.File("resumed.h5", "r") as f, h5py.File("full.h5", "r") as g:
                before = len(failures)
                compare_histories(f, g, check, 0.0)
                if len(failures) > before:
                    failures.append("byte %d flipped: resumed to a result that differs (valid but wrong)" % at)
            harmless += 1
    print("24 single-byte flips of the checkpoint: %d refused, %d harmless (unread bytes; the result as undamaged)" % (refusals, harmless))
    # Another kind of file, a newer format, another model.
    print("result file:", restart_refused("a result file given as a checkpoint", "full.h5", "not a mesofrac run checkpoint"))
    open("text.h5", "w").write("not HDF5\n")
    restart_refused("a text file given as a checkpoint", "text.h5")
    shutil.copy(pristine, "newer.h5")
    with h5py.File("newer.h5", "r+") as f:
        f["/checkpoint"].attrs["format"] = utf8("mesofrac run checkpoint 2")
    print("newer:", restart_refused("a checkpoint of a newer format", "newer.h5", "its format is 'mesofrac run checkpoint 2'"))
    shutil.copy(pristine, "other.h5")
    set_source("other.h5", lambda t: t.replace("Seed: 4", "Seed: 7"))
    print("other model:", restart_refused("a checkpoint of another model (another grain seed)", "other.h5", "does not match"))

    # Field libraries, as a study's Libraries: refused before any run (`mesofrac validate` plans it).
    for f in ("beam_notched.yaml", "beam_unnotched.yaml", "field_tiny.yaml"):
        shutil.copy(os.path.join(study_src, f), ".")
    status, _, err = run([mesofrac, "field", "field_tiny.yaml"])
    check(status == 0, "the field library was built (%s)" % err.strip())
    study = open(os.path.join(study_src, "study_tiny.yaml")).read()
    study = study.replace("Field Inputs: [field_tiny.yaml]", "Libraries: [lib.h5]")
    open("study.yaml", "w").write(study)
    shutil.copy("field_tiny.h5", "lib.h5")
    status, _, err = run([mesofrac, "validate", "study.yaml"])
    check(status == 0, "the study with the undamaged library validates (%s)" % err.strip())
    lib_size = os.path.getsize("field_tiny.h5")
    for cut in sorted(rng.randrange(1, lib_size) for _ in range(5)):
        damaged_copy("field_tiny.h5", "lib.h5", lambda d: d[:cut])
        status, _, err = run([mesofrac, "validate", "study.yaml"])
        refused("library truncated to %d of %d bytes" % (cut, lib_size), status, err, "lib.h5")
    spans = []  # where the library's own values lie in the file: half the flips go there
    with h5py.File("field_tiny.h5", "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.id.get_offset() is not None and obj.id.get_storage_size() > 0:
                spans.append((obj.id.get_offset(), obj.id.get_storage_size()))
        f["/field"].visititems(visit)
    refusals = harmless = 0
    for k in range(24):
        if k % 2 == 0:
            start, length = spans[rng.randrange(len(spans))]
            at = start + rng.randrange(length)
        else:
            at = rng.randrange(lib_size)
        damaged_copy("field_tiny.h5", "lib.h5", lambda d: d[:at] + bytes([d[at] ^ (1 << rng.randrange(8))]) + d[at + 1:])
        status, _, err = run([mesofrac, "validate", "study.yaml"])
        if status == 2:
            refused("library with byte %d flipped" % at, status, err, "lib.h5")
            refusals += 1
        else:
            check(status == 0 and same_content("lib.h5", "field_tiny.h5", "field"),
                  "library with byte %d flipped: accepted only if its /field is unchanged (status %d)" % (at, status))
            harmless += 1
    print("24 single-byte flips of the field library (12 inside its /field values): %d refused, %d harmless (outside /field, "
          "e.g. its evaluation, or unread)"
          % (refusals, harmless))
    shutil.copy("field_tiny.h5", "lib.h5")
    with h5py.File("lib.h5", "r+") as f:
        f["/input"].attrs["format"] = utf8("mesofrac field result 2")
    status, _, err = run([mesofrac, "validate", "study.yaml"])
    print("newer library:", refused("a library of a newer format", status, err, "lib.h5", "its format is 'mesofrac field result 2'"))
    shutil.copy(pristine, "lib.h5")
    status, _, err = run([mesofrac, "validate", "study.yaml"])
    print("foreign library:", refused("a checkpoint given as a library", status, err, "lib.h5", "no /field"))
    report(failures, "the damaged and foreign files")


if __name__ == "__main__":
    main()
