"""One Rerun recording stream per process, saving to ``<run_dir>/rerun/<service>.rrd``.

Every process of a run logs under the same application id ("fathom") and the same recording
id, so the per-service files merge into one recording after the run (:mod:`.merge`). Time is
one duration timeline, ``run_time``: seconds since the run started, read from this process's
wall clock (``time.time()``) against the run's start instant, so the files line up without
any clock exchange between processes. Cores never see any of this: only shells log.

A Rerun file sink keeps each chunk's metadata in memory until the file is closed (its footer),
so a service's recording is cut into parts of ``part_s`` (default 30 s, the settings'
``telemetry_part_s``, env ``FATHOM_TELEMETRY_PART_S``, 0: one part): measured on the arm shell, RSS grew 1.36 MB/min
with one part and 0.48 MB/min with 20 s parts. Each closed part's stream must also be freed
at the cut (:func:`_release_closed_streams`): Rerun keeps every stream a process made until
swept, and without the sweep the parts leaked a stream each (two threads and their buffers).

``rr.log`` costs ~0.1-0.2 ms per call here, too much for a 1 kHz loop. Scalars and poses are
therefore appended to small per-entity buffers (a few µs) and sent as columns
(``send_columns``) by a flusher thread every ``flush_s``; only rare things (text, model
ellipsoids, predictions) are logged row by row.
"""

from __future__ import annotations

import math
import os
import threading
import time
from pathlib import Path

import numpy as np

APPLICATION_ID = "fathom"
TIMELINE = "run_time"
PART_S = 30.0  # seconds per part file (ServiceSettings.telemetry_part_s)
START_FILE = "run_start"  # in <run_dir>/rerun/: the run's start instant when no setting gives it


class NullTelemetry:
    """Telemetry switched off: every call returns at once and nothing is written."""

    enabled = False
    path: Path | None = None

    def now(self) -> float:
        return 0.0

    def due(self, key: str, hz: float) -> bool:
        return False

    def once(self, key: str) -> bool:
        return False

    def scalar(self, entity: str, value: float, t: float | None = None) -> None:
        pass

    def scalars(self, prefix: str, names, values, t: float | None = None) -> None:
        pass

    def pose(self, entity: str, pose, t: float | None = None, axis_length: float = 0.1, label: str | None = None,
             axes: bool = True) -> None:
        pass

    def log(self, entity: str, *archetypes, t: float | None = None, static: bool = False) -> None:
        pass

    def text(self, entity: str, text: str, level: str = "INFO", t: float | None = None) -> None:
        pass

    def flush(self) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class _Series:
    """Buffered samples of one entity: times plus one value row per sample."""

    __slots__ = ("kind", "t", "rows")

    def __init__(self, kind: str):
        self.kind = kind  # "scalar" or "pose"
        self.t: list[float] = []
        self.rows: list = []


