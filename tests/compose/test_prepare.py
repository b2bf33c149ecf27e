"""docker/prepare.py: one key kept across runs, and each run starts in an empty run folder."""

from datetime import datetime, timezone

from composetestlib import load_script

from fathom.wire.auth import load_key


def test_key_made_once_then_kept(tmp_path):
    prep = load_script("prepare")
    keys, run = tmp_path / "keys", tmp_path / "run"
    keys.mkdir()
    assert prep.main(["--keys", str(keys), "--run", str(run)]) == 0
    first = load_key(keys / "link.key")
    assert len(first) == 64 and (keys / "link.key").stat().st_mode & 0o077 == 0  # owner only
    assert prep.main(["--keys", str(keys), "--run", str(run)]) == 0
    assert load_key(keys / "link.key") == first


def test_bad_existing_key_is_an_error_not_replaced(tmp_path, capsys):
    prep = load_script("prepare")
    keys = tmp_path / "keys"
    keys.mkdir()
    (keys / "link.key").write_text("short\n")
    assert prep.main(["--keys", str(keys), "--run", str(tmp_path / "run")]) == 1
    assert "at least 16 B" in capsys.readouterr().err
    assert (keys / "link.key").read_text() == "short\n"  # nothing stored is lost


def test_earlier_run_moves_aside(tmp_path):
    prep = load_script("prepare")
    run = tmp_path / "run"
    (run / "rerun").mkdir(parents=True)
    (run / "result.json").write_text('{"success": true}')
    (run / "rerun" / "run_start").write_text("1.0")
    when = datetime(2026, 1, 2, 3, 4, 5, tzinfo=timezone.utc)
    first = prep.archive_run(run, when)
    assert first.name == "previous-20260102T030405"
    assert sorted(p.name for p in run.iterdir()) == [first.name]
    assert (first / "result.json").read_text() == '{"success": true}' and (first / "rerun" / "run_start").exists()
    (run / "result.json").write_text('{"success": false}')
    second = prep.archive_run(run, when)  # same second: a new folder, the first archive untouched
    assert second.name == "previous-20260102T030405-2"
    assert (first / "result.json").read_text() == '{"success": true}'
    assert prep.archive_run(run, when) is None  # only archives left: nothing to move
