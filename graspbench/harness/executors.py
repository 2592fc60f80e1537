"""Where independent tasks (ground-truth labelling) run: here, in a process pool, or on dask.

Every executor maps a picklable top-level function over a list of tasks and yields the results
as they complete (in any order; the caller keys them). Timing never runs here: checks are timed
sequentially in the main process.

- ``local``: in this process, in order.
- ``processes``: :class:`concurrent.futures.ProcessPoolExecutor` with ``workers`` processes
  (spawned, so no thread state is forked).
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


def _processes(func: Callable[[Any], Any], tasks: Sequence[Any], workers: int) -> Iterator[Any]:
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        futures = [pool.submit(func, task) for task in tasks]
        try:
            for future in as_completed(futures):
                yield future.result()
        except BrokenProcessPool as error:
            raise SolverError(
                "a worker process died while labelling (a check ended its process: a native"
                " library exited or crashed); run with executor.kind=local to find the case,"
                " or ground_truth.exact_epsilon=false to skip the borst labels"
            ) from error
        except BaseException:
            for future in futures:
                future.cancel()
            raise


def _dask(
    func: Callable[[Any], Any], tasks: Sequence[Any], workers: int, address: str | None
) -> Iterator[Any]:
    try:
        from distributed import Client, LocalCluster
        from distributed import as_completed as dask_completed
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
            for future in dask_completed(futures):
                yield future.result()
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()


def map_tasks(
    func: Callable[[Any], Any], tasks: Sequence[Any], config: ExecutorConfig
) -> Iterator[Any]:
    """Results of ``func(task)`` for every task, in completion order.

    Parameters
    ----------
    func : a picklable module-level function.
    tasks : picklable arguments, one call each.
    config : the ``executor`` section of the experiment.
    """
    if not tasks:
        return iter(())
    if config.kind == "local":
        return _local(func, tasks)
    if config.kind == "processes":
        return _processes(func, tasks, config.workers)
    return _dask(func, tasks, config.workers, config.address)


__all__ = ["map_tasks"]
