"""Fixed-width rows of floats kept in an anonymous temporary file, not in memory.

A service that must hand over a whole run's per-tick rows at its exit (the operator's true
stream, the engine's reconstruction of it: 50 rows a second each, for the run's
reconstruction error) would otherwise hold them in a list for as long as it runs: about
300 B a row as Python floats, 9 MB per 10 minutes at 50 Hz, for ever. A :class:`RowSpool`
holds at most ``buffer_rows`` rows in memory (one preallocated array) and appends the rest to
the file, so its memory stays flat however long the run; :meth:`to_list` reads them all back
once, at the exit.
"""

from __future__ import annotations

import tempfile

import numpy as np

BUFFER_ROWS = 512  # rows held in memory before they go to the file (512 x 8 floats = 32 kB)


class RowSpool:
    """Append-only rows of ``width`` floats; ``len()`` counts them, :attr:`last` is the newest."""

    def __init__(self, width: int, buffer_rows: int = BUFFER_ROWS):
        if int(width) < 1 or int(buffer_rows) < 1:
            raise ValueError(f"RowSpool needs width >= 1 and buffer_rows >= 1, got {width}, {buffer_rows}")
        self.width = int(width)
        self._buf = np.zeros((int(buffer_rows), self.width))  # written once here: its pages are resident from the start
        self._n = 0  # rows in the buffer
        self._file = None  # opened at the first spill
        self._filed = 0  # rows in the file
        self.last: tuple[float, ...] | None = None

    def __len__(self) -> int:
        return self._filed + self._n

    def append(self, row) -> None:
        r = np.asarray(row, dtype=float).ravel()
        if r.shape != (self.width,):
            raise ValueError(f"RowSpool row must hold {self.width} numbers, got {len(r)}")
        self._buf[self._n] = r
        self._n += 1
        self.last = tuple(r.tolist())
        if self._n == len(self._buf):
            self._spill()

    @property
    def in_memory_rows(self) -> int:
        """Rows held in memory now (at most ``buffer_rows``)."""
        return self._n

    def _spill(self) -> None:
        if self._file is None:
            try:
                self._file = tempfile.TemporaryFile(prefix="fathom-rows-")  # gone with the process, even after kill -9
            except OSError:  # no writable temp dir: keep the rows in memory (as before) rather than fail the service
                self._file = _MemoryFile()
        self._file.seek(0, 2)
        self._file.write(self._buf[: self._n].tobytes())
        self._filed += self._n
        self._n = 0

    def to_array(self) -> np.ndarray:
        """Every row so far, in order, as an ``(n, width)`` array."""
        parts = []
        if self._file is not None:
            self._file.flush()
            self._file.seek(0)
            parts.append(np.frombuffer(self._file.read(), dtype=float).reshape(-1, self.width))
        parts.append(self._buf[: self._n])
        return np.concatenate(parts) if len(parts) > 1 else parts[0].copy()

    def to_list(self) -> list[list[float]]:
        return self.to_array().tolist()

    def chunks(self):
        """Every row so far, in order, as arrays of at most ``buffer_rows`` rows (reads the file
        a buffer at a time: a whole run's rows are never all in memory at once)."""
        if self._file is not None:
            self._file.flush()
            size = len(self._buf) * self.width * 8
            self._file.seek(0)
            for _ in range(-(-self._filed // len(self._buf))):
                yield np.frombuffer(self._file.read(size), dtype=float).reshape(-1, self.width)
        if self._n:
            yield self._buf[: self._n].copy()

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None


def write_json(path, doc: dict, key: str, spool: RowSpool) -> None:
    """``doc`` with ``doc[key]`` = every row of ``spool`` as a JSON list of lists, written to
    ``path`` a buffer of rows at a time: the same text as ``json.dumps({**doc, key: rows})``
    without the whole list (~300 B a row as Python objects) in memory at the service's exit."""
    import json

    head = json.dumps({**doc, key: []})
    if not head.endswith("[]}"):
        raise ValueError(f"write_json: {key!r} must be the last key of the document")
    with open(path, "w") as f:
        f.write(head[:-2])
        first = True
        for chunk in spool.chunks():
            if len(chunk):
                f.write(("" if first else ", ") + json.dumps(chunk.tolist())[1:-1])
                first = False
        f.write("]}")


def save_run_file(run_dir, name: str, doc: dict, key: str, spool: RowSpool) -> bool:
    """:func:`write_json` into ``run_dir/name`` (made if missing) at a service's exit: False,
    with a warning naming the file, where it cannot be written (the service still stops cleanly)."""
    import logging
    from pathlib import Path

    try:
        Path(run_dir).mkdir(parents=True, exist_ok=True)
        write_json(Path(run_dir) / name, doc, key, spool)
        return True
    except OSError as exc:
        logging.getLogger("fathom.spool").warning("cannot write %s: %s", name, exc)
        return False


class _MemoryFile:
    """The file interface :class:`RowSpool` uses, in memory: the fallback without a temp dir."""

    def __init__(self):
        import io

        self._b = io.BytesIO()
        self.seek, self.write, self.read = self._b.seek, self._b.write, self._b.read

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self._b.close()
