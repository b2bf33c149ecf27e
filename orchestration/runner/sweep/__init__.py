"""``fathom sweep``: many ``fathom sim`` cases of one spec, on Ray, into one Parquet file.

- :mod:`.spec`: the spec file (pydantic) and how case ``i`` is built from it
- :mod:`.case`: one case in a worker, as a row (a crash is a row too)
- :mod:`.store`: per-case Parquet parts, resume, compaction into ``results.parquet``
- :mod:`.execute`: the Ray actors, progress and ETA
- :mod:`.report`: ``report.md`` with success maps and the failed cases
- :mod:`.query`: DuckDB over the rows; :mod:`.replay`: one case alone with a Rerun recording
- :mod:`.bench`: ``fathom bench sweep``
"""

MISSING_HELP = "fathom sweep needs ray, pyarrow and duckdb: pip install -e '.[sweep]'"


def require() -> None:
    """A clear error when the sweep's dependencies are not installed."""
    missing = []
    for module in ("ray", "pyarrow", "duckdb"):
        try:
            __import__(module)
        except ImportError:
            missing.append(module)
    if missing:
        raise ValueError(f"{MISSING_HELP} (missing: {', '.join(missing)})")
