#!/usr/bin/python3
"""Kill anywhere: a `mesofrac run` is killed with SIGKILL again and again (at random moments and
inside its checkpoint and result writes), resumed each time from its checkpoint (or started anew
when there is none yet), and finally let complete. Checks: after every kill the result file is
absent (or complete) and the checkpoint, when there is one, reads back completely with a step
that never goes back; no temporary file survives the completed run; the completed history equals
the uninterrupted run's bit for bit (every column but the wall time) and so does the last damage.

usage: check_kill_anywhere.py MESOFRAC INPUT.yaml REFERENCE.h5 [--kills 8] [--seed 1] [--result run_tiny.h5]
                              [--max-occurrence 4] [--prefix] [--report-cost]
"""
import argparse
import os
import sys

import h5py
from kill_anywhere import alternating_plan, kill_until_complete, partial_files
from result_checks import check, compare_histories, compare_last_damage, failures, report


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mesofrac")
    p.add_argument("input")
    p.add_argument("reference")
    p.add_argument("--kills", type=int, default=8)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--result", default="run_tiny.h5")
    p.add_argument("--max-occurrence", type=int, default=4,
                   help="a checkpoint kill comes inside one of the first N checkpoint writes after a start (1: the "
                        "first, so that many kills fit into a short run)")
    p.add_argument("--prefix", action="store_true", help="the input stops earlier than the reference run")
    p.add_argument("--report-cost", action="store_true", help="do not compare Krylov and factorization totals")
    a = p.parse_args()
    result, checkpoint = a.result, a.result[:-3] + ".checkpoint.h5"
    for f in [result, checkpoint] + partial_files(["."]):
        if os.path.exists(f):
            os.remove(f)
    with h5py.File(a.reference, "r") as g:
        n = len(g["/history/step"])
        n_steps = int(g["/history/step"][-1])
        duration = float(g["/history/seconds"][-1])
    last_step = [-1]

    def remaining():  # the reference's time for the steps left, and the start-up
        return 1.0 + duration * max(0.0, 1.0 - max(last_step[0], 0) / n_steps)

    def command():
        if os.path.exists(checkpoint):
            return [a.mesofrac, "run", "--restart", checkpoint]
        return [a.mesofrac, "run", a.input]

    def after_kill():
        if os.path.exists(result):  # only a completed run has it: it must read back whole
            with h5py.File(result, "r") as f:
                check(len(f["/history/step"]) > 0, "a result left by a kill reads back")
        if os.path.exists(checkpoint):
            try:
                with h5py.File(checkpoint, "r") as f:
                    step = int(f["/checkpoint/scalars"][0])
                    rows = len(f["/history/step"])
                    f["/checkpoint/displacements"][...]
                    f["/checkpoint/contact_states"][...]
            except Exception as e:  # a torn checkpoint under the final name
                check(False, "the checkpoint reads back after a kill (%s)" % e)
                return "a torn checkpoint"
            check(step >= last_step[0], "the checkpoint never goes back (step %d after %d)" % (step, last_step[0]))
            check(rows == step + 1, "the checkpoint's history has its steps 0 to %d (%d rows)" % (step, rows))
            last_step[0] = step
            return "checkpoint of step %d" % step
        return "no checkpoint yet"

    plan = alternating_plan(a.kills, [".checkpoint.h5.partial."], [os.path.basename(result) + ".partial."])
    events, status = kill_until_complete(command, ".", ["."], plan, a.seed, remaining, after_kill, max_occurrence=a.max_occurrence)
    for what, seconds, left, note in events:
        print("kill: %-28s after %6.2f s, %s; temporary files then: %s" % (what, seconds, note, ", ".join(left) or "none"))
    inside = sum(1 for what, _, left, _ in events if what != "time" and left)
    print("%d kills, %d of them inside a write; the completed run's status %d" % (len(events), inside, status))
    done = sum(1 for what, _, _, _ in events if not what.startswith("completed"))
    # (A run may complete before its last planned kills on a fast or a loaded machine: at least half
    # of them, and one inside a write, are required.)
    check(done >= (a.kills + 1) // 2 and inside >= 1, "at least %d of %d kills, one inside a write (%d done, %d inside)"
          % ((a.kills + 1) // 2, a.kills, done, inside))
    check(status == 0, "the run completed after the kills (status %d)" % status)
    check(not partial_files(["."]), "no temporary file is left (%s)" % ", ".join(partial_files(["."])))
    with h5py.File(result, "r") as f, h5py.File(a.reference, "r") as g:
        compare_histories(f, g, check, 0.0, None, a.report_cost, a.prefix)
        compare_last_damage(f, g, check, tol=0.0)
    report(failures, result)


if __name__ == "__main__":
    main()
