"""docker/prepare.py: one key kept across runs, and each run starts in an empty run folder."""

from datetime import datetime, timezone

from composetestlib import load_script

from fathom.wire.auth import load_key


def test_key_made_once_then_kept(tmp_path):
    prep = load_script("prepare")
    keys, run = tmp_path / "keys", tmp_path / "run"
    keys.mkdir()
    assert prep.main(["--keys", str(keys), "--runs", str(run)]) == 0
    first = load_key(keys / "link.key")
    assert len(first) == 64 and (keys / "link.key").stat().st_mode & 0o077 == 0  # owner only
    assert prep.main(["--keys", str(keys), "--runs", str(run)]) == 0
    assert load_key(keys / "link.key") == first


def test_bad_existing_key_is_an_error_not_replaced(tmp_path, capsys):
    prep = load_script("prepare")
    keys = tmp_path / "keys"
    keys.mkdir()
    (keys / "link.key").write_text("short\n")
    assert prep.main(["--keys", str(keys), "--runs", str(tmp_path / "run")]) == 1
    assert "at least 16 B" in capsys.readouterr().err
    assert (keys / "link.key").read_text() == "short\n"  # nothing stored is lost


def test_earlier_run_moves_aside(tmp_path):
    prep = load_script("prepare")
    runs = tmp_path / "runs"
    cur = runs / "current"
    (cur / "rerun").mkdir(parents=True)
    (cur / "result.json").write_text('{"success": true}')
    (cur / "rerun" / "run_start").write_text("1.0")
    when = datetime(2026, 1, 2, 3, 4, 5, tzinfo=timezone.utc)
    first, removed = prep.archive_run(runs, when)
    assert first.name == "previous-20260102T030405" and removed == []
    assert sorted(p.name for p in runs.iterdir()) == ["current", first.name]
    assert list(cur.iterdir()) == []  # this run starts empty
    assert (first / "result.json").read_text() == '{"success": true}' and (first / "rerun" / "run_start").exists()
    (cur / "result.json").write_text('{"success": false}')
    second, _ = prep.archive_run(runs, when)  # same second: a new folder, the first archive untouched
    assert second.name == "previous-20260102T030405-2"
    assert (first / "result.json").read_text() == '{"success": true}'
    assert prep.archive_run(runs, when) == (None, [])  # an empty current: nothing to move


def test_only_the_newest_runs_are_kept(tmp_path):
    prep = load_script("prepare")
    runs = tmp_path / "runs"
    names = []
    for minute in (1, 2, 2, 3, 4):  # two in the same second get -2
        (runs / "current").mkdir(parents=True, exist_ok=True)
        (runs / "current" / "result.json").write_text(str(minute))
        moved, _ = prep.archive_run(runs, datetime(2026, 1, 2, 3, minute, 0, tzinfo=timezone.utc), keep=3)
        names.append(moved.name)
    left = sorted(p.name for p in runs.iterdir() if p.name.startswith("previous-"))
    assert left == sorted(names[-3:]) == ["previous-20260102T030200-2", "previous-20260102T030300", "previous-20260102T030400"]
    assert prep.main(["--keys", str(tmp_path / "k"), "--runs", str(runs), "--keep", "1"]) == 0
    assert [p.name for p in runs.iterdir() if p.name.startswith("previous-")] == ["previous-20260102T030400"]


def test_waits_for_the_parts_to_go_quiet(tmp_path):
    prep = load_script("prepare")
    (tmp_path / "rerun").mkdir()
    part = tmp_path / "rerun" / "arm.rrd"
    part.write_bytes(b"x")
    import threading
    import time

    def writer():  # a service still closing its part for 0.6 s
        for _ in range(6):
            time.sleep(0.1)
            with part.open("ab") as fh:
                fh.write(b"y")

    t = threading.Thread(target=writer)
    t0 = time.monotonic()
    t.start()
    assert prep.wait_for_parts(tmp_path, quiet_s=0.5, limit_s=5.0)
    waited = time.monotonic() - t0
    t.join()
    assert waited >= 1.0 and part.stat().st_size == 7  # the last write at 0.6 s, then 0.5 s quiet
    part.write_bytes(b"z")
    stop = threading.Event()
    def busy():  # a part that keeps changing for 3 s
        for i in range(60):
            if stop.is_set():
                return
            part.write_bytes(b"z" * (i + 2))
            time.sleep(0.05)

    threading.Thread(target=busy).start()
    t0 = time.monotonic()
    assert not prep.wait_for_parts(tmp_path, quiet_s=1.0, limit_s=1.5)  # never quiet: gives up at the limit
    assert time.monotonic() - t0 < 2.5
    stop.set()
