"""The command line as a newcomer meets it: ``--help`` examples that run, a table that fits.

The small example of ``run --help`` runs for real (into a temporary folder); the two that run
the whole main job are checked up to the point where they would start computing (the config
loads, the methods expand, the output folder is the one the help names and git ignores it):
the full job takes a minute or more and is the lead's reference run, not a unit test.
"""

from __future__ import annotations

import re
import shlex
import subprocess
from pathlib import Path

import pytest

from graspbench.cli import build_parser, main
from graspbench.harness.cli import EXAMPLES
from graspbench.harness.config import expand_methods, load_config
from graspbench.harness.runner import output_folder

ROOT = Path(__file__).resolve().parents[1]


def _help(command: str) -> str:
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices[command].format_help()  # type: ignore[attr-defined]


@pytest.mark.parametrize("width", [80, 100, 200])
def test_methods_table_fits_the_terminal(width, monkeypatch, capsys):
    from graspbench.methods import available_methods

    monkeypatch.setenv("COLUMNS", str(width))
    assert main(["methods"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert max(len(line) for line in lines) <= width
    assert max(len(line) for line in lines) >= width - 2  # it uses the room it has
    for name in available_methods():
        assert re.search(rf"^│ {name} ", out, flags=re.M), name
    assert ("reference" in lines[2]) == (width >= 140)  # the header row


def test_every_set_example_in_the_help_applies_to_the_main_job():
    fragments = []
    for command in ("run", "plan"):
        text = " ".join(_help(command).split())  # argparse wraps lines
        fragments += re.findall(r"e\.g\. --set ([\w.]+=\S+)", text)
    assert fragments, "no --set example found"
    for fragment in fragments:
        config, _ = load_config(ROOT / "experiments/fc_compare.yaml", [fragment.rstrip(".,)")])
        assert expand_methods(config)


def test_the_help_lists_every_example_it_is_tested_with():
    for command, examples in EXAMPLES.items():
        text = _help(command)
        for cmd, what in examples:
            assert f"  {cmd}\n      {what}" in text


def _args(cmd: str) -> list[str]:
    words = shlex.split(cmd)
    assert words[0] == "graspbench"
    return words[1:]


def test_the_main_job_examples_write_where_the_help_says(monkeypatch):
    monkeypatch.chdir(ROOT)
    main_job, reference, _ = (cmd for cmd, _ in EXAMPLES["run"])
    for cmd, folder in ((main_job, "runs/fc_compare"), (reference, "results/fc_compare")):
        args = build_parser().parse_args(_args(cmd))
        config, _ = load_config(args.config, args.overrides)
        assert len(expand_methods(config)) >= 10
        assert output_folder(config, args.output) == Path(folder)
    ignored = subprocess.run(
        ["git", "check-ignore", "-q", "runs/fc_compare/results.csv"], cwd=ROOT, check=False
    )
    assert ignored.returncode == 0, "runs/ is not ignored by git"
    tracked = subprocess.run(
        ["git", "ls-files", "--error-unmatch", "results/fc_compare/results.csv"], cwd=ROOT,
        capture_output=True, check=False,
    )  # fmt: skip
    assert tracked.returncode == 0, "the committed reference is not where the help says"


def test_the_small_run_and_report_examples_run(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    _, _, small = (cmd for cmd, _ in EXAMPLES["run"])
    out = tmp_path / "quick"
    args = [a if a != "runs/quick" else str(out) for a in _args(small)]
    assert str(out) in args, "the small example no longer writes to runs/quick"
    assert main([*args, "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "12 cases x" in printed and "0 already done" in printed
    assert (out / "report.md").read_text().count("## Summary") == 1
    ((report_cmd, _),) = EXAMPLES["report"]
    report_args = [a if a != "runs/quick" else str(out) for a in _args(report_cmd)]
    (out / "report.md").unlink()
    assert main(report_args) == 0
    assert "## Summary" in (out / "report.md").read_text()
