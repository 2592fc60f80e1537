"""Experiment configs: sweeps, overrides and the messages of bad configs."""

from __future__ import annotations

import json
import sys
import types
from pathlib import Path
from typing import Any

import pytest
import yaml

from graspbench import ConfigError, ContactSet
from graspbench.harness.config import (
    apply_override,
    canonical_settings,
    expand_methods,
    load_config,
    validate_config,
)
from graspbench.harness.datasets import build_dataset
from graspbench.methods import available_methods


def _base(**changes: Any) -> dict[str, Any]:
    data: dict[str, Any] = {"name": "t", "dataset": {"kind": "random", "n": 3}, "output": "r"}
    data.update(changes)
    return data


def _error(data: dict[str, Any]) -> str:
    with pytest.raises(ConfigError) as info:
        expand_methods(validate_config(data, "exp.yaml"), "exp.yaml")
    return str(info.value)


def test_sweep_expands_to_the_product_with_canonical_settings() -> None:
    cfg = validate_config(
        _base(methods=[{"name": "socp", "tol": [1e-8, 1e-6], "max_iter": [50, 100]}])
    )
    runs = expand_methods(cfg)
    assert len(runs) == 4
    assert runs[0].settings == '{"max_iter":50,"tol":1e-08}'
    assert canonical_settings({"b": 1, "a": [2]}) == '{"a":[2],"b":1}'


def test_methods_all_is_every_installed_check() -> None:
    runs = expand_methods(validate_config(_base()))
    assert [r.method for r in runs] == available_methods()
    assert validate_config(_base(methods=None)).methods == "all"


def test_unknown_top_level_key_lists_accepted_keys() -> None:
    msg = _error(_base(seeds=3))
    assert "exp.yaml" in msg and "seeds" in msg and "accepted keys" in msg and "'timing'" in msg


def test_nested_unknown_key_names_the_path() -> None:
    msg = _error(_base(timing={"repeat": 3}))
    assert "timing.repeat" in msg and "'repeats'" in msg


def test_bad_literal_names_value_and_accepted_values() -> None:
    msg = _error(_base(executor={"kind": "spark"}))
    assert "executor.kind" in msg and "'spark'" in msg and "'dask'" in msg
    msg = _error(_base(dataset={"kind": "random", "shapes": ["sphere", "teapot"]}))
    assert "dataset.shapes[1]" in msg and "'teapot'" in msg and "'capsule'" in msg


def test_bad_dataset_kind_and_mixture_part_path() -> None:
    msg = _error(_base(dataset={"kind": "ycb"}))
    assert "dataset.kind" in msg and "'ycb'" in msg and "'boundary'" in msg
    msg = _error(_base(dataset={"kind": "mixture", "parts": [{"kind": "random", "nn": 2}]}))
    assert "dataset.parts[0].nn" in msg


def test_range_error_names_value() -> None:
    msg = _error(_base(timing={"repeats": 0}))
    assert "timing.repeats" in msg and "0" in msg and "greater than or equal to 1" in msg


def test_unknown_method_and_option() -> None:
    msg = _error(_base(methods=[{"name": "socp"}, {"name": "magic"}]))
    assert "methods[1].name" in msg and "'magic'" in msg and "socp" in msg
    assert expand_methods(
        validate_config(_base(methods=[{"name": "socp"}, {"name": "magic", "optional": True}]))
    )
    msg = _error(_base(methods=[{"name": "socp", "tolerance": 1e-3}]))
    assert "methods[0]" in msg and "tolerance" in msg and "tol=" in msg
    msg = _error(_base(methods=[{"name": "socp", "tol": []}]))
    assert "methods[0].tol" in msg and "empty" in msg


def test_figures_by_name_and_an_unknown_name() -> None:
    out = validate_config(_base(output={"figures": ["fp_vs_fn", "accuracy_vs_time", "fp_vs_fn"]}))
    assert out.output.figures == ["fp_vs_fn", "accuracy_vs_time"]
    assert validate_config(_base(output={"figures": False})).output.figures is False
    msg = _error(_base(output={"figures": ["accuracy_vs_time", "speed"]}))
    assert "output.figures" in msg and "'speed'" in msg and "margin_vs_exact" in msg


def test_missing_required_keys() -> None:
    msg = _error({"name": "t"})
    assert msg.endswith("dataset: required key is missing")  # output is optional


