"""CI's sweep: 20 cases on local in-process Ray, row by row against direct ``fathom sim`` runs;
then the report and DuckDB over the rows."""

import json
import subprocess
import sys

import pytest

from fathom.orchestration.runner.sim import run_sim
from fathom.orchestration.runner.sweep.execute import run_sweep
from fathom.orchestration.runner.sweep.query import query
from fathom.orchestration.runner.sweep.report import build_report
from fathom.orchestration.runner.sweep.spec import load_spec
from fathom.orchestration.runner.sweep.store import read_results

SPEC = """
description: CI's sweep
base: mixed-geo
parameters:
  link_profile: {choice: [lab, geo-vsat]}
  valve_offset_m: {uniform: [0.0, 0.25]}
  valve_rotation_deg: {uniform: [0, 60]}
  operator_speed: {uniform: [0.9, 1.2]}
cases: 20
seed: 11
"""
RESULT = ("success", "reason", "time_to_complete_s", "grasp_time_s", "grasp_pos_error_m", "grasp_rot_error_deg",
          "valve_angle_deg", "autonomous", "sim_s")


@pytest.fixture(scope="module")
def ci_sweep(tmp_path_factory, local_ray):
    folder = tmp_path_factory.mktemp("ci")
    spec_path = folder / "ci.yaml"
    spec_path.write_text(SPEC)
    spec = load_spec(spec_path)
    lines = []
    outcome = run_sweep(spec, folder / "run", workers=2, progress=lines.append)
    return spec, folder, outcome, lines


def test_twenty_cases_on_local_ray_match_direct_sim_runs(ci_sweep):
    spec, folder, outcome, lines = ci_sweep
    assert outcome.ran == 20 and outcome.errors == 0 and outcome.workers == 2
    rows = sorted(read_results(folder / "run").to_pylist(), key=lambda r: r["case"])
    assert [r["case"] for r in rows] == list(range(20))
    assert len({r["worker_pid"] for r in rows}) == 2  # both workers ran cases
    for r in rows:
        case = spec.case(r["case"])
        direct = run_sim(case.scenario, seed=case.run_seed)  # as `fathom sim` runs it: model from file
        for field in RESULT:
            assert r[field] == getattr(direct, field), (r["case"], field)
        assert r["run_seed"] == case.run_seed and r["p_link_profile"] == case.params["link_profile"]
        assert r["robot_valve"] == pytest.approx(case.robot_valve, abs=0)
    assert 0 < sum(r["success"] for r in rows) <= 20
    assert "20/20 done" in lines[-1] and "ETA" in lines[-1]


def test_fathom_sim_case_replays_a_case_with_its_recording(ci_sweep, tmp_path):
    spec, folder, _, _ = ci_sweep
    rows = {r["case"]: r for r in read_results(folder / "run").to_pylist()}
    n = 7
    out = tmp_path / "case.json"
    proc = subprocess.run([sys.executable, "-m", "fathom", "sim", spec.path, "--case", str(n), "--record", str(tmp_path / "rec"),
                           "--out", str(out), "--quiet"], capture_output=True, text=True, timeout=240)
    assert proc.returncode == (0 if rows[n]["success"] else 1), proc.stderr
    replay = json.loads(out.read_text())
    assert replay["time_to_complete_s"] == rows[n]["time_to_complete_s"] and replay["reason"] == rows[n]["reason"]
    from fathom.telemetry.readback import summarize

    summary = summarize(tmp_path / "rec" / "recording.rrd")
    for entity in ("robot/tool", "operator/pose", "engine/mode_code", "arm/valve_angle", "link/state"):
        assert summary[entity].rows > 10
    assert summary["arm/valve_angle"].t_max == pytest.approx(replay["sim_s"], abs=0.05)  # simulated seconds


def test_query_with_duckdb_and_the_report(ci_sweep):
    spec, folder, _, _ = ci_sweep
    run = folder / "run"
    rows = read_results(run).to_pylist()
    cols, got = query(run, "SELECT p_link_profile, count(*) AS n, avg(success::INT) AS rate FROM cases GROUP BY 1 ORDER BY 1")
    assert cols == ["p_link_profile", "n", "rate"]
    for profile, n, rate in got:
        mine = [r for r in rows if r["p_link_profile"] == profile]
        assert n == len(mine) and rate == pytest.approx(sum(r["success"] for r in mine) / len(mine))
    with pytest.raises(ValueError, match="query failed"):
        query(run, "SELECT nope FROM cases")
    report = build_report(run, spec)
    text = report.read_text()
    ok = sum(r["success"] for r in rows)
    assert f"| success | {ok} of 20 " in text
    pngs = {p.name for p in run.glob("*.png")}
    assert "success_by_parameter.png" in pngs and "distributions.png" in pngs
    assert len([p for p in pngs if p.startswith("heatmap_")]) == 6  # 4 parameters: 6 pairs
    for r in rows:
        if not r["success"]:
            assert f"`fathom sim {spec.path} --case {r['case']}`" in text


def test_failed_cases_are_recorded_and_listed_with_their_replay(write_spec, local_ray):
    # 3 s is too short for any case to turn the valve: every case fails, deterministically
    path = write_spec("short", "base: mixed-geo\noverrides: {time_limit_s: 3.0}\ncases: 3\n"
                               "parameters:\n  link_profile: {grid: [lab]}\n  valve_offset_m: {uniform: [0, 0.1]}\n")
    spec = load_spec(path)
    run = path.parent / "run"
    out = run_sweep(spec, run, workers=1, record_failures=2)
    assert out.failed == 3 and out.errors == 0
    from fathom.telemetry.readback import summarize

    rows = {r["case"]: r for r in read_results(run).to_pylist()}
    for i in (0, 1):
        rec = run / "recordings" / f"case-{i}" / "recording.rrd"
        assert summarize(rec)["arm/valve_angle"].t_max == pytest.approx(rows[i]["sim_s"], abs=0.05)
        assert rows[i]["sim_s"] == pytest.approx(4.0, abs=0.01)  # operator starts at 1 s, then the 3 s limit
    assert not (run / "recordings" / "case-2").exists()
    text = build_report(run, spec).read_text()
    assert "(recorded: `recordings/case-0/recording.rrd`)" in text
    assert f"`fathom sim {spec.path} --case 2`" in text and "valve at" in text
