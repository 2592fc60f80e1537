"""``graspbench compile``: build the compiled (numba) kernels once, ahead of use.

The hot loops of ``ellipsoid``'s batch form, ``lp``, ``cascade`` (single and batch, with its
batched interior-point method), the raw-array batches' unit normals, torque scales and frames,
and the planner's finger IK (:func:`graspbench.robots.ik.finger_ik`, ``method="dls"``) are numba
kernels (``methods/_jit_*.py``), compiled on a machine's first call and cached on disk
(``cache=True``, in ``methods/__pycache__``). A cold compile takes tens of seconds of CPU; every
later process loads the cache in about a second.
This command pays the compile up front, spread over worker processes, so that a first
experiment or test run does not (and two processes never compile the same kernel at once).

Each task below reaches its kernels through the public API, so it compiles exactly what a user's
call compiles. With a warm cache it only loads them.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import sys
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

#: the folder numba caches the kernels in (beside their source files)
KERNEL_DIR = Path(__file__).resolve().parent.parent / "methods"


def _grasps(soft: bool) -> list:
    from graspbench.bench import sphere_grasps
    from graspbench.contacts import ContactSet

    grasps = sphere_grasps(4, 40, 0)
    if not soft:
        return grasps
    return [
        ContactSet(g.positions, g.normals, 0.5, model="soft", torsional_friction=0.01)
        for g in grasps
    ]


def _ellipsoid_batch() -> None:
    from graspbench.contacts import ContactBatch
    from graspbench.methods import evaluate_batch

    batch = ContactBatch(_grasps(False))
    evaluate_batch(batch, "ellipsoid")
    evaluate_batch(batch, "ellipsoid", variant="two")


def _lp() -> None:
    from graspbench.methods import evaluate

    for cs in _grasps(False)[:5]:
        evaluate(cs, "lp")


def _cascade_single() -> None:
    from graspbench.methods import evaluate

    for cs in _grasps(False) + _grasps(True):
        evaluate(cs, "cascade")


def _cascade_batch() -> None:
    from graspbench.contacts import ContactBatch
    from graspbench.methods import evaluate_batch

    for soft in (False, True):
        evaluate_batch(ContactBatch(_grasps(soft)), "cascade")


def _raw_arrays() -> None:
    from graspbench.contacts import ContactBatch
    from graspbench.methods import evaluate_batch

    batch = ContactBatch(_grasps(False))
    arrays = {"positions": batch.positions, "normals": batch.normals, "friction": 0.5}
    for method in ("ellipsoid", "cascade"):
        evaluate_batch(arrays, method)


def _finger_ik() -> None:
    import numpy as np

    from graspbench.robots import ik
    from graspbench.robots.model import load

    robot = load("hdh")
    target = robot.frame_pose(robot.q0, robot.tips["index"])[:3, 3] + np.array([0.0, 0.0, 0.01])
    ik.finger_ik(robot, robot.q0, "index", None, target, method="dls")


def _mesh_depth() -> None:
    import numpy as np

    from graspbench.methods._jit_mesh import deepest_inside

    tetra = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int64)
    deepest_inside(np.full((1, 3), 0.1), tetra, faces)


#: name -> task, the longest first (they are handed to the workers in this order)
TASKS: dict[str, Callable[[], None]] = {
    "cascade batch (certificates, interior point)": _cascade_batch,
    "cascade single": _cascade_single,
    "ellipsoid batch (variants one and two)": _ellipsoid_batch,
    "lp": _lp,
    "raw-array batches (unit normals, torque scales, frames)": _raw_arrays,
    "finger IK (planner)": _finger_ik,
    "mesh penetration depth (planner)": _mesh_depth,
}


def _run(name: str) -> tuple[str, float]:
    start = time.perf_counter()
    TASKS[name]()
    return name, time.perf_counter() - start


def _is_current(index: Path, lines: list[str]) -> bool:
    """Whether a cache index (``<module>.<function>-<line>.<tag>.nbi``) names a current kernel.

    numba keys an index by the line of the function's first decorator, so the index of a
    function since moved or removed stays behind, stale forever.
    """
    key = index.name.split(".")[1]  # "<function>-<line>"
    name, _, line = key.rpartition("-")
    if not line.isdigit() or not 1 <= int(line) <= len(lines):
        return False
    k = int(line) - 1
    if not lines[k].lstrip().startswith("@"):
        return False
    while k < len(lines) and lines[k].lstrip().startswith("@"):
        k += 1
    return k < len(lines) and lines[k].lstrip().startswith(f"def {name}(")


#: written beside the cache by :func:`compile_kernels`: the kernel sources it compiled
STAMP = "graspbench-kernels.json"


def _sources_state(sources: list[Path]) -> dict[str, object]:
    """What a compile depends on: each source's (mtime_ns, size), Python's and numba's versions."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        numba_version = version("numba")
    except PackageNotFoundError:  # pragma: no cover - numba is a dependency
        numba_version = ""
    files = {p.name: [p.stat().st_mtime_ns, p.stat().st_size] for p in sources}
    return {"python": list(sys.version_info[:2]), "numba": numba_version, "sources": files}


