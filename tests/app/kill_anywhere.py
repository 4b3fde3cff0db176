"""Kills a mesofrac process with SIGKILL at planned moments and starts it again until it completes:
at a random time, or while a file of a watched kind is being written (its NAME.partial.PID
temporary is created: Linux inotify). After every kill `after_kill()` checks what was left (it returns a note for the
report); the caller compares the completed result with an uninterrupted one."""
import ctypes
import os
import random
import select
import signal
import struct
import subprocess
import time


def partial_files(directories):
    out = []
    for d in directories:
        if os.path.isdir(d):
            out += [f for f in os.listdir(d) if ".partial." in f]
    return sorted(out)


def alternating_plan(kills, writes, final_writes=()):
    """Kills alternating between a random moment and each kind of write, the last ones inside the
    writes done at the end only."""
    modes = ["time"] + list(writes)
    first = max(0, kills - len(final_writes))
    return [modes[k % len(modes)] for k in range(first)] + list(final_writes)[:kills]


class _Creations:
    """The names of files created in some directories, from Linux inotify (a write's temporary file
    is seen the moment it is created, however short the write)."""
    IN_CREATE = 0x100

    def __init__(self, directories):
        self.libc = ctypes.CDLL("libc.so.6", use_errno=True)
        self.fd = self.libc.inotify_init1(os.O_NONBLOCK)
        if self.fd < 0:
            raise OSError(ctypes.get_errno(), "inotify_init1")
        self.directories, self.watched = list(directories), set()

    def names(self, wait):
        for d in self.directories:  # (a directory the process creates is watched once it exists)
            if d not in self.watched and os.path.isdir(d):
                if self.libc.inotify_add_watch(self.fd, os.fsencode(d), self.IN_CREATE) >= 0:
                    self.watched.add(d)
        if not select.select([self.fd], [], [], wait)[0]:
            return []
        data, names = os.read(self.fd, 65536), []
        while data:
            _, _, _, length = struct.unpack_from("iIII", data)
            names.append(data[16:16 + length].rstrip(b"\0").decode(errors="replace"))
            data = data[16 + length:]
        return names

    def close(self):
        os.close(self.fd)


def _wait_for_write(p, directories, marker, deadline, occurrence):
    """Waits until the `occurrence`-th write whose temporary file name contains `marker` has begun
    (True) or the process ends."""
    creations, seen = _Creations(directories), 0
    try:
        while time.time() < deadline and p.poll() is None:
            for name in creations.names(0.02):
                if marker in name and ".partial." in name:
                    seen += 1
                    if seen == occurrence:
                        return True
        return False
    finally:
        creations.close()


def kill_until_complete(command, cwd, watch, plan, seed, remaining, after_kill, max_occurrence=4, timeout=1800):
    """Runs command() (a fresh list each time: the caller decides whether to start anew or resume)
    in `cwd` and kills it once per entry of `plan`: 'time' at a random moment in (0, remaining())
    (the caller's estimate of the time left), otherwise inside the 1st to max_occurrence-th write whose temporary
    file (in the `watch` directories) contains that marker, e.g. '.checkpoint.h5.partial.' (the
    first such write for a marker planned once or last). Then lets it complete. Returns the kills (what,
    seconds after the start, the temporary files right after the kill, the note) and the final exit
    status."""
    rng = random.Random(seed)
    events = []
    start = time.time()
    while True:
        p = subprocess.Popen(command(), cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if len(events) >= len(plan):
            return events, p.wait(timeout=timeout)
        mode = plan[len(events)]
        t0 = time.time()
        if mode == "time":
            deadline = t0 + rng.uniform(0.0, remaining())
            while time.time() < deadline and p.poll() is None:
                time.sleep(0.001)
            reached = p.poll() is None
        else:
            later = plan.count(mode) > 1 and len(events) < len(plan) - 1
            reached = _wait_for_write(p, watch, mode, t0 + timeout, rng.randint(1, max_occurrence) if later else 1)
            if reached and rng.random() < 0.5:
                time.sleep(rng.uniform(0.0, 0.001))  # later inside the write (or just after it)
        if not reached or p.poll() is not None:  # it completed first: nothing was killed
            status = p.wait()
            events.append(("completed before the kill (%s)" % mode, time.time() - t0, [], ""))
            return events, status
        p.send_signal(signal.SIGKILL)
        p.wait()
        events.append((mode, time.time() - t0, partial_files(watch), after_kill()))
        if time.time() - start > timeout:
            raise RuntimeError("no completion within %d s" % timeout)
