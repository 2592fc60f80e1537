"""The results table: one long table keyed by (case, method, settings), written atomically.

``results.csv`` is the source of truth (``results.parquet`` is written beside it from the same
frame). Every write goes to a temporary file in the same folder, is flushed to disk and then
``os.replace``-d over the old file, so a run killed at any moment leaves the last complete table;
a resumed run skips the keys already there, so no row is lost or written twice.
"""

from __future__ import annotations

import os
import tempfile
import time
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from graspbench.exceptions import ResultsError
from graspbench.quality import DEGENERATE, INACCURATE, INFEASIBLE, OPTIMAL, RANK_DEFICIENT

KEY = ["case", "method", "settings"]
#: every column, in order (descriptor columns after the measurements)
COLUMNS = [
    *KEY,
    "force_closure",
    "margin",
    "status",
    "error",
    "time_s",
    "timed_calls",
    "exact_force_closure",
    "exact_margin",
    "exact_status",
    "exact_eps_l1",
    "exact_eps_linf",
    "m",
    "mu",
    "model",
    "torque_scale",
    "source",
    "shape",
    "descriptors",
    "case_hash",
]
_TEXT = ("case", "method", "settings", "status", "error", "exact_status", "model", "source",
         "shape", "descriptors", "case_hash")  # fmt: skip
_BOOL = ("force_closure", "exact_force_closure")
_FLOAT = ("margin", "time_s", "exact_margin", "exact_eps_l1", "exact_eps_linf", "mu",
          "torque_scale")  # fmt: skip
_INT = ("m", "timed_calls")

#: statuses of :data:`graspbench.quality.STATUSES` that carry an answer (a verdict and a
#: margin); any other status (``solver_failed``, and those the harness adds) has none
DECIDED = (OPTIMAL, RANK_DEFICIENT, DEGENERATE, INFEASIBLE, INACCURATE)
#: statuses the harness adds to those of :data:`graspbench.quality.STATUSES`
REFUSED = "refused"  #: the check raised ProblemTooLarge
ERROR = "error"  #: the check raised; the ``error`` column has the text
SKIPPED = "skipped"  #: the config excludes the case (``max_contacts``)
CRASHED = "crashed"  #: the process died twice while running this check on this case
UNSUPPORTED = "unsupported"  #: the check does not take this case (OptionError at run time)
TIMEOUT = "timeout"  #: a call ran past ``timing.time_limit`` and was interrupted
#: rows that carry no answer of the check
NO_ANSWER = (REFUSED, UNSUPPORTED, ERROR, SKIPPED, CRASHED, TIMEOUT)


def _text(values: Any) -> np.ndarray:
    """Strings, a missing value (None, NaN, NA) as ``""``: pandas' ``string`` reading of it."""
    return np.array(["" if v is None or v is pd.NA or v != v else str(v) for v in values], object)


def normalise(frame: pd.DataFrame) -> pd.DataFrame:
    """Columns in :data:`COLUMNS` order with fixed dtypes (missing columns filled).

    Built column by column into one new frame (assigning into a copy costs pandas' block
    management per column, about 40 ms a checkpoint of a few rows).
    """
    n = len(frame)
    have = set(frame.columns)
    out: dict[str, Any] = {}
    for col in COLUMNS:
        given = frame[col] if col in have else pd.Series([pd.NA] * n, index=frame.index)
        if col in _TEXT:
            out[col] = pd.Series(_text(given.to_numpy(dtype=object)), frame.index).astype(str)
        elif col in _BOOL:
            out[col] = given.astype("boolean")
        elif col in _FLOAT:
            out[col] = (
                given.to_numpy()
                if given.dtype == np.float64
                else pd.to_numeric(given, errors="coerce").astype(float)
            )
        else:
            out[col] = pd.to_numeric(given, errors="coerce").astype("Int64")
    for col in frame.columns:
        if col not in out:
            out[col] = frame[col]
    return pd.DataFrame(out, index=frame.index)


def sort_rows(frame: pd.DataFrame) -> pd.DataFrame:
    """Rows sorted by the key; one row per key (the last one wins)."""
    frame = frame.drop_duplicates(subset=KEY, keep="last")
    return frame.sort_values(KEY, kind="mergesort").reset_index(drop=True)


_UMASK = os.umask(0)
os.umask(_UMASK)


def _replace_atomically(path: Path, write: Any) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; a results file is as readable as any
    try:
        write(tmp)
        with open(tmp, "rb+") as handle:
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_table(frame: pd.DataFrame, csv_path: Path, parquet: bool = True) -> None:
    """Write ``frame`` to ``csv_path`` (and ``.parquet`` beside it), each atomically."""
    _replace_atomically(csv_path, lambda tmp: frame.to_csv(tmp, index=False))
    if parquet:
        _replace_atomically(
            csv_path.with_suffix(".parquet"), lambda tmp: frame.to_parquet(tmp, index=False)
        )


#: columns a results table must have to be read (the others are filled when missing)
REQUIRED = (*KEY, "force_closure", "margin", "status", "exact_force_closure")


