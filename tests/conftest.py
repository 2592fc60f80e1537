"""Shared test settings: every random test is reproducible from its seed."""

from __future__ import annotations

import os

import matplotlib
import pytest

matplotlib.use("Agg")

from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile(
    "default",
    derandomize=True,
    deadline=None,
    max_examples=60,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


def pytest_configure(config):
    """Compile the numba kernels once, before any test (and before xdist starts its workers).

    Without this, each worker would compile the same kernels at once on a fresh checkout (tens of
    seconds of CPU each). With a warm cache (``graspbench compile`` or an earlier run) this is a
    file-date test and nothing more.
    """
    if hasattr(config, "workerinput"):  # an xdist worker: the controller did it
        return
    from graspbench.compile import compile_kernels, kernels_cached

    if kernels_cached():
        return
    import sys
    import time

    start = time.perf_counter()
    try:
        compile_kernels()
    except Exception as error:  # the tests then compile on first use, and say what fails
        print(f"graspbench: compiling the kernels failed ({error!r})", file=sys.stderr)
        return
    took = time.perf_counter() - start
    print(f"graspbench: compiled the numba kernels in {took:.0f} s (cached)", file=sys.stderr)


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist, keep the tests that share a module-scoped fixture on one worker.

    ``--dist loadgroup`` sends tests of one ``xdist_group`` to the same worker, so an expensive
    module fixture (a planned scene, a dask scheduler) is built once per run, as without xdist,
    not once per worker. Every other test is spread one by one.
    """
    if not config.pluginmanager.hasplugin("xdist"):
        return
    for item in items:
        info = getattr(item, "_fixtureinfo", None)
        if info is None:
            continue
        shared = (
            d.scope in ("module", "package", "class")
            for name in info.names_closure
            for d in info.name2fixturedefs.get(name, ())
        )
        if any(shared):
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::")[0]))
