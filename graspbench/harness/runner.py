"""Run an experiment: dataset -> exact labels -> every method x settings, timed -> results table.

1. The config is read and every (method, settings) expanded (:mod:`graspbench.harness.config`).
2. The dataset is built (:mod:`graspbench.harness.datasets`).
3. Each case with rows still to compute is labelled with the exact test (``socp``: verdict and
   s*) and, where installed, exact-cone epsilon from ``borst`` (L1 and L-inf). Labelling runs on
   the configured executor; its results do not depend on which one.
4. Every method x settings runs on every case, sequentially in this process: one untimed warm
   call, then ``timing.repeats`` calls, each timed with ``perf_counter_ns`` around
   :func:`graspbench.methods.evaluate` alone; the median is kept. A warm call slower than
   ``timing.budget`` is not repeated (its time is kept). ``timing.warm: false`` drops the warm
   call (the first timed call gives the answer: ``repeats: 1`` is one call per row). A check
   that raises is a row with status ``refused`` (``ProblemTooLarge``), ``unsupported`` (an
   ``OptionError`` or ``ContactSetError`` for this case: the options themselves were checked
   when the config was read) or ``error``
   (anything else), not a crash. A check whose status is not a decided one (``solver_failed``)
   has no verdict and a NaN margin in the table. A check that kills the process is retried once
   on resume, then recorded as ``crashed`` with how each process ended (:class:`CrashGuard`);
   ``retry_crashed=True`` computes crashed rows again.
5. Rows are checkpointed atomically (:class:`~graspbench.harness.results.ResultsStore`); a rerun
   of the same config resumes, skipping keys already in the table (``rerun=True`` recomputes).
   A resume whose settings would change the stored rows (:data:`ROW_KEYS`) refuses, naming the
   keys, so ``config.yaml`` always describes the rows beside it (:func:`check_provenance`).

One run at a time writes to an output folder (:class:`~graspbench.harness.lock.FolderLock`);
the folder is ``output.dir``, or ``runs/<name>`` when the config names none.
"""

from __future__ import annotations

import json
import os
import signal
import statistics
import threading
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from graspbench.contacts import ContactSet
from graspbench.exceptions import (
    ConfigError,
    ContactSetError,
    GraspbenchError,
    OptionError,
    ProblemTooLarge,
)
from graspbench.harness.config import (
    ExperimentConfig,
    MethodRun,
    effective_config,
    expand_methods,
    load_config,
)
from graspbench.harness.datasets import Case, build_dataset, describe_case
from graspbench.harness.executors import map_tasks
from graspbench.harness.lock import FolderLock
from graspbench.harness.results import (
    CRASHED,
    DECIDED,
    ERROR,
    REFUSED,
    SKIPPED,
    TIMEOUT,
    UNSUPPORTED,
    ResultsStore,
    write_table,
)

LABEL_COLUMNS = ["exact_force_closure", "exact_margin", "exact_status", "exact_eps_l1",
                 "exact_eps_linf"]  # fmt: skip
_DESCRIPTOR_COLUMNS = ("m", "mu", "model", "torque_scale", "source", "shape")


@dataclass(frozen=True)
class RunOutcome:
    """What a run produced.

    Attributes
    ----------
    directory : the output folder.
    frame : the whole results table.
    new_rows : rows computed by this run (the others were resumed from disk).
    cases, runs : number of cases and of (method, settings).
    """

    directory: Path
    frame: pd.DataFrame
    new_rows: int
    cases: int
    runs: int


# ----------------------------------------------------------------------------- labelling
#: (cases as (id, ContactSet.describe())), socp options, epsilon norms, time limit [s] of a call)
LabelTask = tuple[list[tuple[str, dict[str, Any]]], dict[str, Any], tuple[str, ...], float]


