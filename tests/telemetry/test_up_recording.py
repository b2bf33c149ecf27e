"""End to end: a real ``fathom up cut-midway`` run leaves one merged recording with sane values
(the run tests/system/test_up.py judges: the session's ``fathom_up`` fixture runs it once)."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pytest

from fathom.scenario import load_scenario
from fathom.telemetry.readback import scalars, summarize, texts, translations

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def cut_midway_run(fathom_up):
    _, result, run, _ = fathom_up("cut-midway")
    return SimpleNamespace(**result), run


def test_merged_recording_holds_every_service(cut_midway_run):
    result, run = cut_midway_run
    merged = run / "recording.rrd"
    assert merged.is_file(), f"no merged recording in {run} (result: {result.reason})"
    # one or more parts per service (a long recording is cut into parts: <service>-<n>.rrd)
    parts = sorted({re.sub(r"-\d+$", "", p.stem) for p in (run / "rerun").glob("*.rrd")})
    assert parts == ["arm", "engine", "link", "operator"]
    from rerun.chunk import RrdReader

    recs = RrdReader(merged).recordings()
    assert len(recs) == 1 and recs[0].application_id == "fathom"

    # the SDK's own checker agrees the files load (recording and the viewer layout beside it)
    import subprocess
    import sys

    for f in (merged, merged.with_suffix(".rbl")):
        check = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(f)], capture_output=True, text=True, timeout=60)
        assert check.returncode == 0, check.stdout + check.stderr

    s = summarize(merged)
    for entity in ("operator/pose", "operator/h/base", "operator/h/valve", "operator/frames/valve",
                   "robot/tool", "robot/target", "robot/frames/valve", "engine/mode", "engine/mode_code",
                   "model/valve/state0", "model/product/state0", "arm/tau/j0", "arm/tau/j5", "arm/valve_angle",
                   "link/state", "link/uplink/kbps", "link/downlink/kbps", "link/uplink/latency_s"):
        assert entity in s and s[entity].rows > 0, f"{entity} missing from {sorted(s)}"
    # hot loops are rate-limited: the arm logs <= 50 Hz over the run, not its 1 kHz
    tool = s["robot/tool"]
    assert tool.rows <= 52 * (tool.t_max - tool.t_min) + 5


def test_values_are_sane(cut_midway_run):
    result, run = cut_midway_run
    f = run / "recording.rrd"
    t_tool, tool = translations(f, "robot/tool")
    assert len(tool) > 100 and np.all(np.isfinite(tool))
    assert np.linalg.norm(tool, axis=1).max() < 2.0  # the arm's reach: within 2 m of the base
    assert np.all(np.diff(t_tool) >= 0) and t_tool[0] >= 0.0  # one shared run_time, from the run's start
    for frame in ("base", "valve"):
        _, h = scalars(f, f"operator/h/{frame}")
        assert len(h) > 50 and np.all((h >= 0.0) & (h <= 1.0))
    _, hb = scalars(f, "operator/h/base")
    _, hv = scalars(f, "operator/h/valve")
    np.testing.assert_allclose(hb + hv, 1.0, atol=1e-6)  # h_t is a distribution over the frames
    _, op = translations(f, "operator/pose")
    assert np.linalg.norm(op, axis=1).max() < 2.5
    # the scenario's story: mixed, then the cut, then autonomous completion
    _, modes = texts(f, "engine/mode")
    names = [m.split()[0] for m in modes]
    assert "mixed" in names and "autonomous" in names and names.index("mixed") < names.index("autonomous")
    t_state, state = scalars(f, "link/state")
    assert state[0] == 0 and 2 in state  # up at first, then cut
    t_cut = t_state[np.argmax(state == 2)]
    t_mode, code = scalars(f, "engine/mode_code")
    assert np.any(code[t_mode > t_cut] == 2)  # autonomous after the cut
    _, kbps = scalars(f, "link/uplink/kbps")
    assert 0.0 <= kbps.min() and 0.5 < kbps.max() < 500.0  # operator state at 50 Hz: tens of kbit/s
    _, lat = scalars(f, "link/uplink/latency_s")
    assert 0.2 < np.median(lat) < 1.0  # the GEO profile's one-way delay
    _, angle = scalars(f, "arm/valve_angle")
    assert angle.max() > np.radians(result.valve_angle_deg) - 0.2
    _, tau = scalars(f, "arm/tau/j1")
    assert np.all(np.isfinite(tau)) and np.abs(tau).max() < 500.0


def test_every_view_of_the_layout_shows_what_the_run_logged(cut_midway_run):
    """The layout's views (recording.rbl) match entities this real run logged; the arm is
    drawn from the MJCF and moves; the recording's clock is result.json's."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from test_blueprint import views_without_entities

    result, run = cut_midway_run
    f = run / "recording.rrd"
    s = summarize(f)
    assert views_without_entities([e for e, v in s.items() if v.rows > 0]) == []
    kinds = {c.split(":")[0] for e, v in s.items() if e.startswith("robot/scene/") for c in v.components}
    assert {"Capsules3D", "Cylinders3D", "Boxes3D"} <= kinds
    t_link, link6 = translations(f, "robot/scene/link6")
    _, tool = translations(f, "robot/tool")
    assert len(link6) > 50 and np.ptp(link6, axis=0).max() > 0.05  # the wrist moved
    t_q, q = scalars(f, "arm/q/j1/measured")
    t_c, qc = scalars(f, "arm/q/j1/commanded")
    assert len(q) > 50 and len(qc) > 10 and np.all(np.isfinite(qc))
    # once the tool rests on the handle, commanded and measured agree (the impedance law converged)
    assert abs(qc[-1] - np.interp(t_c[-1], t_q, q)) < 0.1
    # one clock: the engine's mode changes in the recording are result.json's mode times
    t_modes, modes = texts(f, "engine/mode")
    for t, mode, _ in result.modes:
        near = [tm for tm, m in zip(t_modes, modes) if m.split()[0] == mode]
        assert near and min(abs(tm - t) for tm in near) < 0.5, (mode, t, list(zip(t_modes, modes)))