def test_the_output_folder_defaults_to_an_ignored_run_folder() -> None:
    from graspbench.harness.config import validate_config
    from graspbench.harness.runner import output_folder

    config = validate_config({"name": "t", "dataset": {"kind": "random"}})
    assert config.output.dir is None
    assert output_folder(config, None) == Path("runs/t")
    assert output_folder(config, "results/t") == Path("results/t")
    named = validate_config({"name": "t", "dataset": {"kind": "random"}, "output": "elsewhere"})
    assert output_folder(named, None) == Path("elsewhere")


def test_set_overrides_with_yaml_values(tmp_path: Path) -> None:
    path = tmp_path / "e.yaml"
    path.write_text(yaml.safe_dump(_base(methods=[{"name": "socp"}])))
    cfg, _ = load_config(path, ["dataset.n=7", "timing.repeats=2", "methods.0.tol=[1e-6, 1e-7]",
                                "executor={kind: processes}"])  # fmt: skip
    assert cfg.dataset.n == 7  # type: ignore[union-attr]
    assert cfg.timing.repeats == 2 and cfg.executor.kind == "processes"
    assert len(expand_methods(cfg)) == 2
    data: dict[str, Any] = {"a": [1, 2]}
    with pytest.raises(ConfigError, match="expected key.path=value"):
        apply_override(data, "a")
    with pytest.raises(ConfigError, match="does not index"):
        apply_override(data, "a.5.b=1")


def test_unreadable_and_invalid_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_config(bad)


def test_file_dataset_errors_name_index_and_field(tmp_path: Path) -> None:
    grasps = [
        {"id": "a", "positions": [[0, 0, 1]], "normals": [[0, 0, -1]], "friction": 0.5},
        {"id": "b", "positions": [[0, 0, 1]], "normals": [[0, 0, 0]], "friction": 0.5},
    ]
    (tmp_path / "g.json").write_text(json.dumps(grasps))
    cfg = validate_config(_base(dataset={"kind": "file", "path": "g.json"}))
    with pytest.raises(ConfigError) as info:
        build_dataset(cfg.dataset, 0, tmp_path)
    assert "[1]" in str(info.value) and "'b'" in str(info.value) and "normals" in str(info.value)
    grasps[1] = {"id": "a", "positions": [[0, 0, 1]], "normals": [[0, 0, 1]], "friction": 0.5}
    (tmp_path / "g.json").write_text(json.dumps(grasps))
    with pytest.raises(ConfigError, match="'a' is used twice"):
        build_dataset(cfg.dataset, 0, tmp_path)
    grasps[1] = {"id": "c", "positions": [[0, 0, 1]], "normals": [[0, 0, 1]], "mu": 0.5}
    (tmp_path / "g.json").write_text(json.dumps(grasps))
    with pytest.raises(ConfigError, match=r"missing key\(s\) \['friction'\]"):
        build_dataset(cfg.dataset, 0, tmp_path)


def test_planner_dataset_without_planner_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "graspbench.planner.dataset", None)  # import fails
    cfg = validate_config(_base(dataset={"kind": "planner"}))
    with pytest.raises(ConfigError, match="planner dataset is not available"):
        build_dataset(cfg.dataset, 0, Path("."))


def test_planner_dataset_takes_the_planner_cases(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = types.ModuleType("graspbench.planner.dataset")
    seen: dict[str, Any] = {}

    def planner_cases(
        params: dict[str, Any], seed: int, base_dir: Path | None = None
    ) -> list[tuple[str, ContactSet, dict]]:
        seen.update(params=params, seed=seed, base_dir=base_dir)
        cs = ContactSet([[0.0, 0, 0.05], [0, 0, -0.05]], [[0, 0, -1], [0, 0, 1]], friction=0.5)
        return [("can-0", cs, {"scenario": "can", "style": "pinch"})]

    fake.planner_cases = planner_cases  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "graspbench.planner.dataset", fake)
    cfg = validate_config(_base(seed=9, dataset={"kind": "planner", "params": {"poses": 2}}))
    (case,) = build_dataset(cfg.dataset, cfg.seed, Path("exp"))
    assert seen == {"params": {"poses": 2}, "seed": 9, "base_dir": Path("exp")}
    assert case.id == "can-0" and case.descriptors["source"] == "planner"
    assert case.descriptors["style"] == "pinch" and case.contacts.m == 2
