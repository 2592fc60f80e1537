"""HiGHS instances for the LP-based checks, built silently and kept per thread (not a check).

highspy prints a banner on stdout when the process builds its first ``Highs`` instance, whatever
``output_flag`` says afterwards; building one also costs more than the 7-row LPs solved here.
:func:`thread_highs` builds one instance per thread and name with C-level stdout silenced, and
hands the same instance back on every later call.

HiGHS's thread scheduler is global to the process and fixed by the first solve: an instance whose
``threads`` option differs from it refuses to run ("the scheduler has already been initialized
to use 2 threads"), so an ``lp`` check after a ``ray_shooting`` one, or after qpsolvers' HiGHS
backend, used to end with status ``solver_failed``. Every instance here asks for one thread (a
worker pool costs more than these solves), and :func:`run` rebuilds the scheduler when another
user of HiGHS in the process set it up differently.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
from collections.abc import Iterator
from typing import Any

import highspy

_local = threading.local()


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Silence C-level stdout for the duration (file descriptor 1 pointed at /dev/null)."""
    try:
        sys.stdout.flush()
        fd = sys.__stdout__.fileno() if sys.__stdout__ is not None else 1
        saved = os.dup(fd)
    except (OSError, ValueError, AttributeError):
        yield
        return
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), fd)
            yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


def run(h: highspy.Highs) -> highspy.HighsModelStatus:
    """Solve the model passed to ``h``; its model status (see the module docstring)."""
    if h.run() == highspy.HighsStatus.kError and (
        h.getModelStatus() == highspy.HighsModelStatus.kNotset
    ):
        # the usual cause: a scheduler built for another thread count by another instance
        highspy.Highs.resetThreadScheduler(True)
        h.run()
    return h.getModelStatus()


def thread_highs(name: str, **options: Any) -> highspy.Highs:
    """The calling thread's silent HiGHS instance for ``name``, built with ``options`` once."""
    instances: dict[str, highspy.Highs] = _local.__dict__.setdefault("instances", {})
    h = instances.get(name)
    if h is None:
        with quiet_stdout():
            h = highspy.Highs()
        h.silent()
        for key, value in {"threads": 1, **options}.items():
            h.setOptionValue(key, value)
        instances[name] = h
    return h