def kernels_cached() -> bool:
    """True when the kernels were compiled after the last edit of any kernel source.

    A cheap test (no import of numba): numba itself decides whether a cache entry is valid.
    First the stamp that :func:`compile_kernels` leaves; without a current stamp, every kernel
    module must have numba cache files newer than its source. Only the indexes of the kernels
    the source defines now count (the others are left behind by edits); a module none of whose
    indexes matches its source falls back to all of them. (A module whose kernels are only
    called from other kernels, or inlined into them, has no index of its own: only the stamp
    can count it as warm.)
    """
    sources = sorted(KERNEL_DIR.glob("_jit_*.py"))
    cache = KERNEL_DIR / "__pycache__"
    try:
        if sources and json.loads((cache / STAMP).read_text()) == _sources_state(sources):
            return True
    except (OSError, ValueError):
        pass
    for source in sources:
        index = list(cache.glob(f"{source.stem}.*.nbi"))
        lines = source.read_text().splitlines()
        index = [p for p in index if _is_current(p, lines)] or index
        if not index or min(p.stat().st_mtime for p in index) < source.stat().st_mtime:
            return False
    return bool(sources)


def compile_kernels(workers: int | None = None) -> list[tuple[str, float]]:
    """Run every task of :data:`TASKS` in ``workers`` fresh processes.

    ``workers`` defaults to the CPU count (at most the number of tasks); returns ``(task,
    seconds)`` per task, in :data:`TASKS` order.
    """
    sources = sorted(KERNEL_DIR.glob("_jit_*.py"))
    state = _sources_state(sources)  # before: a source edited meanwhile leaves no stamp
    count = min(len(TASKS), workers or os.cpu_count() or 1)
    if count <= 1:
        out = [_run(name) for name in TASKS]
    else:
        context = multiprocessing.get_context("spawn")  # fresh interpreters: nothing inherited
        with ProcessPoolExecutor(count, mp_context=context) as pool:
            out = list(pool.map(_run, TASKS))
    cache = KERNEL_DIR / "__pycache__"
    if sources and cache.is_dir() and _sources_state(sources) == state:
        try:
            (cache / STAMP).write_text(json.dumps(state))
        except OSError:  # a read-only install: the index test alone then says warm or not
            pass
    return out


def _command(args: argparse.Namespace) -> int:
    start = time.perf_counter()
    warm = kernels_cached()
    for name, seconds in compile_kernels(args.workers):
        print(f"{name}: {seconds:.1f} s")
    state = "loaded from the cache" if warm else "compiled and cached"
    print(f"kernels {state} in {time.perf_counter() - start:.1f} s ({KERNEL_DIR / '__pycache__'})")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``graspbench compile``."""
    parser = sub.add_parser(
        "compile",
        help="compile the numba kernels (the checks, the finger IK) once (cached on disk)",
        description=__doc__.split("\n\n")[0],
    )
    parser.add_argument(
        "--workers", type=int, default=None, help="processes to compile in (default: CPU count)"
    )
    parser.set_defaults(func=_command)
