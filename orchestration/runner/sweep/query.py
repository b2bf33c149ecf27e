"""SQL over a sweep's rows with DuckDB: the table is ``cases`` (``results.parquet``, plus the
parts of a sweep still running or interrupted)."""

from __future__ import annotations

from pathlib import Path

from fathom.orchestration.runner.sweep.store import PARTS, RESULTS


def connect(run_dir: str | Path):
    import duckdb

    run_dir = Path(run_dir)
    files = ([run_dir / RESULTS] if (run_dir / RESULTS).exists() else []) + sorted((run_dir / PARTS).glob("case-*.parquet"))
    if not files:
        raise FileNotFoundError(f"no sweep results in {run_dir} ({RESULTS} or {PARTS}/)")
    con = duckdb.connect()
    listing = ", ".join("'" + str(f).replace("'", "''") + "'" for f in files)
    con.execute(f"CREATE VIEW cases AS SELECT * FROM read_parquet([{listing}], union_by_name = true)")
    return con


def query(run_dir: str | Path, sql: str):
    """(column names, rows) of ``sql`` over the run's ``cases``; a bad query is a ValueError."""
    import duckdb

    con = connect(run_dir)
    try:
        rel = con.execute(sql)
    except duckdb.Error as exc:
        raise ValueError(f"query failed: {exc}") from None
    cols = [d[0] for d in rel.description] if rel.description else []
    return cols, rel.fetchall()


def format_table(cols: list[str], rows: list[tuple], max_width: int = 40) -> str:
    def cell(v):
        s = "NULL" if v is None else f"{v:.4g}" if isinstance(v, float) else str(v)
        s = s.replace("\n", " ")
        return s if len(s) <= max_width else s[: max_width - 3] + "..."

    body = [[cell(v) for v in r] for r in rows]
    widths = [max([len(c)] + [len(r[k]) for r in body]) for k, c in enumerate(cols)]
    out = ["  ".join(c.ljust(w) for c, w in zip(cols, widths)), "  ".join("-" * w for w in widths)]
    out += ["  ".join(v.ljust(w) for v, w in zip(r, widths)) for r in body]
    out.append(f"({len(rows)} row{'s' if len(rows) != 1 else ''})")
    return "\n".join(out)
