"""<work>/pack.lock: one process at a time makes a work directory's snapshot
and packing (the Slurm array tasks of one sweep share them). The holder
writes who it is into the file; a process that finds the lock held says who
holds it and waits, with a line every minute, up to a timeout, then gives up
with a SweepError naming the holder."""
import fcntl
import os
import socket
import time

from .errors import SweepError

DEFAULT_TIMEOUT = 3600.0  # [s] a 10,000-grain packing took 15 min on this machine


def holder(path):
    """Who holds the lock on path: what the holder wrote there, or else
    the pid that /proc/locks names (a sweep of an older version writes
    nothing); None when neither says."""
    try:
        with open(path) as f:
            text = f.read().strip()
    except OSError:
        text = ""
    if text:
        return text
    try:
        st = os.stat(path)
        with open("/proc/locks") as f:
            for line in f:
                parts = line.split()
                if len(parts) > 5 and parts[1] == "FLOCK":
                    dev = parts[5].split(":")
                    if len(dev) == 3 and int(dev[2]) == st.st_ino:
                        return f"pid {parts[4]}"
    except (OSError, ValueError):
        pass
    return None


class WorkLock:
    """with WorkLock(path, timeout, say): ... holds the lock for the block."""

    def __init__(self, path, timeout=DEFAULT_TIMEOUT, say=print, poll=0.5):
        self.path, self.timeout, self.say, self.poll = path, timeout, say, poll
        self.fd = None

    def __enter__(self):
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        t0 = time.monotonic()
        told = None
        while True:
            try:
                fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                pass
            waited = time.monotonic() - t0
            who = holder(self.path) or "another process (it does not say which)"
            if waited >= self.timeout:
                os.close(self.fd)
                self.fd = None
                raise SweepError(f"{self.path} is still held by {who} after {waited:.0f} s: another sweep is making "
                                 "this work directory's snapshot or packing; rerun when it is done (or give "
                                 "--lock-timeout more seconds; if that process is stuck, stop it)")
            if told is None or waited - told >= 60:
                self.say(f"waiting for {self.path}, held by {who} (another sweep making the snapshot or packing); "
                         f"{waited:.0f} s so far, giving up after {self.timeout:g} s")
                told = waited
            time.sleep(self.poll)
        os.ftruncate(self.fd, 0)
        os.write(self.fd, f"pid {os.getpid()} on {socket.gethostname()} since {time.strftime('%Y-%m-%d %H:%M:%S')}\n"
                 .encode())
        return self

    def __exit__(self, *exc):
        os.ftruncate(self.fd, 0)
        fcntl.flock(self.fd, fcntl.LOCK_UN)
        os.close(self.fd)
        self.fd = None
        return False