def label_chunk(task: LabelTask) -> list[dict[str, Any]]:
    """Exact labels of a chunk of cases (runs in a worker; module-level so it pickles).

    Parameters
    ----------
    task : ``(cases, socp_options, norms, limit)`` with cases as ``(id, ContactSet.describe())``,
        ``norms`` the epsilon norms to label with ``borst`` (``"l1"``, ``"linf"``; may be empty)
        and ``limit`` [s] the time after which one epsilon call is abandoned (NaN label).

    Returns
    -------
    One dict per case: ``case`` and the :data:`LABEL_COLUMNS`.
    """
    from graspbench.methods import evaluate

    cases, options, norms, limit = task
    out = []
    for case_id, data in cases:
        cs = ContactSet.from_dict(data)
        row: dict[str, Any] = {"case": case_id}
        try:
            q = evaluate(cs, "socp", **options)
        except GraspbenchError as error:
            row.update(
                exact_force_closure=None, exact_margin=np.nan, exact_status=f"error: {error}"
            )
        else:
            known = q.status in DECIDED
            row.update(
                exact_force_closure=bool(q.force_closure) if known else None,
                exact_margin=float(q.margin) if known else np.nan,
                exact_status=q.status,
            )
        for norm in ("l1", "linf"):
            col = f"exact_eps_{norm}"
            row[col] = np.nan
            if norm in norms:
                try:
                    with call_limit(limit):
                        row[col] = float(evaluate(cs, "borst", norm=norm).margin)
                except (GraspbenchError, CallTimeout):
                    pass
        out.append(row)
    return out


def _split_labels(task: LabelTask) -> list[LabelTask]:
    cases, options, norms, limit = task
    return [([case], options, norms, limit) for case in cases]


def _crashed_labels(task: LabelTask, why: str) -> list[dict[str, Any]]:
    """Labels of cases whose epsilon labelling killed its worker: socp only, epsilon NaN."""
    cases, options, _, limit = task
    return label_chunk((cases, options, (), limit))


def epsilon_norms(config: ExperimentConfig) -> tuple[str, ...]:
    """The norms of the exact-cone epsilon labels (empty when ``borst`` is not used)."""
    from graspbench.methods import available_methods

    flag = config.ground_truth.exact_epsilon
    installed = "borst" in available_methods()
    if flag is True and not installed:
        raise ConfigError(
            "ground_truth.exact_epsilon: true needs the 'borst' method, which is not installed;"
            " accepted values: true, false, 'auto'"
        )
    wanted = installed if flag == "auto" else bool(flag)
    return tuple(config.ground_truth.epsilon_norms) if wanted else ()


def label_cases(
    cases: Sequence[Case],
    config: ExperimentConfig,
    directory: Path,
    progress: Any = None,
    use_cache: bool = True,
) -> dict[str, dict[str, Any]]:
    """Exact labels of ``cases``, cached in ``.labels.csv`` of the output folder.

    ``use_cache=False`` (``--rerun``) recomputes every label.

    Returns a mapping case id -> label columns.
    """
    norms = epsilon_norms(config)
    tag = ",".join(norms) or "-"
    path = directory / ".labels.csv"
    cached: dict[str, dict[str, Any]] = {}
    if path.exists() and use_cache:
        old = pd.read_csv(path, dtype={"case": str, "case_hash": str, "exact_status": str,
                                       "norms": str})  # fmt: skip
        for rec in old.to_dict("records"):
            cached[str(rec["case"])] = rec
    labels: dict[str, dict[str, Any]] = {}
    todo = []
    for case in cases:
        rec = cached.get(case.id)
        if rec is not None and rec.get("case_hash") == case.fingerprint and rec.get("norms") == tag:
            labels[case.id] = {k: rec[k] for k in LABEL_COLUMNS}
        else:
            todo.append(case)
    if todo:
        chunk = config.executor.chunk
        options = dict(config.ground_truth.options)
        tasks: list[LabelTask] = [
            (
                [(c.id, c.contacts.describe()) for c in todo[i : i + chunk]],
                options,
                norms,
                config.timing.time_limit,
            )
            for i in range(0, len(todo), chunk)
        ]
        task_id = None
        if progress is not None:
            task_id = progress.add_task(f"labelling ({config.executor.kind})", total=len(todo))
        results = map_tasks(
            label_chunk, tasks, config.executor, split=_split_labels, on_crash=_crashed_labels
        )
        for result in results:
            for row in result:
                labels[row["case"]] = {k: row[k] for k in LABEL_COLUMNS}
            if progress is not None:
                progress.advance(task_id, len(result))
        hashes = {c.id: c.fingerprint for c in cases}
        table = pd.DataFrame(
            [
                {"case": cid, "case_hash": hashes.get(cid, ""), "norms": tag, **lab}
                for cid, lab in sorted(labels.items())
            ]
        )
        write_table(table, path, parquet=False)
    return labels


