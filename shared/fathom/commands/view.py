"""``fathom view RUN``: a run's merged Rerun recording in the Rerun viewer.

RUN is a run folder (``runs/<id>``), a run id under ``./runs`` (the current directory's, where
``fathom up`` writes them), ``latest``, or an .rrd file. A
folder whose parts were never merged (a run cut short) is merged first. ``--summary`` prints
the entities, their row counts and time spans instead (no display needed); ``--check`` also
fails (exit 1) when an entity every run should hold is missing.
"""

NAME = "view"
HELP = "open a run's Rerun recording in the viewer (--summary/--check: print what it holds)"

# What any `fathom up` run records (direct mode has no h_t; frames and model need a model).
EXPECTED = ("operator/pose", "robot/tool", "robot/target", "engine/mode", "engine/mode_code",
            "arm/tau/j0", "arm/valve_angle", "link/state")


def add_arguments(parser) -> None:
    parser.add_argument("run", help="run folder, run id under ./runs, 'latest', or an .rrd file")
    parser.add_argument("--summary", action="store_true", help="print entities and row counts (headless)")
    parser.add_argument("--check", action="store_true", help="like --summary, and fail if expected entities are missing")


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


def _print_summary(path, summary) -> None:
    print(f"{path}: {len(summary)} entities")
    width = max((len(n) for n in summary), default=10)
    for name, s in summary.items():
        span = "static" if s.t_min is None else f"t {s.t_min:7.2f} .. {s.t_max:7.2f} s"
        kinds = sorted({c.split(":")[0] for c in s.components})
        print(f"  {name:<{width}}  {s.rows:6d} rows  {span:<24}  {', '.join(kinds)}")


def run(args) -> int:
    import os
    import subprocess
    import sys

    from fathom.telemetry.readback import summarize

    path = resolve(args.run)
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
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) and sys.platform.startswith("linux"):
        print(f"no display here: copy {path} to a machine with one and run `rerun {path.name}` "
              f"(or `fathom view {path}`), or use --summary", file=sys.stderr)
        return 1
    # The viewer that rerun-sdk installs, from this interpreter's environment; with the layout
    # (recording.rbl) that merge_run writes beside the recording.
    layout = path.with_suffix(".rbl")
    files = [str(path)] + ([str(layout)] if layout.exists() else [])
    return subprocess.call([sys.executable, "-m", "rerun", *files])
