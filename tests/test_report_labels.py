"""Row labels of the report: each row names the options that tell it apart, no more."""

from __future__ import annotations

import json

import pandas as pd

from graspbench.harness.report import add_labels
from graspbench.methods import resolve_options


def _rows(settings: list[dict]) -> pd.DataFrame:
    full = [json.dumps(resolve_options("ellipsoid", s), sort_keys=True) for s in settings]
    return pd.DataFrame({"method": "ellipsoid", "settings": full, "case": range(len(full))})


def test_a_default_option_is_shown_only_where_a_sibling_differs_in_it_alone():
    alpha = 0.7071067811865476
    frame = _rows(
        [
            {"variant": "one", "alpha": 0.5},
            {"variant": "one", "alpha": alpha},
            {"variant": "two", "rule": "all"},
            {"variant": "two", "rule": "any"},
        ]
    )
    assert add_labels(frame)["label"].tolist() == [
        "ellipsoid alpha=0.5",
        "ellipsoid alpha=0.707107",  # the default, shown: its sibling differs in alpha alone
        "ellipsoid rule=all variant=two",  # the default alpha is not a difference here
        "ellipsoid rule=any variant=two",
    ]


def test_labels_stay_unique_in_a_full_sweep():
    frame = _rows(
        [{"alpha": a, "tangential": t} for a in (0.5, 0.7071067811865476) for t in (0.5, 1.0)]
    )
    labels = add_labels(frame)["label"].tolist()
    assert len(set(labels)) == 4
    assert "ellipsoid alpha=0.707107 tangential=1" in labels