# ----------------------------------------------------------------------------- timing
#: how a previous process ended when it left no trace of its own
NO_TRACE = "ended without a trace (SIGKILL, out of memory, power loss or a native exit)"


class CrashGuard:
    """Remembers which check is running, so a check that kills the process is not rerun forever.

    Before each check the key is written to a small file; a normal end, Ctrl-C, SIGTERM or SIGHUP
    removes it (those are the user's, not the check's). A run that finds the file knows the
    previous process died inside that check, and records how where that is knowable: a fatal
    signal in native code (segmentation fault, abort, ...) is written by :mod:`faulthandler` to
    ``fault_log``; anything else left no trace. It retries once (the death may have been a kill
    from outside), and the second death makes the row ``crashed``, its ``error`` naming both
    endings; ``graspbench run --retry-crashed`` computes such rows again.

    Parameters
    ----------
    path : the in-flight file (``.inflight.json`` of the output folder).
    fault_log : where :meth:`watch` has :mod:`faulthandler` write a fatal error.
    """

    def __init__(self, path: Path, fault_log: Path | None = None) -> None:
        self.path = path
        self.fault_log = fault_log
        self.previous: tuple[list[str], int, list[str]] | None = None
        self.endings: list[str] = []
        self._fd: int | None = None  # kept open: a write per check costs microseconds, not an open
        if path.exists():
            try:
                data = json.loads(path.read_text())
                endings = [str(e) for e in data.get("endings", [])]
                self.previous = (list(data["key"]), int(data["attempts"]),
                                 [*endings, self._last_ending()])  # fmt: skip
            except (ValueError, KeyError, TypeError):
                self.previous = None

    def _last_ending(self) -> str:
        """How the previous process ended, from the fault log (``NO_TRACE`` without one)."""
        if self.fault_log is None or not self.fault_log.exists():
            return NO_TRACE
        text = self.fault_log.read_text(errors="replace")
        for line in text.splitlines():
            if line.startswith("Fatal Python error:"):
                return line.split(":", 1)[1].strip() or NO_TRACE
        return NO_TRACE

    @contextmanager
    def watch(self) -> Iterator[None]:
        """Send :mod:`faulthandler`'s report of a fatal signal to ``fault_log`` for the block."""
        import faulthandler
        import sys

        if self.fault_log is None:
            yield
            return
        was_enabled = faulthandler.is_enabled()
        with open(self.fault_log, "w") as handle:
            faulthandler.enable(file=handle, all_threads=False)
            try:
                yield
            finally:
                faulthandler.disable()
                if was_enabled:
                    faulthandler.enable(file=sys.__stderr__ or sys.stderr)
        self.fault_log.unlink(missing_ok=True)

    def enter(self, key: tuple[str, str, str]) -> int:
        """Record that ``key`` is about to run; returns its attempt number (1 = first)."""
        attempts = 1
        self.endings = []
        if self.previous is not None and self.previous[0] == list(key):
            attempts = self.previous[1] + 1
            self.endings = self.previous[2]
            self.previous = None
        if attempts <= 2:
            data = json.dumps({"key": list(key), "attempts": attempts, "endings": self.endings})
            if self._fd is None:
                self._fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            raw = data.encode()
            os.pwrite(self._fd, raw, 0)  # in the page cache at once: it outlives a killed process
            os.ftruncate(self._fd, len(raw))
        return attempts

    def crash_message(self) -> str:
        """The ``error`` text of a crashed row: how each of the two processes ended."""
        told = "; ".join(f"attempt {i + 1}: {e}" for i, e in enumerate(self.endings))
        return "the process died twice in this check" + (f" ({told})" if told else "")

    def clear(self) -> None:
        """The run ended normally (or the user stopped it): nothing is in flight."""
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        self.path.unlink(missing_ok=True)


class Terminated(KeyboardInterrupt):
    """The run was stopped by SIGTERM or SIGHUP (handled like Ctrl-C: not the check's fault)."""


