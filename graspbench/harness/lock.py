"""One run at a time per output folder: an advisory lock on ``<folder>/.graspbench.lock``.

The lock is ``fcntl.flock`` on a file that holds the owner's pid, host, start time and command.
The kernel releases it when the owner's process ends, however it ends (a kill, a crash), so a
stale lock never blocks a later run; a second run while the first is alive refuses at once
with :class:`~graspbench.exceptions.OutputLocked`, naming the first run's pid and start time.
"""

from __future__ import annotations

import json
import os
import socket
import sys
import time
from pathlib import Path
from types import TracebackType

from graspbench.exceptions import OutputLocked

LOCK_NAME = ".graspbench.lock"


class FolderLock:
    """Hold the lock of an output folder for the life of a ``with`` block.

    Parameters
    ----------
    directory : the output folder (created when missing).
    """

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)
        self.path = self.directory / LOCK_NAME
        self._fd: int | None = None

    def acquire(self) -> None:
        """Take the lock, or raise :class:`OutputLocked` naming the run that holds it."""
        import fcntl

        self.directory.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = _read_holder(fd)
            os.close(fd)
            raise OutputLocked(
                f"{self.directory}: another run is writing here ({holder}); wait for it to"
                " end, or write elsewhere with --output"
            ) from None
        started = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())
        info = {"pid": os.getpid(), "host": socket.gethostname(), "started": started,
                "command": " ".join(sys.argv)}  # fmt: skip
        os.ftruncate(fd, 0)
        os.pwrite(fd, json.dumps(info).encode(), 0)
        self._fd = fd

    def release(self) -> None:
        """Give the lock back (the file stays: removing it would race with a waiting run)."""
        if self._fd is None:
            return
        import fcntl

        os.ftruncate(self._fd, 0)
        fcntl.flock(self._fd, fcntl.LOCK_UN)
        os.close(self._fd)
        self._fd = None

    def __enter__(self) -> FolderLock:
        self.acquire()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        value: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.release()


def _read_holder(fd: int) -> str:
    try:
        info = json.loads(os.pread(fd, 4096, 0).decode() or "{}")
    except (OSError, ValueError):
        info = {}
    if not isinstance(info, dict) or "pid" not in info:
        return "its pid and start time are not recorded yet"
    return (
        f"pid {info['pid']} on {info.get('host', '?')}, started {info.get('started', '?')}:"
        f" {info.get('command', '')}".rstrip(": ")
    )


__all__ = ["LOCK_NAME", "FolderLock"]
