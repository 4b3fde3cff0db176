#!/usr/bin/python3
"""A checkpoint written with `Finite Elements/Interface Contacts: Damaging` whose interface contacts
are damaged, resumed with an input that keeps them elastic (here: the key changed to Elastic in the
input stored in the checkpoint, which --restart reads), must be refused with one message naming the
key and exit code 2, and must leave the result file untouched. A stored input changed otherwise
(Stop Fraction 0.8 -> 0.75) resumes, with one warning that names the changed line both ways.

usage: check_restart_refused.py MESOFRAC CHECKPOINT.h5 RESULT.h5
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from result_checks import check, failures, report


def replace_input_source(path, text):
    """Rewrites /input/source as mesofrac writes it: a fixed-length, null-padded UTF-8 string."""
    with h5py.File(path, "r+") as f:
        del f["/input/source"]
        data = text.encode()
        t = h5py.h5t.C_S1.copy()
        t.set_size(len(data))
        t.set_strpad(h5py.h5t.STR_NULLPAD)
        t.set_cset(h5py.h5t.CSET_UTF8)
        d = h5py.h5d.create(f["/input"].id, b"source", t, h5py.h5s.create(h5py.h5s.SCALAR))
        d.write(h5py.h5s.ALL, h5py.h5s.ALL, np.array(data, dtype="S%d" % len(data)), mtype=t)


def main():
    mesofrac, checkpoint, result = sys.argv[1:4]
    copy = "refused.checkpoint.h5"
    shutil.copyfile(checkpoint, copy)
    with h5py.File(copy, "r") as f:
        source = f["/input/source"][()].decode()
    line = "    Interface Contacts: Damaging\n"
    check(line in source, "the checkpoint's input sets Interface Contacts: Damaging")
    replace_input_source(copy, source.replace(line, "    Interface Contacts: Elastic\n"))
    before = os.stat(result).st_mtime_ns
    run = subprocess.run([mesofrac, "run", "--restart", copy], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    message = run.stderr.strip()
    print(message)
    check(run.returncode == 2, "exit code 2 (got %d)" % run.returncode)
    check(len(message.splitlines()) == 1, "one line of message")
    check("Finite Elements/Interface Contacts" in message and "'Elastic'" in message and "Damaging" in message,
          "the message names the key, the value and the way out")
    check("resumed from" not in run.stdout, "nothing was resumed")
    check(os.stat(result).st_mtime_ns == before, "the result file was not touched")

    edited = "edited.checkpoint.h5"
    shutil.copyfile(checkpoint, edited)
    replace_input_source(edited, source.replace("    Stop Fraction: 0.8\n", "    Stop Fraction: 0.75\n").replace(
        "    File: run_band_edge_warning.h5\n", "    File: edited.h5\n"))
    run = subprocess.run([mesofrac, "run", "--restart", edited], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    warnings = [l for l in run.stdout.splitlines() if "the effective parameters are not those the checkpoint" in l]
    print("\n".join(warnings))
    check(run.returncode == 0, "the edited checkpoint resumes (exit %d: %s)" % (run.returncode, run.stderr.strip()))
    check(len(warnings) == 1, "one warning about the changed parameters")
    check(all("'Stop Fraction: 0.8" in w and "'Stop Fraction: 0.75" in w for w in warnings), "it names the line both ways")
    report(failures, copy)


if __name__ == "__main__":
    main()
