"""Where independent tasks (ground-truth labelling) run: here, in a process pool, or on dask.

Every executor maps a picklable top-level function over a list of tasks and yields the results
as they complete (in any order; the caller keys them). Timing never runs here: checks are timed
sequentially in the main process.

- ``local``: in this process, in order.
- ``processes``: :class:`concurrent.futures.ProcessPoolExecutor` with ``workers`` processes
  (spawned, so no thread state is forked); a task that kills its worker (a native library that
  exits or crashes) is isolated and reported through ``on_crash``, and the others go on.
- ``dask``: :mod:`dask.distributed`; a ``LocalCluster`` of ``workers`` single-threaded worker
  processes by default, or the scheduler at ``address`` (a real cluster).
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from graspbench.exceptions import ConfigError, SolverError
from graspbench.harness.config import ExecutorConfig


def _local(func: Callable[[Any], Any], tasks: Sequence[Any]) -> Iterator[Any]:
    for task in tasks:
        yield func(task)


def _processes(
    func: Callable[[Any], Any],
    tasks: Sequence[Any],
    workers: int,
    split: Callable[[Any], list[Any]],
    on_crash: Callable[[Any, str], Any],
) -> Iterator[Any]:
    """A process pool that survives a task which kills its worker.

    When the pool breaks, the unfinished tasks are split into their smallest parts and rerun in
    a pool of one worker, in order; a part that breaks that pool too is the culprit and yields
    ``on_crash(part, why)``; the rest go on in a fresh pool.
    """
    context = multiprocessing.get_context("spawn")
    pending = list(tasks)
    isolating = False
    while pending:
        finished: set[int] = set()
        pool = ProcessPoolExecutor(max_workers=1 if isolating else workers, mp_context=context)
        try:
            futures = {pool.submit(func, task): i for i, task in enumerate(pending)}
            try:
                for future in as_completed(futures):
                    result = future.result()
                    finished.add(futures[future])
                    yield result
            except BrokenProcessPool:
                pass
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True, cancel_futures=True)
        rest = [task for i, task in enumerate(pending) if i not in finished]
        if not rest:
            return
        if isolating:  # one worker runs the parts in order: the first unfinished one killed it
            yield on_crash(rest[0], "the worker process died in this task")
            rest = rest[1:]
        else:
            rest = [part for task in rest for part in split(task)]
        pending, isolating = rest, True


def _dask(
    func: Callable[[Any], Any],
    tasks: Sequence[Any],
    workers: int,
    address: str | None,
    on_crash: Callable[[Any, str], Any],
) -> Iterator[Any]:
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
        from distributed.scheduler import KilledWorker
    except ImportError as error:  # pragma: no cover - dask[distributed] is a dependency
        raise ConfigError(f"executor.kind: 'dask' needs dask.distributed ({error})") from None
    cluster = None
    try:
        if address is None:
            cluster = LocalCluster(
                n_workers=workers,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=40,
            )
            client = Client(cluster)
        else:
            try:
                client = Client(address, timeout=10)
            except OSError as error:
                raise ConfigError(
                    f"executor.address: cannot reach the dask scheduler {address!r} ({error})"
                ) from None
        try:
            futures = client.map(func, list(tasks), pure=False)
            index = {future.key: i for i, future in enumerate(futures)}
            for future in dask_completed(futures):
                try:
                    result = future.result()
                except KilledWorker as error:  # the task killed its workers (dask retried it)
                    result = on_crash(tasks[index[future.key]], f"dask: {error}")
                yield result
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()


def _alone(task: Any) -> list[Any]:
    return [task]


def _raise(task: Any, why: str) -> Any:
    raise SolverError(f"a worker process died ({why}); task {str(task)[:200]}")


def map_tasks(
    func: Callable[[Any], Any],
    tasks: Sequence[Any],
    config: ExecutorConfig,
    *,
    split: Callable[[Any], list[Any]] = _alone,
    on_crash: Callable[[Any, str], Any] = _raise,
) -> Iterator[Any]:
    """Results of ``func(task)`` for every task, in completion order.

    Parameters
    ----------
    func : a picklable module-level function.
    tasks : picklable arguments, one call each.
    config : the ``executor`` section of the experiment.
    split : a task's smallest parts (run one by one after a worker died).
    on_crash : ``on_crash(part, why)`` is the result of a part that killed its worker (default:
        raise :class:`SolverError`). With ``local`` a dying check ends this process itself.
    """
    if not tasks:
        return iter(())
    if config.kind == "local":
        return _local(func, tasks)
    if config.kind == "processes":
        return _processes(func, tasks, config.workers, split, on_crash)
    return _dask(func, tasks, config.workers, config.address, on_crash)


__all__ = ["map_tasks"]
