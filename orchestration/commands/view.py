"""``fathom view RUN``: a run's merged Rerun recording in the Rerun viewer.

RUN is a run folder (``runs/<id>``), a run id under ``./runs`` (the current directory's, where
``fathom up`` writes them), ``latest``, or an .rrd file. A
folder whose parts were never merged (a run cut short) is merged first. ``--summary`` prints
the entities, their row counts and time spans instead (no display needed); ``--check`` also
fails (exit 1) when an entity every run should hold is missing.

Which viewer: the native one (default) needs a display and a GPU adapter that can draw to
R32Float textures; where it cannot (a server, a VM, a software renderer), ``--web`` serves
Rerun's web viewer on 127.0.0.1 (open the printed URL; over ssh, forward both ports).
``--screenshot PNG`` renders the recording in headless Chromium and saves what it shows.
"""

NAME = "view"
HELP = "open a run's Rerun recording in the viewer (--summary/--check: print what it holds)"

# What any `fathom up` run records (direct mode has no h_t; frames and model need a model).
EXPECTED = ("operator/pose", "robot/tool", "robot/target", "engine/mode", "engine/mode_code",
            "arm/tau/j0", "arm/valve_angle", "link/state")


def add_arguments(parser) -> None:
    parser.add_argument("run", help="run folder, run id under ./runs, 'latest', or an .rrd file")
    parser.add_argument("--mcap", action="store_true",
                        help="show the run's run.mcap (its ROS 2 messages) instead of its Rerun recording, through Rerun's MCAP importer")
    parser.add_argument("--summary", action="store_true", help="print entities and row counts (headless)")
    parser.add_argument("--check", action="store_true", help="like --summary, and fail if expected entities are missing")
    parser.add_argument("--web", action="store_true",
                        help="serve Rerun's web viewer on 127.0.0.1 instead (no display or GPU needed here); Ctrl-C stops it")
    parser.add_argument("--web-port", type=int, default=None, help="--web: the viewer page's port (default: a free one)")
    parser.add_argument("--screenshot", metavar="PNG", help="render the recording in headless Chromium and save it as PNG")
    parser.add_argument("--wait", type=float, default=40.0, help="--screenshot: seconds to let the viewer load and draw")


def resolve(run: str, runs=None):
    """The .rrd file for RUN (merging the run's parts when there is no merged file yet); run
    ids and ``latest`` are looked up in ``runs`` (default ./runs)."""
    from pathlib import Path

    from fathom.telemetry import MERGED_NAME, merge_run

    runs = Path("runs") if runs is None else Path(runs)
    path = Path(run)
    if run == "latest":
        done = sorted(p for p in runs.glob("*") if (p / MERGED_NAME).exists() or (p / "rerun").is_dir()) if runs.is_dir() else []
        if not done:
            raise ValueError(f"no recorded run under {runs}")
        path = done[-1]
    elif not path.exists() and (runs / run).exists():
        path = runs / run
    if path.is_file():
        if path.suffix != ".rrd":
            raise ValueError(f"{path} is not an .rrd file")
        return path
    if not path.is_dir():
        raise ValueError(f"no run folder or .rrd file at {run}")
    merged = path / MERGED_NAME
    if not merged.exists():
        if merge_run(path) is None:
            raise ValueError(f"{path} holds no recording ({MERGED_NAME} or rerun/*.rrd)")
    return merged


def resolve_mcap(run: str, runs=None):
    """RUN's ``run.mcap`` as a Rerun recording: Rerun's own importer (``rerun mcap convert``)
    turns it into ``run.mcap.rrd`` beside it (again when the MCAP file is newer)."""
    import subprocess
    import sys
    from pathlib import Path

    runs = Path("runs") if runs is None else Path(runs)
    path = Path(run)
    if run == "latest":
        done = sorted(p for p in runs.glob("*") if (p / "run.mcap").exists()) if runs.is_dir() else []
        if not done:
            raise ValueError(f"no run with a run.mcap under {runs}")
        path = done[-1]
    elif not path.exists() and (runs / run).exists():
        path = runs / run
    mcap = path if path.is_file() else path / "run.mcap"
    if mcap.suffix != ".mcap" or not mcap.is_file():
        raise ValueError(f"no run.mcap at {path}")
    rrd = mcap.with_suffix(".mcap.rrd")
    if not rrd.exists() or rrd.stat().st_mtime < mcap.stat().st_mtime:
        r = subprocess.run([sys.executable, "-m", "rerun", "mcap", "convert", str(mcap), "-o", str(rrd)],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise ValueError(f"Rerun could not import {mcap}: {(r.stderr.strip().splitlines() or ['?'])[-1]}")
    return rrd


def _print_summary(path, summary) -> None:
    print(f"{path}: {len(summary)} entities")
    width = max((len(n) for n in summary), default=10)
    for name, s in summary.items():
        span = "static" if s.t_min is None else f"t {s.t_min:7.2f} .. {s.t_max:7.2f} s"
        kinds = sorted({c.split(":")[0] for c in s.components})
        print(f"  {name:<{width}}  {s.rows:6d} rows  {span:<24}  {', '.join(kinds)}")


def run(args) -> int:
    import subprocess
    import sys

    from fathom.telemetry.readback import summarize

    path = resolve_mcap(args.run) if getattr(args, "mcap", False) else resolve(args.run)
    if args.summary or args.check:
        summary = summarize(path)
        _print_summary(path, summary)
        if args.check:
            missing = [e for e in EXPECTED if e not in summary or summary[e].rows == 0]
            if missing:
                print(f"missing: {', '.join(missing)}")
                return 1
            print("check: all expected entities present")
        return 0
    if args.screenshot:
        from fathom.telemetry.web import screenshot

        console: list[str] = []
        try:
            print(f"wrote {screenshot(path, args.screenshot, wait_s=args.wait, console=console)}")
        except (RuntimeError, TimeoutError, OSError) as exc:  # no browser, or it gave up: one line
            print(f"fathom view: screenshot failed: {exc}", file=sys.stderr)
            return 1
        for line in console[:20]:  # what the viewer complained of, if anything
            print(f"  viewer console: {line[:300]}")
        return 0
    if args.web:
        import time

        from fathom.telemetry.web import serve

        with serve(path, web_port=args.web_port) as url:
            print(f"Rerun web viewer for {path}: {url}  (Ctrl-C stops it)", flush=True)
            while True:
                time.sleep(3600)
    from fathom.environment import has_display

    if not has_display() and sys.platform.startswith("linux"):
        print(f"no display here: use `fathom view {path} --web` (the web viewer, served on 127.0.0.1), "
              f"or copy {path} to a machine with one and run `fathom view` there, or use --summary", file=sys.stderr)
        return 1
    # The viewer that rerun-sdk installs, from this interpreter's environment; with the layout
    # (recording.rbl) that merge_run writes beside the recording.
    layout = path.with_suffix(".rbl")
    files = [str(path)] + ([str(layout)] if layout.exists() else [])
    return subprocess.call([sys.executable, "-m", "rerun", *files])
