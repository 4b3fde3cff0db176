"""A small file system to fill up: a tmpfs of a given size mounted on a directory (root, or a user
namespace where the kernel allows it). Tests that need one exit with SKIP (77) when neither works."""
import contextlib
import os
import subprocess
import sys

SKIP = 77


def mount_small(directory, kib):
    os.makedirs(directory, exist_ok=True)
    if os.path.ismount(directory):
        return subprocess.run(["mount", "-o", "remount,size=%dk" % kib, directory], capture_output=True).returncode == 0
    return subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%dk" % kib, "tmpfs", directory],
                          capture_output=True).returncode == 0


def unmount(directory):
    if os.path.ismount(directory):
        subprocess.run(["umount", "-l", directory], capture_output=True)


@contextlib.contextmanager
def small_filesystem(directory, kib):
    """Mounts a tmpfs of `kib` KiB on `directory` for the block (exits with SKIP if it cannot)."""
    if not mount_small(directory, kib):
        print("SKIP: cannot mount a tmpfs on %s (needs root)" % directory)
        sys.exit(SKIP)
    try:
        yield directory
    finally:
        unmount(directory)


def fill(directory, leave_kib):
    """Fills the file system of `directory` up to `leave_kib` KiB of free space."""
    st = os.statvfs(directory)
    free = st.f_bavail * st.f_frsize
    size = max(0, free - leave_kib * 1024)
    with open(os.path.join(directory, "filler"), "wb") as f:
        f.write(b"\0" * size)
