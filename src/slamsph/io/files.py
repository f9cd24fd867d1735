"""Files that survive a killed run: CSV logs flushed line by line, other files written
atomically (temporary file in the same folder, then rename).

The temporary file is created like any other file (``os.open`` with mode 0o666, which the
umask trims: 0644 under the usual umask 022), so the renamed file has the mode an ordinary
file gets; ``tempfile.mkstemp`` would make it 0600, private to its owner."""

from __future__ import annotations

import json
import math
import os
import secrets
from contextlib import contextmanager
from pathlib import Path


def writable_folder(path: str | Path, *, what: str = "output folder") -> Path:
    """``path`` as a folder this process can write into, made (with its parents) if missing;
    a ConfigError naming it otherwise (before anything is computed or written)."""
    from ..config import ConfigError

    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ConfigError(f"{what} {path} exists and is not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"{what} {path} cannot be made: {exc.strerror}") from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise ConfigError(f"{what} {path} is not writable (permission denied)")
    return path


def _new_temp_file(path: Path, suffix: str) -> tuple[int, str]:
    """(descriptor, name) of a new, empty file ``.NAME.<random>SUFFIX`` beside ``path``,
    created exclusively with the mode the umask gives an ordinary file."""
    for _ in range(100):
        tmp = str(path.parent / f".{path.name}.{secrets.token_hex(4)}{suffix}")
        try:
            return os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666), tmp
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name beside {path}")


@contextmanager
def atomic_path(path: str | Path, *, suffix: str = ".tmp"):
    """Yield a temporary path next to ``path``; when the block ends without an error the file
    written there is renamed onto ``path`` (atomic on POSIX), else it is removed. For writers
    that take a file name (meshio, numpy); ``suffix`` keeps an extension they look at."""
    path = Path(path)
    fd, tmp = _new_temp_file(path, suffix)
    os.close(fd)
    try:
        yield Path(tmp)
        with open(tmp, "rb") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file and an atomic rename."""
    path = Path(path)
    fd, tmp = _new_temp_file(path, ".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def check_ours_or_absent(path: str | Path, first_line: str, *, what: str) -> Path:
    """``path`` if it does not exist or its first line is ``first_line`` (an earlier output of
    the same command, which may be replaced); a ConfigError otherwise: slamsph never
    overwrites a file it did not write."""
    from ..config import ConfigError

    path = Path(path)
    if path.exists():
        try:
            with open(path, encoding="utf-8", errors="replace") as fh:
                head = fh.readline().rstrip("\n")
        except OSError as exc:
            raise ConfigError(f"{what} {path} exists and cannot be read: {exc.strerror}") from None
        if head != first_line:
            raise ConfigError(f"{what} {path} exists and slamsph did not write it: choose another --out")
    return path


def _json_safe(obj):
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_safe(v) for v in obj]
    if hasattr(obj, "item") and callable(obj.item):  # numpy scalars
        return _json_safe(obj.item())
    return obj


def atomic_write_json(path: str | Path, data: dict) -> None:
    atomic_write_text(path, json.dumps(_json_safe(data), indent=2, sort_keys=False) + "\n")


class CsvLog:
    """A CSV file appended one row at a time, each row flushed, so a killed run leaves only
    whole lines. ``rows`` counts the data rows in the file. With ``truncate_to`` (a row count,
    used when resuming a run) the existing file is cut back to its header and that many rows
    and then appended to."""

    def __init__(self, path: str | Path, columns: list[str], *, append: bool = False,
                 truncate_to: int | None = None):
        self.path = Path(path)
        self.columns = list(columns)
        self.rows = 0
        if truncate_to is not None:
            truncate_rows(self.path, truncate_to)
            append = True
        exists = self.path.exists() and self.path.stat().st_size > 0
        if append and exists:
            self.rows = count_rows(self.path)
        self._fh = open(self.path, "a" if append and exists else "w", encoding="utf-8")
        if not (append and exists):
            self._fh.write(",".join(self.columns) + "\n")
            self._fh.flush()

    def write(self, values) -> None:
        if len(values) != len(self.columns):
            raise ValueError(f"{self.path.name}: {len(values)} values for {len(self.columns)} columns")
        self._fh.write(",".join(_fmt(v) for v in values) + "\n")
        self._fh.flush()
        self.rows += 1

    def sync(self) -> None:
        """Make the rows written so far durable (before a checkpoint records their count)."""
        if not self._fh.closed:
            self._fh.flush()
            os.fsync(self._fh.fileno())

    def close(self) -> None:
        if not self._fh.closed:
            self._fh.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def count_rows(path: str | Path) -> int:
    """Number of complete data rows (lines after the header that end in a newline)."""
    with open(path, "rb") as fh:
        data = fh.read()
    return max(data.count(b"\n") - 1, 0)


def truncate_rows(path: str | Path, rows: int) -> None:
    """Cut the CSV at ``path`` back to its header and its first ``rows`` data rows (dropping
    rows written after a checkpoint and any partial last line)."""
    path = Path(path)
    with open(path, "rb") as fh:
        data = fh.read()
    end = -1
    for _ in range(rows + 1):  # header + rows
        end = data.find(b"\n", end + 1)
        if end < 0:
            raise ValueError(f"{path.name} has fewer than {rows} rows; cannot resume from it")
    with open(path, "r+b") as fh:
        fh.truncate(end + 1)
        fh.flush()
        os.fsync(fh.fileno())


def _fmt(v) -> str:
    v = float(v)
    if math.isnan(v):
        return "nan"
    return repr(v) if abs(v) >= 1e-3 or v == 0 else f"{v:.10e}"


def read_csv(path: str | Path) -> dict[str, "numpy.ndarray"]:
    """Read a CSV written by CsvLog (header row, numeric rows; '#' lines skipped)."""
    import numpy as np

    with open(path, encoding="utf-8") as fh:
        lines = [ln for ln in fh.read().splitlines() if ln and not ln.startswith("#")]
    header = lines[0].split(",")
    if len(lines) == 1:
        return {h: np.empty(0) for h in header}
    data = np.array([[float(x) for x in ln.split(",")] for ln in lines[1:]], dtype=float)
    data = np.atleast_2d(data)
    return {h: data[:, k] for k, h in enumerate(header)}
