"""The Parquet store: a case is one part, whole or absent; resume skips stored cases; compaction
keeps each case once, in order; a run folder refuses another spec."""

import pyarrow.parquet as pq
import pytest

from fathom.orchestration.runner.sweep.spec import SweepSpec
from fathom.orchestration.runner.sweep.store import Store, read_results


def spec(cases=5, seed=0):
    return SweepSpec(name="s", base="mixed-geo", cases=cases, seed=seed, parameters={"operator_speed": {"uniform": [0.9, 1.1]}})


def row(i):
    return {"case": i, "status": "ok", "success": i % 2 == 0, "reason": "r", "time_to_complete_s": 1.0 + i, "p_operator_speed": 1.0}


def test_parts_resume_and_compaction(tmp_path):
    s = spec()
    st = Store(tmp_path / "run", s)
    for i in (3, 0, 1):
        st.write(row(i))
    (st.parts / ".case-0000004.parquet.99.tmp").write_bytes(b"half a file")  # a write cut short
    again = Store(tmp_path / "run", s)
    assert again.done() == {0, 1, 3}
    again.write(row(1))  # a case written twice is one file: it cannot count twice
    assert read_results(tmp_path / "run").num_rows == 3
    again.compact()
    t = pq.read_table(tmp_path / "run" / "results.parquet")
    assert t.column("case").to_pylist() == [0, 1, 3]
    assert not list(again.parts.iterdir())
    # a resumed run adds to the compacted file
    third = Store(tmp_path / "run", s)
    assert third.done() == {0, 1, 3}
    third.write(row(2))
    third.write(row(4))
    assert third.done() == {0, 1, 2, 3, 4}
    third.compact()
    t = pq.read_table(tmp_path / "run" / "results.parquet")
    assert t.column("case").to_pylist() == [0, 1, 2, 3, 4]
    assert t.column("time_to_complete_s").to_pylist() == [1.0, 2.0, 3.0, 4.0, 5.0]
    assert b"fingerprint" in t.schema.metadata


def test_a_run_folder_refuses_another_spec(tmp_path):
    Store(tmp_path / "run", spec(seed=0)).write(row(0))
    with pytest.raises(ValueError, match="another spec"):
        Store(tmp_path / "run", spec(seed=1))
