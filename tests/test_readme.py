"""The README stays true: its Python snippets run, and the files its commands name exist."""

from __future__ import annotations

import re
import runpy
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def _snippet(marker: str) -> str:
    found = [b for b in _blocks("python") if marker in b]
    assert len(found) == 1, f"no single README python block contains {marker!r}"
    return found[0]


def test_readme_has_the_two_quick_start_commands_and_ci_runs_the_test_one():
    quick = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    bash = re.findall(r"```bash\n(.*?)```", quick, flags=re.S)
    assert [b.strip() for b in bash] == [
        "pip install -e . && graspbench run experiments/fc_compare.yaml --rerun",
        'pip install -e ".[test]" && python -m pytest -q',
    ]
    assert bash[1].strip() in (ROOT / ".ci" / "run").read_text(encoding="utf-8")


def test_using_it_snippet_runs(capsys):
    exec(compile(_snippet("gb.ContactSet(positions"), "README:using-it", "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("True ") and "optimal" in out and "'socp'" in out


def test_models_snippet_runs_and_writes_its_picture(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(_snippet('robots.load("talos_hdh")'), "README:models", "exec"), namespace)
    assert (tmp_path / "scene.png").stat().st_size > 10_000
    assert namespace["res"].success and namespace["d"]


def test_files_named_in_the_readme_exist():
    pattern = r"(?:experiments|paper_figs|results|benchmarks|examples)/[\w./-]+"
    named = set(re.findall(pattern, README))
    named = {n.rstrip(".,:)`") for n in named}
    missing = sorted(  # a stem such as results/planner/planner_methods names its .csv and .md
        n
        for n in named
        if not (ROOT / n).exists() and not any((ROOT / n).parent.glob(Path(n).name + ".*"))
    )
    assert not missing, f"README names files that are not in the repository: {missing}"


@pytest.mark.parametrize("script", ["examples/demo.py"])
def test_example_scripts_run(script):
    done = subprocess.run(
        [sys.executable, str(ROOT / script)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "socp" in done.stdout


@pytest.mark.parametrize("name", sorted(set(re.findall(r"(fig_[a-z_]+)", README))))
def test_figure_scripts_named_in_the_readme_redraw_the_committed_results(name, tmp_path):
    module = runpy.run_path(str(ROOT / "paper_figs" / f"{name}.py"), run_name="not_main")
    out = module["main"](ROOT / "results" / "fc_compare", tmp_path)
    assert out is not None and Path(out).stat().st_size > 10_000
