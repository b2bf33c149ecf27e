"""After a run: the per-service files ``<run>/rerun/*.rrd`` merged into ``<run>/recording.rrd``.

All inputs carry the same application and recording id, so the result is one recording: the
viewer shows every service's entities on the shared ``run_time`` timeline. Uses the SDK's
chunk API (``RrdReader`` streams, ``LazyChunkStream.merge``), no viewer or CLI needed.
"""

from __future__ import annotations

from pathlib import Path

from .recording import APPLICATION_ID

MERGED_NAME = "recording.rrd"


class RecordingError(ValueError):
    """A recording that cannot be read or merged (the message says which file and why)."""


def part_files(run_dir: str | Path) -> list[Path]:
    return sorted((Path(run_dir) / "rerun").glob("*.rrd"))


def merge_run(run_dir: str | Path, out: str | Path | None = None) -> Path | None:
    """Merge the run's per-service recordings; returns the merged file (None: nothing recorded).

    A part that cannot be read (a process killed mid-write can leave a torn tail) is reported
    in the error, the others are not lost: they stay in ``rerun/``.
    """
    from rerun.chunk import LazyChunkStream, RrdReader

    parts = part_files(run_dir)
    if not parts:
        return None
    out = Path(out) if out is not None else Path(run_dir) / MERGED_NAME
    streams, recording_ids = [], set()
    for path in parts:
        try:
            reader = RrdReader(path)
            entries = reader.recordings()
        except Exception as exc:
            raise RecordingError(f"cannot read recording {path}: {exc}") from None
        if not entries:
            continue
        recording_ids.update(e.recording_id for e in entries)
        streams.append(reader.stream())
    if not streams:
        return None
    if len(recording_ids) != 1:
        raise RecordingError(f"the parts of {run_dir} belong to different recordings: {sorted(recording_ids)}")
    tmp = out.with_suffix(".rrd.tmp")
    try:
        LazyChunkStream.merge(*streams).write_rrd(tmp, application_id=APPLICATION_ID, recording_id=recording_ids.pop())
    except Exception as exc:
        tmp.unlink(missing_ok=True)
        raise RecordingError(f"merging {len(parts)} recordings of {run_dir} failed: {exc}") from None
    tmp.replace(out)
    try:  # the layout beside it (a convenience: a failure here leaves the recording as it is)
        from .blueprint import save_blueprint

        save_blueprint(out.with_suffix(".rbl"))
    except Exception:
        pass
    return out
