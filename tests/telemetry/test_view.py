"""``fathom view``: headless summary and check of a run's recording; parts merged on demand."""

from __future__ import annotations


from fathom.orchestration.cli import main
from fathom.orchestration.commands.view import EXPECTED
from fathom.telemetry import Telemetry


def _write_run(run, entities):
    tel = Telemetry.open("engine", run, "11111111-2222-4333-8444-555555555555", start_time=0.0)
    for i, name in enumerate(entities):
        if name in ("operator/pose", "robot/tool", "robot/target"):
            tel.pose(name, [0.1 * i, 0, 0, 1, 0, 0, 0], t=0.5)
        elif name == "engine/mode":
            tel.text(name, "mixed (link up)", t=0.5)
        else:
            tel.scalar(name, float(i), t=0.5)
            tel.scalar(name, float(i), t=1.5)
    tel.close()


def test_summary_merges_the_parts_and_lists_entities(tmp_path, capsys):
    _write_run(tmp_path, EXPECTED)
    assert not (tmp_path / "recording.rrd").exists()
    assert main(["view", str(tmp_path), "--summary"]) == 0
    out = capsys.readouterr().out
    assert (tmp_path / "recording.rrd").is_file()
    assert f"{len(EXPECTED)} entities" in out
    line = next(l for l in out.splitlines() if l.strip().startswith("link/state"))
    assert "2 rows" in line and "0.50 .." in line and "1.50 s" in line


def test_check_passes_on_a_full_run_and_names_what_is_missing(tmp_path, capsys):
    full, partial = tmp_path / "full", tmp_path / "partial"
    _write_run(full, EXPECTED)
    assert main(["view", str(full), "--check"]) == 0
    assert "all expected entities present" in capsys.readouterr().out
    _write_run(partial, [e for e in EXPECTED if e != "robot/tool"])
    assert main(["view", str(partial), "--check"]) == 1
    assert "missing: robot/tool" in capsys.readouterr().out


def test_bad_run_argument_is_one_clear_error(tmp_path, capsys):
    assert main(["view", str(tmp_path / "nowhere"), "--summary"]) == 2
    assert "no run folder or .rrd file" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["view", str(tmp_path / "empty"), "--summary"]) == 2
    assert "holds no recording" in capsys.readouterr().err
    (tmp_path / "x.txt").write_text("hi")
    assert main(["view", str(tmp_path / "x.txt")]) == 2
    assert "not an .rrd file" in capsys.readouterr().err


def test_viewer_needs_a_display(tmp_path, monkeypatch, capsys):
    _write_run(tmp_path, ["link/state"])
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", str(tmp_path)]) == 1
    assert "no display here" in capsys.readouterr().err
