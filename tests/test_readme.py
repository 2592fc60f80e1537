"""The README stays true: its commands and Python snippets run, the files it names exist, and its
results table is the committed report's."""

from __future__ import annotations

import re
import runpy
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")
DOCS = {p.name: p.read_text(encoding="utf-8") for p in sorted((ROOT / "docs").glob("*.md"))}


def _blocks(language: str, text: str = README) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.S)


def _snippet(marker: str, text: str = README) -> str:
    found = [b for b in _blocks("python", text) if marker in b]
    assert len(found) == 1, f"no single python block contains {marker!r}"
    return found[0]


def _commands(text: str = README) -> list[str]:
    """Every command line of the bash blocks, without its comment."""
    lines = [line.split("  #")[0].strip() for b in _blocks("bash", text) for line in b.splitlines()]
    return [line for line in lines if line]


def test_readme_has_the_two_quick_start_commands_and_ci_runs_the_test_one():
    quick = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    bash = re.findall(r"```bash\n(.*?)```", quick, flags=re.S)
    assert [b.strip() for b in bash] == [
        "pip install -e . && graspbench run experiments/fc_compare.yaml",
        'pip install -e ".[test]" && python -m pytest -q -n auto',
    ]
    assert bash[1].strip() in (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def test_using_it_snippet_runs(capsys):
    exec(compile(_snippet("gb.ContactSet(positions"), "README:using-it", "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("True ") and "optimal" in out and "'socp'" in out


def test_models_snippet_runs_and_writes_its_picture(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    snippet = _snippet("scene.png", DOCS["planner.md"])
    exec(compile(snippet, "docs/planner.md:models", "exec"), namespace)
    assert (tmp_path / "scene.png").stat().st_size > 10_000
    assert namespace["res"].success and namespace["d"]


def test_files_named_in_the_readme_and_docs_exist():
    pattern = r"(?<![\w/])(?:experiments|paper_figs|results|benchmarks|examples|docs)/[\w./-]+"
    named = set(re.findall(pattern, README + "".join(DOCS.values())))
    named = {n for n in named if not n.startswith("results/planner/")}  # written by a run
    named = {n.rstrip(".,:)`") for n in named}
    missing = sorted(  # a stem such as results/planner/planner_methods names its .csv and .md
        n
        for n in named
        if not (ROOT / n).exists() and not any((ROOT / n).parent.glob(Path(n).name + ".*"))
    )
    assert not missing, f"README names files that are not in the repository: {missing}"


@pytest.mark.parametrize("script", ["examples/demo.py"])
def test_example_scripts_run(script, capsys):
    # run as `python examples/demo.py` runs it (as __main__), in this process: a fresh
    # interpreter would only add its start-up and the imports
    runpy.run_path(str(ROOT / script), run_name="__main__")
    assert "socp" in capsys.readouterr().out


@pytest.mark.parametrize(
    "name", sorted(set(re.findall(r"(fig_[a-z_]+)", README + DOCS["harness.md"])))
)
def test_figure_scripts_named_in_the_readme_redraw_the_committed_results(name, tmp_path):
    module = runpy.run_path(str(ROOT / "paper_figs" / f"{name}.py"), run_name="not_main")
    folder = "planner" if name.startswith("fig_planner") else "fc_compare"  # the tables it reads
    out = module["main"](ROOT / "results" / folder, tmp_path)
    assert out is not None and Path(out).stat().st_size > 10_000


def _summary_table(text: str) -> str:
    body = text.split("## Summary", 1)[1].split("\n## ", 1)[0]
    return "\n".join(line for line in body.splitlines() if line.startswith("|"))


def test_the_readme_table_is_the_committed_reports_summary():
    report = (ROOT / "results" / "fc_compare" / "report.md").read_text(encoding="utf-8")
    begin, end = "<!-- fc_compare summary: begin -->", "<!-- fc_compare summary: end -->"
    ours = README.split(begin, 1)[1].split(end, 1)[0].strip()
    theirs = _summary_table(report)
    assert theirs.count("\n") >= 5
    assert ours == theirs, (
        "README.md's fc_compare table differs from results/fc_compare/report.md: paste the"
        f" report's Summary table between the two markers:\n{theirs}"
    )


def test_every_readme_command_is_run_by_a_test(tmp_path, monkeypatch, capsys):
    """Each command is a Quick start line, a --help example (run in test_harness_cli.py), or one
    of the planner lines, run (or, for the full planner experiment, loaded) here."""
    from graspbench.cli import main
    from graspbench.harness.cli import EXAMPLES
    from graspbench.planner.dataset import load_experiment, scenario_path

    examples = {cmd for cmds in EXAMPLES.values() for cmd, _ in cmds}
    commands = _commands()
    assert len(commands) >= 6
    monkeypatch.chdir(ROOT)
    for command in commands:
        if command.startswith("pip install") or command in examples:
            continue
        words = shlex.split(command)
        assert words[:2] == ["graspbench", "plan"], f"no test runs {command!r}"
        if "--experiment" in words:
            path = words[words.index("--experiment") + 1]
            cfg = load_experiment(path)
            for scenario in cfg["dataset"]["scenarios"]:
                assert scenario_path(scenario, (ROOT / path).parent).is_file()
            continue
        out = tmp_path / "plan.json"
        args = [str(out) if w.startswith("runs/") else w for w in words[1:]]
        assert main(args) in (0, 1)  # 1: planned, no grasp found (said on stdout)
        assert out.exists() and "can_waist:" in capsys.readouterr().out
