"""``graspbench compile``: the cache test and the command."""

from __future__ import annotations

import os

import pytest

from graspbench import compile as kernels
from graspbench.cli import main


def test_the_cache_counts_as_warm_only_when_every_kernel_has_a_newer_index(tmp_path, monkeypatch):
    monkeypatch.setattr(kernels, "KERNEL_DIR", tmp_path)
    assert not kernels.kernels_cached()  # no kernel module at all
    (tmp_path / "_jit_a.py").write_text("")
    (tmp_path / "_jit_b.py").write_text("")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "_jit_a.f-1.py311.nbi").write_text("")
    assert not kernels.kernels_cached()  # _jit_b has no cache
    (cache / "_jit_b.g-1.py311.nbi").write_text("")
    assert kernels.kernels_cached()
    os.utime(tmp_path / "_jit_b.py", (2e9, 2e9))  # edited after it was compiled
    assert not kernels.kernels_cached()


def test_the_command_loads_every_kernel(capsys):
    # in this process (workers=1): with the suite's warm cache it only loads the kernels
    assert main(["compile", "--workers", "1"]) == 0
    out = capsys.readouterr().out
    assert all(f"{name}: " in out for name in kernels.TASKS)
    assert "kernels " in out and "__pycache__" in out


def test_the_stamp_of_a_compile_counts_a_module_without_an_index_of_its_own(tmp_path, monkeypatch):
    # a module whose kernels are only inlined into others' (methods/_jit_linalg.py) never gets
    # an index: without the stamp every session would count the cache as cold and reload it
    monkeypatch.setattr(kernels, "KERNEL_DIR", tmp_path)
    monkeypatch.setattr(kernels, "TASKS", {"nothing": lambda: None})
    (tmp_path / "_jit_a.py").write_text("")
    (tmp_path / "_jit_helpers.py").write_text("")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "_jit_a.f-1.py311.nbi").write_text("")
    os.utime(tmp_path / "_jit_helpers.py", (2e9, 2e9))  # newer than any index
    assert not kernels.kernels_cached()  # no stamp: the index test says cold
    assert kernels.compile_kernels(workers=1) == [("nothing", pytest.approx(0.0, abs=1.0))]
    assert kernels.kernels_cached()  # the stamp of that compile
    (tmp_path / "_jit_helpers.py").write_text("# edited\n")
    assert not kernels.kernels_cached()  # an edit after the compile