class Telemetry(NullTelemetry):
    """The live recording of one service. Open with :meth:`open`, close with :meth:`close`."""

    enabled = True

    def __init__(self, service: str, path: Path, recording_id: str, start_time: float,
                 flush_s: float = 2.0, wall=time.time, part_s: float | None = None):
        import rerun as rr

        self._rr = rr
        self.service = service
        self.path = Path(path)
        self.recording_id = recording_id
        self.start_time = float(start_time)
        self._wall = wall
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.rec = self._open_part(self.path)
        # A file sink keeps every chunk's metadata in memory until its footer is written at the
        # close: a long run's part is closed every ``part_s`` and the next one opened
        # (``<service>-<n>.rrd``; the merge takes every part), so that memory stays bounded.
        self.part_s = PART_S if part_s is None else float(part_s)
        self._part_started = time.monotonic()
        self.parts = [self.path]
        self._lock = threading.Lock()
        self._series: dict[str, _Series] = {}
        self._axes_sent: set[str] = set()
        self._next_due: dict[str, float] = {}
        self.samples = 0  # buffered samples so far (for the overhead benchmark)
        self._closed = False
        self._stop = threading.Event()
        self._flusher = threading.Thread(target=self._flush_loop, args=(flush_s,), name=f"telemetry-{service}", daemon=True)
        self._flusher.start()

    # ------------------------------------------------------------------ opening
    @classmethod
    def open(cls, service: str, run_dir: str | Path | None, recording_id: str | None = None,
             enabled: bool = True, start_time: float | None = None, flush_s: float = 2.0,
             part_s: float | None = None) -> NullTelemetry:
        """The service's recording, or a :class:`NullTelemetry` when there is nothing to record into.

        Off when ``enabled`` is false, there is no run folder, or no recording id: a plain
        service start, a test or ``fathom sim`` records nothing and pays nothing. A service
        opens it from its settings (:meth:`for_service`).
        """
        if not service or "/" in service:
            raise ValueError(f"telemetry service name must be a plain non-empty name, got {service!r}")
        if not enabled or run_dir is None or not recording_id:
            return NullTelemetry()
        folder = Path(run_dir) / "rerun"
        folder.mkdir(parents=True, exist_ok=True)
        if start_time is None:
            start_time = run_start(folder)
        # a restarted service keeps what its earlier process recorded
        return cls(service, _free_part_path(folder, service), recording_id, start_time, flush_s=flush_s, part_s=part_s)

    @classmethod
    def for_service(cls, service: str, settings) -> NullTelemetry:
        """The recording a service's settings (:class:`fathom.config.ServiceSettings`) ask for:
        ``run_dir``, ``recording_id``, ``telemetry``, ``telemetry_part_s``, ``run_start`` (env
        ``FATHOM_RECORDING_ID``, ``FATHOM_TELEMETRY``, ... as for every common setting)."""
        return cls.open(service, settings.run_dir, settings.recording_id, enabled=settings.telemetry,
                        start_time=settings.run_start, part_s=settings.telemetry_part_s)

    # ------------------------------------------------------------------ primitives
    def now(self) -> float:
        """Seconds since the run started (this process's wall clock)."""
        return self._wall() - self.start_time

    def due(self, key: str, hz: float) -> bool:
        """Rate limiter for hot loops: true at most ``hz`` times a second per ``key``."""
        t = time.monotonic()
        if t < self._next_due.get(key, 0.0):
            return False
        self._next_due[key] = t + 1.0 / hz
        return True

    def once(self, key: str) -> bool:
        """True the first time it is asked for ``key`` (static things: styles, geometry)."""
        done = self.__dict__.setdefault("_once", set())
        if key in done:
            return False
        done.add(key)
        return True

    def _append(self, entity: str, kind: str, t: float | None, row) -> None:
        t = self.now() if t is None else t
        with self._lock:
            s = self._series.get(entity)
            if s is None:
                s = self._series[entity] = _Series(kind)
            elif s.kind != kind:
                raise ValueError(f"telemetry entity {entity!r} holds {s.kind} samples, not {kind}")
            s.t.append(t)
            s.rows.append(row)
            self.samples += 1

    def scalar(self, entity: str, value: float, t: float | None = None) -> None:
        """One number on a plot line (buffered)."""
        self._append(entity, "scalar", t, float(value))

    def scalars(self, prefix: str, names, values, t: float | None = None) -> None:
        """``prefix/<name>`` = value for each pair, all at one time."""
        t = self.now() if t is None else t
        for name, value in zip(names, values):
            self._append(f"{prefix}/{name}", "scalar", t, float(value))

    def pose(self, entity: str, pose, t: float | None = None, axis_length: float = 0.1, label: str | None = None,
             axes: bool = True) -> None:
        """A pose [x, y, z, qw, qx, qy, qz] as the entity's transform (buffered). With ``axes``
        its axes are drawn, with a label at the origin (``label``, default the entity's last
        part), so tool, target and frames can be told apart."""
        try:  # plain floats: a numpy round trip per sample costs more than the rest of this call
            p = tuple(map(float, pose))
        except (TypeError, ValueError):
            p = ()
        if len(p) != 7 or not all(map(math.isfinite, p)):
            raise ValueError(f"telemetry pose for {entity!r} must be 7 finite numbers [x y z qw qx qy qz], got {pose!r}")
        if axes and entity not in self._axes_sent:
            self._axes_sent.add(entity)
            name = label or entity.rsplit("/", 1)[-1]
            self.log(entity, self._rr.TransformAxes3D(axis_length),
                     self._rr.Points3D([[0.0, 0.0, 0.0]], radii=0.004 + 0.05 * axis_length, labels=[name], show_labels=True),
                     static=True)
        self._append(entity, "pose", t, p)

    def log(self, entity: str, *archetypes, t: float | None = None, static: bool = False) -> None:
        """Row-wise log of rare things (text, ellipsoids, strips); ``t`` defaults to now."""
        if self._closed:
            return
        rec = self.rec  # one part for both calls (the flusher may open the next one meanwhile)
        if not static:
            rec.set_time(TIMELINE, duration=self.now() if t is None else t)  # per thread in Rerun
        rec.log(entity, *archetypes, static=static)

    def text(self, entity: str, text: str, level: str = "INFO", t: float | None = None) -> None:
        self.log(entity, self._rr.TextLog(text, level=level), t=t)

    # ------------------------------------------------------------------ flushing
    def flush(self, yield_gil: bool = False) -> None:
        """Send everything buffered as columns (one ``send_columns`` per entity).

        ``yield_gil`` (the flusher thread): hand the interpreter back between entities, so a
        real-time loop in this process waits for one entity's conversion at most, not all.
        """
        rr = self._rr
        with self._lock:
            taken, self._series = self._series, {}
        for entity, s in taken.items():
            if not s.t or self._closed:
                continue
            if yield_gil:
                time.sleep(0)
            index = [rr.TimeColumn(TIMELINE, duration=np.asarray(s.t))]
            if s.kind == "scalar":
                columns = rr.Scalars.columns(scalars=np.asarray(s.rows))
            else:
                poses = np.asarray(s.rows)
                columns = rr.Transform3D.columns(translation=poses[:, :3], quaternion=poses[:, [4, 5, 6, 3]])  # xyzw
            self.rec.send_columns(entity, indexes=index, columns=columns)

    def _open_part(self, path: Path):
        rec = self._rr.RecordingStream(APPLICATION_ID, recording_id=self.recording_id)
        rec.save(str(path))
        rec.send_recording_name(path.parent.parent.name)  # the run folder's name, shown by the viewer
        return rec

    def next_part(self) -> Path:
        """Close this part (its footer written, its chunks' metadata freed) and go on in a new
        one; returns the new part's path. Static data stays in the earlier part: after the
        merge it applies to the whole recording."""
        path = _free_part_path(self.path.parent, self.service)
        old, self.rec = self.rec, self._open_part(path)
        old.flush()
        old.disconnect()
        del old  # our last reference: the closed part's stream is now an orphan ...
        _release_closed_streams()  # ... which Rerun frees only when asked
        self.parts.append(path)
        self._part_started = time.monotonic()
        return path

    def _flush_loop(self, period: float) -> None:
        while not self._stop.wait(period):
            try:
                self.flush(yield_gil=True)
                if self.part_s and time.monotonic() - self._part_started >= self.part_s:
                    self.next_part()
            except Exception:  # telemetry must never take a service down
                pass

    def close(self) -> None:
        """Flush, then close the file (its footer written): safe to read back afterwards."""
        if self._closed:
            return
        self._stop.set()
        self._flusher.join(timeout=5.0)
        self.flush()
        self._closed = True
        self.rec.flush()
        self.rec.disconnect()


