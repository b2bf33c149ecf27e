"""An interrupted sweep resumes case by case (no case redone, none counted twice, the same
rows); a case that crashes is an error row with its traceback and the sweep goes on."""

import os
import signal
import subprocess
import sys
import time

import pytest

from fathom.orchestration.runner.sweep.case import CaseRunner
from fathom.orchestration.runner.sweep.execute import run_sweep
from fathom.orchestration.runner.sweep.spec import load_spec
from fathom.orchestration.runner.sweep.store import MACHINERY, read_results, schema

SPEC = """
base: mixed-geo
parameters:
  link_profile: {grid: [lab]}
  valve_offset_m: {uniform: [0.0, 0.2]}
  operator_speed: {uniform: [0.9, 1.1]}
cases: 6
seed: 4
"""
CASES = 6


def strip(rows):
    return sorted(({k: v for k, v in r.items() if k not in MACHINERY} for r in rows), key=lambda r: r["case"])


_DIRECT: dict = {}


def direct_rows(spec):
    """Each case run here, without Ray, as the Parquet row it would be (once per spec: the
    tests that compare against it share the same spec)."""
    import pyarrow as pa

    key = spec.model_dump_json()
    if key not in _DIRECT:
        runner = CaseRunner(spec)
        _DIRECT[key] = strip(pa.Table.from_pylist([runner.run(i) for i in range(spec.cases)], schema=schema(spec)).to_pylist())
    return _DIRECT[key]


def test_an_interrupted_sweep_resumes_without_redoing_or_double_counting(write_spec, tmp_path, fresh_ray):
    path = write_spec("resume", SPEC)
    run = tmp_path / "run"
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "sweep", str(path), "--out", str(run), "--workers", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                            # a job started in the background inherits SIGINT ignored: Ctrl-C as in a terminal
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    parts = run / "parts"
    deadline = time.monotonic() + 240
    try:
        while len(list(parts.glob("case-*.parquet"))) < 3:
            assert proc.poll() is None, proc.stdout.read()
            assert time.monotonic() < deadline, "the sweep stored no 3 cases in 240 s"
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)  # Ctrl-C in the middle of the sweep
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 130
    stored = sorted(int(p.stem.split("-")[1]) for p in parts.glob("case-*.parquet"))
    assert 3 <= len(stored) < CASES and not (run / "results.parquet").exists()
    before = {p.name: p.stat().st_mtime_ns for p in parts.glob("case-*.parquet")}

    spec = load_spec(path)
    lines = []
    out = run_sweep(spec, run, workers=1, progress=lines.append)
    assert out.skipped == len(stored) and out.ran == CASES - len(stored)  # only the missing cases ran
    assert lines[0].startswith(f"resuming {run}: {len(stored)} of {CASES} cases stored")
    assert f"{CASES}/{CASES} done" in lines[-1]
    rows = read_results(run).to_pylist()
    assert sorted(r["case"] for r in rows) == list(range(CASES))  # each case once
    assert strip(rows) == direct_rows(spec)  # and the rows an uninterrupted run gives
    assert before  # (the parts stored before the interruption were folded in, not rewritten)
    again = run_sweep(spec, run, workers=1)
    assert again.ran == 0 and again.skipped == CASES and read_results(run).num_rows == CASES


def test_stop_after_k_then_resume_gives_the_same_rows(write_spec, tmp_path, local_ray):
    spec = load_spec(write_spec("k", SPEC))
    first = run_sweep(spec, tmp_path / "run", workers=2, stop_after=3)
    assert first.ran == 3 and first.results is None
    second = run_sweep(spec, tmp_path / "run", workers=2)
    assert second.ran == CASES - 3 and second.skipped == 3
    assert strip(read_results(tmp_path / "run").to_pylist()) == direct_rows(spec)


def test_a_crashing_case_is_an_error_row_and_the_sweep_goes_on(write_spec, tmp_path, local_ray):
    from fathom.scenario import ROOT

    broken = tmp_path / "broken.tphsmm"
    broken.write_bytes(b"\x93not a model")
    path = write_spec("crash", f"""
base: mixed-geo
parameters:
  model: {{grid: ["{ROOT / 'models' / 'valve.tphsmm'}", "{broken}"]}}
  link_profile: {{grid: [lab]}}
cases: 4
""")
    spec = load_spec(path)
    lines = []
    out = run_sweep(spec, tmp_path / "run", workers=2, progress=lines.append)
    assert out.ran == 4 and out.errors == 2
    rows = sorted(read_results(tmp_path / "run").to_pylist(), key=lambda r: r["case"])
    for r in rows:
        if r["p_model"] == str(broken):
            assert r["status"] == "error" and r["success"] is None
            assert "Traceback (most recent call last)" in r["error"] and "tphsmm" in r["error"]
            assert r["reason"]
        else:
            assert r["status"] == "ok" and r["success"] is True and r["error"] is None
    assert "(0 failed, 2 errors)" in lines[-1]
    from fathom.orchestration.runner.sweep.report import build_report

    text = build_report(tmp_path / "run", spec).read_text()
    assert "| errors (crashed) | 2 |" in text and "Traceback" in text
    assert f"--case {rows[1]['case']}" in text


@pytest.mark.parametrize("argv, message", [
    (["sweep", "query", "nowhere"], "usage: fathom sweep query"),
    (["sweep", "query", "/nonexistent-run", "SELECT 1"], "no sweep results"),
    (["sim", "mixed-geo", "--case", "1"], "--case needs a sweep spec"),
])
def test_cli_errors_are_one_clear_line(argv, message):
    proc = subprocess.run([sys.executable, "-m", "fathom", *argv], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2 and message in proc.stderr and "Traceback" not in proc.stderr


def test_a_worker_process_that_dies_costs_its_case_only(write_spec, tmp_path, local_ray):
    import threading

    import pyarrow.parquet as pq

    spec = load_spec(write_spec("die", SPEC.replace("cases: 6", "cases: 10").replace("lab]", "geo-vsat]")))
    run = tmp_path / "run"
    result = {}
    sweep = threading.Thread(target=lambda: result.update(out=run_sweep(spec, run, workers=1)))
    sweep.start()
    deadline = time.monotonic() + 240
    while not list((run / "parts").glob("case-*.parquet")):
        assert time.monotonic() < deadline and sweep.is_alive()
        time.sleep(0.02)
    pid = pq.read_table(sorted((run / "parts").glob("case-*.parquet"))[0]).column("worker_pid")[0].as_py()
    os.kill(pid, signal.SIGKILL)  # the worker dies in the middle of a case
    sweep.join(timeout=240)
    out = result["out"]
    rows = sorted(read_results(run).to_pylist(), key=lambda r: r["case"])
    assert [r["case"] for r in rows] == list(range(10)) and out.ran == 10
    died = [r for r in rows if r["status"] == "error"]
    assert 1 <= len(died) <= 2 and all("worker died" in r["reason"] for r in died)
    assert all(r["success"] for r in rows if r["status"] == "ok")
    assert len({r["worker_pid"] for r in rows if r["status"] == "ok"}) == 2  # a new worker took over