def read_results(path: str | Path, *, allow_empty: bool = False) -> pd.DataFrame:
    """Read a results table (a folder, a ``.csv`` or a ``.parquet``) with its dtypes fixed.

    ``allow_empty``: a table with a header and no rows (a run stopped before its first row) is
    read as an empty table instead of refused.

    Raises
    ------
    ResultsError
        When the folder or file is missing, unreadable, or not a results table (the message
        names the file and the missing columns).
    """
    p = Path(path)
    if p.is_dir():
        p = p / "results.csv"
    if not p.is_file():
        where = "no results.csv in this folder" if p.name == "results.csv" else "does not exist"
        raise ResultsError(f"{p}: {where} (a results folder is written by `graspbench run CONFIG`)")
    stat = p.stat()
    stamp = (str(p.resolve()), stat.st_ino, stat.st_mtime_ns, stat.st_size)
    if _LAST_READ and _LAST_READ[0] == stamp and (len(_LAST_READ[1]) or allow_empty):
        return _LAST_READ[1].copy()  # the report and each figure script read the same file
    frame = _read_table(p, allow_empty)
    _LAST_READ[:] = [stamp, frame]
    return frame.copy()


#: ``[(path, inode, mtime [ns], size), frame]`` of the last table read (a run replaces its
#: table, a new inode; an edit in place changes the mtime or the size)
_LAST_READ: list[Any] = []


def _read_table(p: Path, allow_empty: bool) -> pd.DataFrame:
    try:
        if p.suffix == ".parquet":
            frame = pd.read_parquet(p)
        else:
            missing = {c: ["", "nan", "NaN", "<NA>"] for c in (*_BOOL, *_FLOAT, *_INT)}
            frame = pd.read_csv(
                p, dtype={c: "string" for c in _TEXT}, keep_default_na=False, na_values=missing
            )
    except (ValueError, OSError, UnicodeDecodeError, ImportError) as error:
        raise ResultsError(f"{p}: not a readable results table ({error})") from None
    absent = [c for c in REQUIRED if c not in frame.columns]
    if absent:
        raise ResultsError(
            f"{p}: not a results table: missing column(s) {absent}"
            f" (found {list(frame.columns)[:8]})"
        )
    if not len(frame) and not allow_empty:
        raise ResultsError(f"{p}: the table holds no rows (nothing was run into this folder)")
    try:
        return normalise(frame)
    except (TypeError, ValueError) as error:
        raise ResultsError(f"{p}: a column has values of the wrong kind ({error})") from None


class ResultsStore:
    """The results of one experiment folder, checkpointed while rows arrive.

    Parameters
    ----------
    directory : the experiment's output folder.
    parquet : also write ``results.parquet``.
    every_seconds : [s] write at least this often while rows arrive.
    every_rows : ... or after this many new rows.
    """

    def __init__(
        self,
        directory: str | Path,
        *,
        parquet: bool = True,
        every_seconds: float = 5.0,
        every_rows: int = 200,
    ) -> None:
        self.directory = Path(directory)
        self.csv_path = self.directory / "results.csv"
        self.parquet = parquet
        self.every_seconds = every_seconds
        self.every_rows = every_rows
        if self.csv_path.exists():
            self._old = read_results(self.csv_path, allow_empty=True)
        else:
            self._old = normalise(pd.DataFrame(columns=COLUMNS))
        self._new: list[dict[str, Any]] = []
        self._unsaved = 0
        self._last = time.monotonic()

    @property
    def existing(self) -> pd.DataFrame:
        """Rows that were on disk when the store was opened."""
        return self._old

    def keep(self, keys: Iterable[tuple[str, str, str]], hashes: Mapping[str, str]) -> int:
        """Keep only old rows whose key is in ``keys`` and whose case hash still matches.

        Returns the number of rows dropped.
        """
        wanted = set(keys)
        old = self._old
        ok = [
            (c, m, s) in wanted and hashes.get(c) == h
            for c, m, s, h in zip(old["case"], old["method"], old["settings"], old["case_hash"],
                                  strict=True)
        ]  # fmt: skip
        dropped = len(old) - int(sum(ok))
        self._old = old[np.asarray(ok, dtype=bool)].reset_index(drop=True)
        if dropped:
            self._unsaved += dropped
        return dropped

    def drop_status(self, status: str) -> int:
        """Forget the old rows with ``status`` (they are computed again); returns how many."""
        hit = (self._old["status"] == status).to_numpy(dtype=bool)
        self._old = self._old[~hit].reset_index(drop=True)
        self._unsaved += int(hit.sum())
        return int(hit.sum())

    def done_keys(self) -> set[tuple[str, str, str]]:
        """Keys already in the table."""
        old = self._old
        return set(zip(old["case"], old["method"], old["settings"], strict=True))

    def add(self, row: dict[str, Any]) -> None:
        """Add one row; write a checkpoint when enough rows or seconds have passed."""
        self._new.append(row)
        self._unsaved += 1
        if self._unsaved >= self.every_rows or time.monotonic() - self._last >= self.every_seconds:
            self.flush()

    def frame(self) -> pd.DataFrame:
        """The whole table as it stands (old and new rows), sorted."""
        if not self._new:
            return sort_rows(self._old)  # normalised when read or flushed
        # both parts normalised, so the concatenation is too (no pass over the whole table)
        new = normalise(pd.DataFrame(self._new))
        return sort_rows(pd.concat([self._old, new], ignore_index=True))

    def flush(self) -> None:
        """Write the table now (atomically)."""
        frame = self.frame()
        write_table(frame, self.csv_path, self.parquet)
        self._old = frame
        self._new = []
        self._unsaved = 0
        self._last = time.monotonic()


__all__ = [
    "COLUMNS",
    "CRASHED",
    "DECIDED",
    "ERROR",
    "KEY",
    "NO_ANSWER",
    "REFUSED",
    "SKIPPED",
    "TIMEOUT",
    "UNSUPPORTED",
    "ResultsStore",
    "normalise",
    "read_results",
    "sort_rows",
    "write_table",
]
