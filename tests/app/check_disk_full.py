#!/usr/bin/python3
"""Full disks: results, checkpoints and field libraries written to a small file system that fills
up. Each case: exit status 1, one line from mesofrac naming the file and "No space left on device",
no temporary file left, and the previous complete file untouched; the run whose checkpoint could
not be written continues from its kept checkpoint once there is room, to the uninterrupted result.

usage: check_disk_full.py MESOFRAC RUN_INPUT.yaml REFERENCE.h5 FIELD_INPUT.yaml   (in a scratch directory)
"""
import hashlib
import os
import re
import shutil
import subprocess
import sys

import h5py
from result_checks import check, compare_histories, compare_last_damage, failures, report
from small_filesystem import fill, small_filesystem


def md5(path):
    return hashlib.md5(open(path, "rb").read()).hexdigest()


def retarget(source, target, disk, extra=()):
    """`source` with its Output/File moved onto the small disk (and lines replaced by `extra`)."""
    text = open(source).read()
    text = re.sub(r"(\n\s*File:\s*)(\S+)", lambda m: m.group(1) + os.path.join(disk, os.path.basename(m.group(2))), text, count=1)
    text = re.sub(r"\n\s*Plot: true", "\n    Plot: false", text)
    for old, new in extra:
        check(old in text, "%s has the line %r" % (source, old))
        text = text.replace(old, new)
    open(target, "w").write(text)


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def refused_cleanly(what, status, err, disk, expect_file):
    lines = [l for l in err.splitlines() if l.startswith("mesofrac:")]
    check(status == 1, "%s: exit status 1 (got %d)" % (what, status))
    check(len(lines) == 1 and len(err.strip().splitlines()) == 1, "%s: one line of error (got %r)" % (what, err))
    check(bool(lines) and "No space left on device" in lines[0] and expect_file in lines[0],
          "%s: the message names %s and the full disk (%s)" % (what, expect_file, lines[0] if lines else ""))
    left = [f for f in os.listdir(disk) if ".partial." in f]
    check(not left, "%s: no temporary file left (%s)" % (what, ", ".join(left)))
    print("%s: %s" % (what, lines[0] if lines else err.strip()))


def main():
    mesofrac, run_input, reference, field_input = sys.argv[1:5]
    disk = os.path.abspath("disk")
    with h5py.File(reference, "r") as g:
        steps = int(g["/history/step"][-1])

    # 1. A field library on a disk with 16 KiB free: nothing written, the earlier library kept.
    with small_filesystem(disk, 4096):
        retarget(field_input, "field.yaml", disk)
        status, _, err = run([mesofrac, "field", "field.yaml"])
        check(status == 0, "field: written with room (status %d, %s)" % (status, err.strip()))
        library = [f for f in os.listdir(disk) if f.endswith(".h5")][0]
        before = md5(os.path.join(disk, library))
        fill(disk, 16)
        status, _, err = run([mesofrac, "field", "field.yaml"])
        refused_cleanly("field library, full disk", status, err, disk, library)
        check(md5(os.path.join(disk, library)) == before, "field: the earlier library is untouched")

    # 2. Checkpoints after every step on a disk with room for one and a half: the second fails.
    #    The kept checkpoint reads back; with room again the run continues from it to the
    #    uninterrupted result, bit for bit.
    probe = os.path.abspath("probe")
    shutil.rmtree(probe, ignore_errors=True)
    os.makedirs(probe)
    retarget(run_input, "probe.yaml", probe, [("    Stop Fraction: 0.7", "    Stop Fraction: 0.7\n    Maximum Steps: 3")])
    status, _, err = run([mesofrac, "run", "probe.yaml"])
    size = os.path.getsize(os.path.join(probe, "run_tiny.checkpoint.h5"))
    with small_filesystem(disk, int(1.5 * size / 1024)):
        retarget(run_input, "run.yaml", disk)
        status, _, err = run([mesofrac, "run", "run.yaml"])
        refused_cleanly("checkpoint, full disk", status, err, disk, "run_tiny.checkpoint.h5")
        check("previous checkpoint, if any, is kept" in err, "checkpoint: the message says the previous one is kept")
        checkpoint = os.path.join(disk, "run_tiny.checkpoint.h5")
        check(not os.path.exists(os.path.join(disk, "run_tiny.h5")), "checkpoint: no result file")
        with h5py.File(checkpoint, "r") as f:
            kept = int(f["/checkpoint/scalars"][0])
            check(kept >= 1 and len(f["/history/step"]) == kept + 1, "checkpoint: the kept one (step %d) reads back whole" % kept)
        subprocess.run(["mount", "-o", "remount,size=%dk" % (64 * 1024), disk], check=True)
        status, _, err = run([mesofrac, "run", "--restart", checkpoint])
        check(status == 0, "checkpoint: resumed with room (status %d, %s)" % (status, err.strip()))
        if status == 0:
            with h5py.File(os.path.join(disk, "run_tiny.h5"), "r") as f, h5py.File(reference, "r") as g:
                compare_histories(f, g, check, 0.0)
                compare_last_damage(f, g, check, tol=0.0)

    # 3. The result file at the end, on a disk with an earlier result and 32 KiB free: refused,
    #    the earlier result untouched.
    with small_filesystem(disk, 8192):
        retarget(run_input, "result.yaml", disk, [("    Checkpoint Interval: 1", "    Checkpoint Interval: 0"),
                                                  ("    Stop Fraction: 0.7", "    Stop Fraction: 0.7\n    Maximum Steps: 5")])
        status, _, err = run([mesofrac, "run", "result.yaml"])
        check(status == 0, "result: written with room (status %d, %s)" % (status, err.strip()))
        before = md5(os.path.join(disk, "run_tiny.h5"))
        fill(disk, 32)
        status, _, err = run([mesofrac, "run", "result.yaml"])
        refused_cleanly("result, full disk", status, err, disk, "run_tiny")
        check("no result file was replaced" in err, "result: the message says nothing was replaced")
        check(md5(os.path.join(disk, "run_tiny.h5")) == before, "result: the earlier result is untouched")
    print("%d steps in the reference run" % steps)
    report(failures, "the full-disk cases")


if __name__ == "__main__":
    main()
