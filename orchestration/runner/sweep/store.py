"""A sweep's results on disk: one Parquet part per case while it runs, one file at the end.

``RUN/parts/case-<i>.parquet`` is written by the driver as each case comes back (to a temporary
name, then renamed: a part is either whole or absent), so an interrupted sweep keeps every case
it finished, and a resumed one skips exactly those (a case is one file name: it can neither run
twice nor count twice). ``RUN/results.parquet`` is the parts compacted in case order; the parts
are then removed. ``RUN/sweep.json`` holds the spec's fingerprint: a run resumes only with the
spec that started it.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from fathom.orchestration.runner.sweep.spec import Grid, SweepSpec

RESULTS = "results.parquet"
PARTS = "parts"
META = "sweep.json"
# Columns that say how a case ran, not what it gave: they differ between a one-worker and a
# cluster run of the same spec.
MACHINERY = ("wall_s", "node_id", "worker_pid")

RESULT_FIELDS = [
    ("status", pa.string()),  # "ok" | "error"
    ("success", pa.bool_()),
    ("reason", pa.string()),
    ("time_to_complete_s", pa.float64()),
    ("grasp_time_s", pa.float64()),
    ("grasp_pos_error_m", pa.float64()),
    ("grasp_rot_error_deg", pa.float64()),
    ("valve_angle_deg", pa.float64()),
    ("autonomous", pa.bool_()),
    ("sim_s", pa.float64()),
    ("uplink_kbit_s", pa.float64()),
    ("downlink_kbit_s", pa.float64()),
    ("modes", pa.string()),  # JSON: [[t, mode, reason], ...]
    ("error", pa.string()),  # the traceback of a case that crashed
    ("wall_s", pa.float64()),
    ("node_id", pa.string()),
    ("worker_pid", pa.int64()),
]


def _param_type(spec: SweepSpec, name: str) -> pa.DataType:
    d = spec.parameters[name]
    values = d.grid if isinstance(d, Grid) else getattr(d, "choice", None)
    if values is None:
        return pa.int64() if hasattr(d, "integers") else pa.float64()
    if all(isinstance(v, bool) for v in values):
        return pa.bool_()
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return pa.int64()
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return pa.float64()
    return pa.string()


def schema(spec: SweepSpec) -> pa.Schema:
    fields = [("case", pa.int64()), ("case_seed", pa.int64()), ("run_seed", pa.int64())]
    fields += [(f"p_{name.replace('.', '_')}", _param_type(spec, name)) for name in spec.parameters]
    fields += [("robot_valve", pa.list_(pa.float64()))] + RESULT_FIELDS
    return pa.schema(fields, metadata={"spec": spec.model_dump_json(), "fingerprint": spec.fingerprint()})


def param_column(name: str) -> str:
    return f"p_{name.replace('.', '_')}"


class Store:
    """The run folder of one sweep (created, or reopened to resume)."""

    def __init__(self, run_dir: str | Path, spec: SweepSpec):
        self.dir = Path(run_dir)
        self.spec = spec
        self.schema = schema(spec)
        self.parts = self.dir / PARTS
        meta = self.dir / META
        fp = spec.fingerprint()
        if meta.exists():
            old = json.loads(meta.read_text())
            if old.get("fingerprint") != fp:
                raise ValueError(f"{self.dir} holds a sweep of another spec (or base scenario) than {spec.path or spec.name}: "
                                 "resume it with the spec that started it, or give a new --out")
        else:
            self.dir.mkdir(parents=True, exist_ok=True)
            meta.write_text(json.dumps({"name": spec.name, "fingerprint": fp, "cases": spec.cases, "spec": spec.model_dump(),
                                        "spec_path": spec.path}, indent=2))
            if spec.path and Path(spec.path).exists():
                (self.dir / "spec.yaml").write_text(Path(spec.path).read_text())
        self.parts.mkdir(exist_ok=True)

    def done(self) -> set[int]:
        """Cases already stored: in the compacted file, or as whole parts (temporaries ignored)."""
        out: set[int] = set()
        results = self.dir / RESULTS
        if results.exists():
            out.update(pq.read_table(results, columns=["case"]).column("case").to_pylist())
        for p in self.parts.glob("case-*.parquet"):
            out.add(int(p.stem.split("-")[1]))
        return out

    def write(self, row: dict) -> Path:
        table = pa.Table.from_pylist([row], schema=self.schema)
        final = self.parts / f"case-{int(row['case']):07d}.parquet"
        tmp = final.with_name(f".{final.name}.{os.getpid()}.tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, final)
        return final

    def compact(self) -> Path:
        """All cases in one Parquet file, in case order; parts folded in and removed."""
        tables = []
        results = self.dir / RESULTS
        if results.exists():
            tables.append(pq.read_table(results))
        part_files = sorted(self.parts.glob("case-*.parquet"))
        tables += [pq.read_table(p) for p in part_files]
        table = pa.concat_tables(tables).cast(self.schema) if tables else self.schema.empty_table()
        order = pa.compute.sort_indices(table, sort_keys=[("case", "ascending")])
        table = table.take(order)
        cases = table.column("case").to_pylist()
        if len(cases) != len(set(cases)):
            raise RuntimeError(f"{self.dir}: a case is stored twice")  # cannot happen: one file name per case
        tmp = results.with_name(f".{RESULTS}.tmp")
        pq.write_table(table.replace_schema_metadata(self.schema.metadata), tmp)
        os.replace(tmp, results)
        for p in part_files:
            p.unlink()
        for p in self.parts.glob(".*.tmp"):
            p.unlink()
        return results


def read_results(run_dir: str | Path) -> pa.Table:
    """A run's rows: the compacted file plus any parts not yet folded in (a sweep in progress)."""
    run_dir = Path(run_dir)
    files = ([run_dir / RESULTS] if (run_dir / RESULTS).exists() else []) + sorted((run_dir / PARTS).glob("case-*.parquet"))
    if not files:
        raise FileNotFoundError(f"no sweep results in {run_dir} ({RESULTS} or {PARTS}/)")
    return pa.concat_tables([pq.read_table(f) for f in files], promote_options="default")


def run_spec(run_dir: str | Path) -> SweepSpec:
    meta = json.loads((Path(run_dir) / META).read_text())
    spec = SweepSpec.model_validate(meta["spec"])
    spec.path = meta.get("spec_path")
    return spec
