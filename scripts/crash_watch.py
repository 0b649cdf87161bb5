"""The crash campaign's killer (scripts/crash_campaign.sh): runs a command and SIGKILLs it.
   crash_watch.py DELAY FILE LOG -- COMMAND...
Runs COMMAND (stdout and stderr appended to LOG) and kills it DELAY seconds after its start, or,
with a FILE other than "-", the first moment after that at which FILE is created (inotify, set
up before the command starts: a checkpoint is written in milliseconds, faster than polling
sees; FILE's folder must exist). Prints what happened; exit 0 if it killed, 1 if COMMAND ended
first."""
import ctypes
import os
import select
import signal
import subprocess
import sys
import time

IN_CREATE = 0x100


def watch(folder):
    libc = ctypes.CDLL(None, use_errno=True)
    fd = libc.inotify_init1(os.O_NONBLOCK)
    if fd < 0 or libc.inotify_add_watch(fd, folder.encode(), IN_CREATE) < 0:
        sys.exit("inotify: " + os.strerror(ctypes.get_errno()))
    return fd


def created(fd, name):
    """Whether `name` is among the creations read from inotify `fd` now."""
    try:
        events = os.read(fd, 65536)
    except BlockingIOError:
        return False
    while events:  # struct inotify_event: wd, mask, cookie, len, then the name
        length = int.from_bytes(events[12:16], sys.byteorder)
        if events[16:16 + length].rstrip(b"\0") == name:
            return True
        events = events[16 + length:]
    return False


def main(delay, path, log, command):
    fd = watch(os.path.dirname(path)) if path != "-" else None
    with open(log, "ab") as out:
        child = subprocess.Popen(command, stdout=out, stderr=out)
    start = time.monotonic()
    while child.poll() is None and time.monotonic() < start + delay:
        time.sleep(0.001)
    if fd is not None:
        created(fd, b"")  # creations before the delay ran out do not count
        name = os.path.basename(path).encode()
        while child.poll() is None and not created(fd, name):
            select.select([fd], [], [], 0.01)
    if child.poll() is not None:
        print(f"finished before the kill (drawn delay {delay:.3f} s)")
        return 1
    child.send_signal(signal.SIGKILL)
    child.wait()
    at = f" as {os.path.basename(path)} was created" if fd is not None else ""
    print(f"killed after {time.monotonic() - start:.2f} s{at}")
    return 0


if __name__ == "__main__":
    assert sys.argv[4] == "--", __doc__
    sys.exit(main(float(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[5:]))
