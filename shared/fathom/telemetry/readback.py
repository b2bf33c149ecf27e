"""Reading a recording back (``rr.chunk.RrdReader``): entity summaries and value columns.

Used by ``fathom view --summary`` on headless machines and by the tests.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .merge import RecordingError
from .recording import TIMELINE


@dataclass
class EntitySummary:
    path: str
    rows: int = 0
    components: set[str] = field(default_factory=set)
    t_min: float | None = None
    t_max: float | None = None


def _chunks(path: str | Path):
    from rerun.chunk import RrdReader

    path = Path(path)
    if not path.is_file():
        raise RecordingError(f"no recording at {path}")
    try:
        return list(RrdReader(path).stream())
    except Exception as exc:
        raise RecordingError(f"cannot read recording {path}: {exc}") from None


def _times(batch) -> np.ndarray | None:
    import pyarrow as pa

    if TIMELINE not in batch.schema.names:
        return None
    return np.asarray(batch.column(TIMELINE).cast(pa.int64()).to_numpy(zero_copy_only=False), dtype=float) * 1e-9


def summarize(path: str | Path) -> dict[str, EntitySummary]:
    """Entity path (without the leading '/') -> rows, components, run_time span.
    Rerun's own bookkeeping entities (``__properties``...) are left out."""
    out: dict[str, EntitySummary] = {}
    for chunk in _chunks(path):
        name = chunk.entity_path.lstrip("/")
        if name.startswith("__"):
            continue
        s = out.setdefault(name, EntitySummary(name))
        batch = chunk.to_record_batch()
        s.components.update(n for n in batch.schema.names if ":" in n)
        if chunk.is_static:
            continue
        s.rows += chunk.num_rows
        t = _times(batch)
        if t is not None and len(t):
            s.t_min = float(t.min()) if s.t_min is None else min(s.t_min, float(t.min()))
            s.t_max = float(t.max()) if s.t_max is None else max(s.t_max, float(t.max()))
    return dict(sorted(out.items()))


def column(path: str | Path, entity: str, component: str) -> tuple[np.ndarray, list]:
    """(run_time s, values) of one component of one entity, sorted by time; each value is
    the row's list of instances (e.g. ``[0.25]`` for a scalar, ``[[x, y, z]]`` for a translation)."""
    want = "/" + entity.lstrip("/")
    ts, vals = [], []
    for chunk in _chunks(path):
        if chunk.entity_path != want or chunk.is_static:
            continue
        batch = chunk.to_record_batch()
        if component not in batch.schema.names:
            continue
        t = _times(batch)
        ts.extend(t if t is not None else [np.nan] * batch.num_rows)
        vals.extend(batch.column(component).to_pylist())
    order = np.argsort(np.asarray(ts), kind="stable")
    return np.asarray(ts)[order], [vals[i] for i in order]


def scalars(path: str | Path, entity: str) -> tuple[np.ndarray, np.ndarray]:
    """(run_time s, value) of a scalar entity."""
    t, v = column(path, entity, "Scalars:scalars")
    return t, np.asarray([row[0] if row else np.nan for row in v], dtype=float)


def translations(path: str | Path, entity: str) -> tuple[np.ndarray, np.ndarray]:
    """(run_time s, (N, 3) positions) of a pose entity."""
    t, v = column(path, entity, "Transform3D:translation")
    return t, np.asarray([row[0] if row else [np.nan] * 3 for row in v], dtype=float).reshape(-1, 3)


def texts(path: str | Path, entity: str) -> tuple[np.ndarray, list[str]]:
    t, v = column(path, entity, "TextLog:text")
    return t, [row[0] if row else "" for row in v]
