"""Kills a mesofrac process with SIGKILL at chosen moments and starts it again until it completes:
at a random time, or the moment a file of a watched kind is being written (its NAME.partial.PID
temporary exists). After every kill `after_kill(directory)` checks what was left; the caller
compares the completed result with an uninterrupted one."""
import os
import random
import signal
import subprocess
import time


def partial_files(directory):
    return sorted(f for f in os.listdir(directory) if ".partial." in f)


def _wait_for_partial(p, directory, marker, deadline):
    """Polls until a temporary file whose name contains `marker` exists (True) or the process ends."""
    while time.time() < deadline and p.poll() is None:
        try:
            if any(marker in f for f in partial_files(directory)):
                return True
        except FileNotFoundError:
            pass
        time.sleep(0.0005)
    return False


def kill_until_complete(command, cwd, watch_directory, kills, seed, duration, writes, after_kill, timeout=1800):
    """Runs command() (a fresh list each time: the caller decides whether to start anew or resume)
    in `cwd`; kills it `kills` times, alternating between a random moment in (0, duration) and the
    inside of a write of each kind in `writes` (name markers such as '.checkpoint.h5.partial.'),
    then lets it complete. Returns the list of kills (what, seconds after the start, the temporary
    files present at the kill) and the final exit status."""
    rng = random.Random(seed)
    modes = ["time"] + list(writes)
    events = []
    start = time.time()
    while True:
        p = subprocess.Popen(command(), cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if len(events) >= kills:
            return events, p.wait(timeout=timeout)
        mode = modes[len(events) % len(modes)]
        t0 = time.time()
        if mode == "time":
            deadline = t0 + rng.uniform(0.0, duration)
            while time.time() < deadline and p.poll() is None:
                time.sleep(0.001)
            seen = p.poll() is None
        else:
            seen = _wait_for_partial(p, watch_directory, mode, t0 + timeout)
            if seen:
                time.sleep(rng.uniform(0.0, 0.002))  # somewhere inside the write
        if not seen or p.poll() is not None:  # it completed first: nothing was killed
            status = p.wait()
            events.append(("completed before the kill (%s)" % mode, time.time() - t0, []))
            return events, status
        p.send_signal(signal.SIGKILL)
        p.wait()
        left = partial_files(watch_directory)
        events.append((mode, time.time() - t0, left))
        after_kill(watch_directory)
        if time.time() - start > timeout:
            raise RuntimeError("no completion within %d s" % timeout)
