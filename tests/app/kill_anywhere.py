"""Kills a mesofrac process with SIGKILL at chosen moments and starts it again until it completes:
at a random time, or the moment a file of a watched kind is being written (its NAME.partial.PID
temporary exists). After every kill `after_kill(directory)` checks what was left (it returns a note for the report); the caller
compares the completed result with an uninterrupted one."""
import os
import random
import signal
import subprocess
import time


def partial_files(directory):
    return sorted(f for f in os.listdir(directory) if ".partial." in f)


def _wait_for_partial(p, directory, marker, deadline, occurrence):
    """Polls until the `occurrence`-th write whose temporary file name contains `marker` is under way
    (True) or the process ends."""
    seen, present = 0, False
    while time.time() < deadline and p.poll() is None:
        try:
            now = any(marker in f for f in partial_files(directory))
        except FileNotFoundError:
            now = False
        if now and not present:
            seen += 1
            if seen == occurrence:
                return True
        present = now
    return False


def kill_until_complete(command, cwd, watch_directory, kills, seed, remaining, writes, after_kill, final_writes=(),
                        timeout=1800):
    """Runs command() (a fresh list each time: the caller decides whether to start anew or resume)
    in `cwd`; kills it `kills` times, alternating between a random moment in (0, remaining()) (the
    caller's estimate of the time left) and the inside of a write of each kind in `writes` (name
    markers such as '.checkpoint.h5.partial.'); the last kills are inside the `final_writes` (the
    writes at the end); then lets it complete. Returns the list of kills (what, seconds after the
    start, the temporary files present at the kill) and the final exit status."""
    rng = random.Random(seed)
    modes = ["time"] + list(writes)
    events = []
    start = time.time()
    while True:
        p = subprocess.Popen(command(), cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if len(events) >= kills:
            return events, p.wait(timeout=timeout)
        k = len(events)
        mode = final_writes[k - (kills - len(final_writes))] if k >= kills - len(final_writes) else modes[k % len(modes)]
        t0 = time.time()
        if mode == "time":
            deadline = t0 + rng.uniform(0.0, remaining())
            while time.time() < deadline and p.poll() is None:
                time.sleep(0.001)
            seen = p.poll() is None
        else:
            seen = _wait_for_partial(p, watch_directory, mode, t0 + timeout, 1 if mode in final_writes else rng.randint(1, 4))
            if seen:
                if rng.random() < 0.5:
                    time.sleep(rng.uniform(0.0, 0.001))  # later inside the write (or just after it)
        if not seen or p.poll() is not None:  # it completed first: nothing was killed
            status = p.wait()
            events.append(("completed before the kill (%s)" % mode, time.time() - t0, [], ""))
            return events, status
        p.send_signal(signal.SIGKILL)
        p.wait()
        left = partial_files(watch_directory)
        events.append((mode, time.time() - t0, left, after_kill(watch_directory)))
        if time.time() - start > timeout:
            raise RuntimeError("no completion within %d s" % timeout)
