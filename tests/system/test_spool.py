"""RowSpool: the operator's true stream and the engine's reconstruction (50 rows a second for
a whole run) are kept on disk, a bounded buffer in memory, and come back whole."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from fathom.spool import BUFFER_ROWS, RowSpool


def test_rows_come_back_whole_and_in_order():
    sp = RowSpool(8, buffer_rows=64)
    rows = np.arange(1000 * 8, dtype=float).reshape(1000, 8) / 7.0
    for r in rows:
        sp.append(r)
    assert len(sp) == 1000 and sp.in_memory_rows == 1000 % 64
    assert sp.last == tuple(rows[-1])
    np.testing.assert_array_equal(sp.to_array(), rows)  # bit for bit: float64 in, float64 out
    assert sp.to_list()[:2] == rows[:2].tolist()
    sp.append(rows[0])  # appending after a read-back goes on at the end
    assert len(sp) == 1001 and sp.to_list()[-1] == rows[0].tolist()
    sp.close()


def test_memory_stays_flat_however_many_rows():
    """10 minutes of the 50 Hz stream (30 000 rows): a list of [stamp, *pose] held ~9 MB;
    the spool's traced memory does not grow past its first buffer."""
    sp = RowSpool(8)
    row = [1.0, 0.5, 0.1, -0.2, 1.0, 0.0, 0.0, 0.0]
    for _ in range(BUFFER_ROWS):  # the buffer and the file are in place
        sp.append(row)
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        for k in range(30_000):
            row[0] = float(k)
            sp.append(row)
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert grown < 16 * 1024, f"30 000 rows grew the spool's memory by {grown} B"
    assert len(sp) == 30_000 + BUFFER_ROWS and sp.in_memory_rows < BUFFER_ROWS
    assert sp.to_array()[-1, 0] == 29_999.0
    sp.close()


def test_empty_and_bad_rows():
    sp = RowSpool(8)
    assert len(sp) == 0 and sp.last is None and sp.to_list() == []
    with pytest.raises(ValueError, match="8 numbers"):
        sp.append([1.0, 2.0])
    with pytest.raises(ValueError, match="width >= 1"):
        RowSpool(0)


def test_write_json_is_the_same_text_as_one_dumps(tmp_path):
    """The operator's and engine's stream files: written a buffer at a time, read as before."""
    import json

    from fathom.spool import write_json

    doc = {"codec": "predictive", "samples": 3}
    for n in (0, 5, 64, 130):
        sp = RowSpool(8, buffer_rows=64)
        rows = (np.arange(n * 8, dtype=float).reshape(n, 8) / 3.0).tolist()
        for r in rows:
            sp.append(r)
        write_json(tmp_path / "s.json", doc, "stream", sp)
        text = (tmp_path / "s.json").read_text()
        assert text == json.dumps({**doc, "stream": rows})
        assert json.loads(text)["stream"] == rows
    with pytest.raises(ValueError, match="last key"):
        write_json(tmp_path / "t.json", {"stream": 1, "z": 2}, "stream", RowSpool(8))


def test_without_a_temp_dir_the_rows_stay_in_memory(monkeypatch):
    import tempfile

    def refuse(*a, **k):
        raise OSError("read-only file system")

    monkeypatch.setattr(tempfile, "TemporaryFile", refuse)
    sp = RowSpool(2, buffer_rows=4)
    for k in range(10):
        sp.append([k, -k])
    assert sp.to_list() == [[float(k), float(-k)] for k in range(10)]
    assert [len(c) for c in sp.chunks()] == [4, 4, 2]


def test_save_run_file_writes_the_document_or_says_which_file_it_could_not(tmp_path, caplog):
    import json
    import logging

    from fathom.spool import RowSpool, save_run_file

    spool = RowSpool(2, buffer_rows=4)
    for i in range(10):
        spool.append([i, 2 * i])
    assert save_run_file(tmp_path / "run", "s.json", {"n": 10}, "rows", spool)
    doc = json.loads((tmp_path / "run" / "s.json").read_text())
    assert doc["n"] == 10 and doc["rows"][-1] == [9.0, 18.0] and len(doc["rows"]) == 10
    blocker = tmp_path / "file"
    blocker.write_text("x")  # a run folder that is a file: nothing can go under it
    with caplog.at_level(logging.WARNING, logger="fathom.spool"):
        assert save_run_file(blocker, "s.json", {}, "rows", spool) is False
    assert "cannot write s.json" in caplog.text
    spool.close()
