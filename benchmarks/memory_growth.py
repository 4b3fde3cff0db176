#!/usr/bin/python3
"""Memory of a long run: samples the resident set (VmRSS) of `mesofrac run` while it steps and
relates it to the step count from its log. Prints the resident set every N steps, the peak, and the
growth per step over the second half of the run (a leak would show as a steady slope there; the
saved states are few: a State Interval beyond the steps keeps the peak and the last).

usage: memory_growth.py MESOFRAC INPUT.yaml [--every 50] [--max-growth KIB_PER_STEP]
  (with --max-growth: exit status 1 when the growth over the second half exceeds it or the run made
  fewer than 300 steps, for the long test)
"""
import argparse
import subprocess
import threading
import time


def rss_kib(pid):
    try:
        for line in open("/proc/%d/status" % pid):
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except FileNotFoundError:
        pass
    return None


def main():
    p = argparse.ArgumentParser()
    p.add_argument("mesofrac")
    p.add_argument("input")
    p.add_argument("--every", type=int, default=50)
    p.add_argument("--max-growth", type=float, default=None)
    a = p.parse_args()
    run = subprocess.Popen([a.mesofrac, "run", a.input], stdout=subprocess.PIPE, text=True)
    step = [0]
    samples = []  # (seconds, step, rss)
    done = threading.Event()

    def sample():
        t0 = time.time()
        while not done.is_set():
            r = rss_kib(run.pid)
            if r is not None:
                samples.append((time.time() - t0, step[0], r))
            time.sleep(0.05)

    sampler = threading.Thread(target=sample)
    sampler.start()
    tail = []
    for line in run.stdout:
        tail = (tail + [line.rstrip()])[-2:]
        words = line.split()
        if len(words) > 1 and words[0] == "step" and words[1].isdigit():
            step[0] = int(words[1])
    run.wait()
    done.set()
    sampler.join()
    last = step[0]
    print("%d steps, exit %d, %d samples; the run's last lines:\n  %s" % (last, run.returncode, len(samples), "\n  ".join(tail)))
    print("%8s %12s" % ("step", "RSS MiB"))
    for s in range(a.every, last + 1, a.every):
        at = [r for _, st, r in samples if st == s]
        if at:
            print("%8d %12.1f" % (s, max(at) / 1024.0))
    peak = max(r for _, _, r in samples)
    print("peak RSS %.1f MiB" % (peak / 1024.0))
    half = [(st, r) for _, st, r in samples if st >= last // 2 and st > 0]
    if len(half) > 2:
        n = len(half)
        mx = sum(s for s, _ in half) / n
        my = sum(r for _, r in half) / n
        slope = sum((s - mx) * (r - my) for s, r in half) / max(sum((s - mx) ** 2 for s, _ in half), 1e-300)
        lo = min(r for _, r in half)
        hi = max(r for _, r in half)
        print("second half (steps %d-%d): RSS %.1f-%.1f MiB, growth %.2f KiB per step" % (last // 2, last, lo / 1024.0, hi / 1024.0, slope))
        # (This beam in these small steps stops on a stall after about 350 steps: exit status 1, a
        # stopped run; what matters here is that it ran several hundred.)
        if a.max_growth is not None and (slope > a.max_growth or run.returncode not in (0, 1) or last < 300):
            print("FAILED: growth above %g KiB per step, or the run failed or made fewer than 300 steps" % a.max_growth)
            raise SystemExit(1)


if __name__ == "__main__":
    main()