@contextmanager
def stop_signals() -> Iterator[None]:
    """Turn SIGTERM and SIGHUP into :class:`Terminated` for the block (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def _stop(signum: int, frame: Any) -> None:
        raise Terminated(f"stopped by {signal.Signals(signum).name}")

    wanted = [getattr(signal, n) for n in ("SIGTERM", "SIGHUP") if hasattr(signal, n)]
    previous = {sig: signal.signal(sig, _stop) for sig in wanted}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def no_answer(status: str, error: str) -> dict[str, Any]:
    """The measurement columns of a row where the check gave no answer."""
    return {"status": status, "error": error, "force_closure": None, "margin": np.nan,
            "time_s": np.nan, "timed_calls": 0}  # fmt: skip


class CallTimeout(BaseException):
    """A check ran past its time limit (a BaseException, so no ``except Exception`` eats it)."""


@contextmanager
def call_limit(seconds: float | None) -> Iterator[None]:
    """Interrupt the body with :class:`CallTimeout` after ``seconds`` (SIGALRM, main thread only).

    Python-level loops are interrupted; a single long call into native code is interrupted when
    it returns to Python. Elsewhere (a worker thread, no SIGALRM) the body runs unlimited.
    """
    usable = (
        seconds is not None
        and hasattr(signal, "setitimer")
        and threading.current_thread() is threading.main_thread()
    )
    if not usable:
        yield
        return

    def _alarm(signum: int, frame: Any) -> None:
        raise CallTimeout(f"interrupted after the time limit of {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, float(seconds))  # type: ignore[arg-type]
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, previous)


def time_check(
    cs: ContactSet,
    run: MethodRun,
    repeats: int,
    budget: float,
    limit: float | None = None,
    warm: bool = True,
) -> dict[str, Any]:
    """Run one check on one case: verdict, margin, status, median time [s], timed calls.

    The first call gives the answer; with ``warm`` it is untimed (its time kept only when it
    exceeds ``budget``) and ``repeats`` timed calls follow; without, it is the first of the
    ``repeats`` timed calls. Each call is interrupted after ``limit`` seconds (``timeout``).
    """
    from graspbench.methods import evaluate

    try:
        with call_limit(limit):
            start = time.perf_counter_ns()
            q = evaluate(cs, run.method, **run.options)
            first = (time.perf_counter_ns() - start) * 1e-9
        times = [first]
        more = repeats if warm else repeats - 1
        if first <= budget and more > 0:
            if warm:
                times = []  # the warm call is not one of the timed calls
            for _ in range(more):
                with call_limit(limit):
                    start = time.perf_counter_ns()
                    evaluate(cs, run.method, **run.options)
                    times.append((time.perf_counter_ns() - start) * 1e-9)
    except CallTimeout as error:
        return no_answer(TIMEOUT, str(error))
    except ProblemTooLarge as error:
        return no_answer(REFUSED, str(error))
    except (OptionError, ContactSetError) as error:  # options were checked: this case is the cause
        return no_answer(UNSUPPORTED, f"{type(error).__name__}: {error}")
    except Exception as error:  # any failure of a check is a row, not a crash of the run
        return no_answer(ERROR, f"{type(error).__name__}: {error}")
    decided = q.status in DECIDED  # an unanswered check carries no verdict and no margin
    return {
        "status": q.status,
        "error": "",
        "force_closure": bool(q.force_closure) if decided else None,
        "margin": float(q.margin) if decided else np.nan,
        "time_s": float(statistics.median(times)),
        "timed_calls": len(times),
    }


def _case_columns(case: Case) -> dict[str, Any]:
    info = {**describe_case(case.contacts), **case.descriptors}
    extra = {k: v for k, v in info.items() if k not in _DESCRIPTOR_COLUMNS}
    row = {k: info.get(k, "") for k in _DESCRIPTOR_COLUMNS}
    row["descriptors"] = json.dumps(extra, sort_keys=True, default=str) if extra else ""
    row["case_hash"] = case.fingerprint
    return row


def _progress(console: Any, enabled: bool) -> Any:
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )
    from rich.text import Text

    class RateColumn(ProgressColumn):
        def render(self, task: Any) -> Text:
            speed = task.finished_speed or task.speed
            return Text("   - rows/s" if speed is None else f"{speed:7.1f} rows/s")

    return Progress(
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        RateColumn(),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=console,
        disable=not enabled,
    )


def write_effective_config(effective: dict[str, Any], source: Path, directory: Path) -> None:
    """Write ``config.yaml``: the config as run (defaults filled, methods expanded)."""
    from graspbench import __version__
    from graspbench.methods import available_methods

    header = (
        f"# effective config of {source} (graspbench {__version__});"
        f" installed methods: {', '.join(available_methods())}\n"
    )
    text = header + yaml.safe_dump(effective, sort_keys=False)
    directory.mkdir(parents=True, exist_ok=True)
    tmp = directory / ".config.yaml.tmp"
    tmp.write_text(text)
    tmp.replace(directory / "config.yaml")


#: config keys whose values shape the stored rows (the cases and the methods are keyed)
ROW_KEYS = (
    "timing.repeats",
    "timing.budget",
    "timing.warm",
    "timing.time_limit",
    "ground_truth.options",
    "ground_truth.exact_epsilon",
    "ground_truth.epsilon_norms",
)


#: what a row key absent from an older ``config.yaml`` meant (the key came later)
_BEFORE_THE_KEY = {"timing.warm": True}


def _dig(data: Any, dotted: str) -> Any:
    for part in dotted.split("."):
        if not isinstance(data, dict) or part not in data:
            return _BEFORE_THE_KEY.get(dotted, "<missing>")
        data = data[part]
    return data


def check_provenance(directory: Path, effective: dict[str, Any], stored_rows: int) -> None:
    """Refuse to resume rows that were made under other settings than this run's.

    ``config.yaml`` beside the table says how its rows were made; when a key of
    :data:`ROW_KEYS` differs from this run's value, adding rows would mix two experiments in
    one table under one config, so the run stops and names the keys. (Changed cases and methods
    need no refusal: their keys differ, so their old rows are dropped and computed again.)

    Raises
    ------
    ConfigError
        Naming each key with its stored and its new value, and the way out (``--rerun``).
    """
    path = directory / "config.yaml"
    way_out = "run with --rerun to recompute every row, or write elsewhere with --output"
    if not path.exists():
        raise ConfigError(
            f"{directory}: results.csv holds {stored_rows} rows but no config.yaml says how they"
            f" were made; {way_out}"
        )
    try:
        old = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as error:
        raise ConfigError(f"{path}: not valid YAML ({error}); {way_out}") from None
    changed = [
        f"{key}: {_dig(old, key)!r} -> {_dig(effective, key)!r}"
        for key in ROW_KEYS
        if _dig(old, key) != _dig(effective, key)
    ]
    if changed:
        raise ConfigError(
            f"{directory}: the {stored_rows} stored rows were made with other settings ("
            + "; ".join(changed)
            + f"); resuming would mix them with rows made under the new ones: {way_out}"
        )


def output_folder(config: ExperimentConfig, output: str | Path | None) -> Path:
    """``--output``, else ``output.dir``, else ``runs/<name>`` (an ignored run folder)."""
    if output is not None:
        return Path(output)
    if config.output.dir is not None:
        return Path(config.output.dir)
    return Path("runs") / config.name


def run_experiment(
    path: str | Path,
    overrides: Sequence[str] = (),
    *,
    rerun: bool = False,
    retry_crashed: bool = False,
    output: str | Path | None = None,
    console: Any = None,
    progress: bool = True,
    report: bool = True,
) -> RunOutcome:
    """Run (or resume) the experiment in file ``path``; see the module docstring.

    Parameters
    ----------
    path : the experiment YAML file.
    overrides : ``key.path=value`` strings (``--set``).
    rerun : recompute every row instead of resuming.
    retry_crashed : compute the ``crashed`` rows again (each gets two more attempts).
    output : output folder (default the config's ``output.dir``, else ``runs/<name>``).
    console : a :class:`rich.console.Console` for the progress bar and the summary.
    progress : show the progress bar.
    report : write report.md (and the figures when ``output.figures``) at the end.

    Raises
    ------
    OutputLocked
        Another run is writing to the same folder (its pid and start time are named).
    ConfigError
        A bad config, an empty dataset, or stored rows made under other settings
        (:func:`check_provenance`).
    """
    from graspbench.harness.report import wide_console

    console = console or wide_console()
    config, base_dir = load_config(path, overrides)
    runs = expand_methods(config, str(path))
    directory = output_folder(config, output)
    config.output.dir = str(directory)  # the effective config says where it was written
    with FolderLock(directory), stop_signals():
        cases = build_dataset(config.dataset, config.seed, base_dir)
        if not cases:
            raise ConfigError(f"{path}: dataset: it gives no cases, so there is nothing to run")
        effective = effective_config(config, runs)
        effective["ground_truth"]["exact_epsilon"] = bool(epsilon_norms(config))
        store = ResultsStore(
            directory,
            parquet=config.output.parquet,
            every_seconds=config.output.checkpoint_seconds,
            every_rows=config.output.checkpoint_rows,
        )
        if len(store.existing) and not rerun:
            check_provenance(directory, effective, len(store.existing))
        write_effective_config(effective, Path(path), directory)
        return _run_rows(config, runs, cases, store, directory, console, progress, report,
                         rerun=rerun, retry_crashed=retry_crashed)  # fmt: skip


def _run_rows(
    config: ExperimentConfig,
    runs: Sequence[MethodRun],
    cases: Sequence[Case],
    store: ResultsStore,
    directory: Path,
    console: Any,
    progress: bool,
    report: bool,
    *,
    rerun: bool,
    retry_crashed: bool,
) -> RunOutcome:
    from graspbench.harness.report import print_summary, write_report

    keys = [(c.id, r.method, r.settings) for r in runs for c in cases]
    hashes = {c.id: c.fingerprint for c in cases}
    dropped = store.keep([] if rerun else keys, hashes)
    retried = store.drop_status(CRASHED) if retry_crashed else 0
    done = store.done_keys()
    pending = {
        (r.method, r.settings): [c for c in cases if (c.id, r.method, r.settings) not in done]
        for r in runs
    }
    todo_cases = {c.id: c for lst in pending.values() for c in lst}
    total = sum(len(v) for v in pending.values())
    console.print(
        f"[bold]{config.name}[/]: {len(cases)} cases x {len(runs)} method settings ="
        f" {len(keys)} rows; {len(keys) - total} already done"
        + (f", {dropped} stale rows dropped" if dropped and not rerun else "")
        + (f", {retried} crashed rows to retry" if retried else "")
    )
    new_rows = 0
    columns: dict[str, dict[str, Any]] = {}  # a case's label and descriptor columns, made once
    guard = CrashGuard(directory / ".inflight.json", directory / ".fault.log")
    with _progress(console, progress) as bar, guard.watch():
        labels = label_cases(list(todo_cases.values()), config, directory, bar, not rerun)
        task = bar.add_task("checks", total=total)
        try:
            for run in runs:
                bar.update(task, description=f"checks: {run.method:<14}")
                for case in pending[(run.method, run.settings)]:
                    key = (case.id, run.method, run.settings)
                    if run.max_contacts is not None and case.contacts.m > run.max_contacts:
                        why = f"m = {case.contacts.m} > max_contacts = {run.max_contacts}"
                        result = no_answer(SKIPPED, why)
                    elif guard.enter(key) > 2:
                        result = no_answer(CRASHED, guard.crash_message())
                    else:
                        result = time_check(
                            case.contacts,
                            run,
                            config.timing.repeats,
                            config.timing.budget,
                            config.timing.time_limit,
                            config.timing.warm,
                        )
                    if case.id not in columns:
                        columns[case.id] = {**labels[case.id], **_case_columns(case)}
                    row = {
                        "case": case.id,
                        "method": run.method,
                        "settings": run.settings,
                        **result,
                        **columns[case.id],
                    }
                    store.add(row)
                    new_rows += 1
                    bar.advance(task)
            guard.clear()
        except KeyboardInterrupt:  # Ctrl-C, SIGTERM, SIGHUP: the user's, not the check's
            guard.clear()
            raise
        finally:
            store.flush()
    frame = store.frame()
    if report:
        write_report(directory, console=console, figures=config.output.figures)
        print_summary(frame, config.timing, console)
    console.print(f"results: {directory}/results.csv ({len(frame)} rows, {new_rows} new)")
    return RunOutcome(directory, frame, new_rows, len(cases), len(runs))


__all__ = [
    "LABEL_COLUMNS",
    "ROW_KEYS",
    "CrashGuard",
    "RunOutcome",
    "check_provenance",
    "output_folder",
    "label_cases",
    "label_chunk",
    "run_experiment",
    "time_check",
    "write_effective_config",
]