def _release_closed_streams() -> None:
    """Free every Rerun recording stream that nothing references any more.

    Rerun's Python bindings keep each ``RecordingStream`` ever created in a process-wide list;
    dropping the Python object and disconnecting it closes its file but frees neither its
    native batcher and sink threads nor their buffers and allocator arenas: only
    ``rr.init`` sweeps that list (``flush_and_cleanup_orphaned_recordings``), and the services
    never call it. Measured (rerun 0.41): every part cut left 2 threads behind (a service's
    thread count 9 -> 31 after 11 cuts) and 5 s parts grew RSS 3.9 MB/min against 1.7 MB/min
    with one part. The sweep also flushes the live streams (they are thread-safe), so it is
    called from the flusher thread, once per cut, never from a hot loop.
    """
    try:
        import rerun_bindings
    except ImportError:  # pragma: no cover - rerun without its bindings module
        return
    cleanup = getattr(rerun_bindings, "flush_and_cleanup_orphaned_recordings", None)
    if cleanup is not None:
        cleanup()


def _free_part_path(folder: Path, service: str) -> Path:
    """``<service>.rrd``, else the first free ``<service>-<n>.rrd``."""
    path, n = folder / f"{service}.rrd", 1
    while path.exists():
        n += 1
        path = folder / f"{service}-{n}.rrd"
    return path


def run_start(folder: Path) -> float:
    """The run's start instant (epoch s) when no setting gives it: the first process of the run
    to ask writes it into ``folder/run_start`` and the others read it back."""
    path = Path(folder) / START_FILE
    now = time.time()
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    except FileExistsError:
        try:
            return float(path.read_text().strip())
        except ValueError:
            return now  # a half-written file from a racing peer: fall back to our own start
    with os.fdopen(fd, "w") as f:
        f.write(repr(now))
    return now
