"""``fathom sweep SPEC``: run a sweep spec on Ray; ``query RUN SQL``; ``report RUN``."""

from __future__ import annotations

NAME = "sweep"
HELP = "run many simulated cases of a spec on Ray (local or --address) into Parquet, with a report; 'query RUN SQL', 'report RUN'"


def add_arguments(parser) -> None:
    parser.add_argument("args", nargs="+", metavar="SPEC | query RUN SQL | report RUN",
                        help="a sweep spec (sweeps/<name>.yaml or a path); or 'query RUN \"SQL\"' (table: cases); or 'report RUN'")
    parser.add_argument("--out", default=None, help="run folder (default runs/sweep-<spec>); an existing one of the same spec resumes")
    parser.add_argument("--address", default=None, help="an existing Ray cluster (HOST:PORT of `ray start --head`, or auto); default: a local in-process Ray")
    parser.add_argument("--workers", type=int, default=None, help="worker processes (default: the cluster's CPUs)")
    parser.add_argument("--fresh", action="store_true", help="start over: delete the run folder's stored cases first")
    parser.add_argument("--record-failures", type=int, default=5, help="replay this many failed cases with a Rerun recording (default 5)")
    parser.add_argument("--quiet", action="store_true")


def run(args) -> int:
    import shutil
    from pathlib import Path

    from fathom.orchestration.runner.sweep import require

    require()
    say = None if args.quiet else (lambda msg: print(f"[sweep] {msg}", flush=True))
    head, rest = args.args[0], args.args[1:]
    if head == "query":
        if len(rest) != 2:
            raise ValueError("usage: fathom sweep query RUN \"SQL\" (the table is `cases`)")
        from fathom.orchestration.runner.sweep.query import format_table, query

        cols, rows = query(rest[0], rest[1])
        print(format_table(cols, rows))
        return 0
    if head == "report":
        if len(rest) != 1:
            raise ValueError("usage: fathom sweep report RUN")
        from fathom.orchestration.runner.sweep.report import build_report

        print(build_report(rest[0]))
        return 0
    if rest:
        raise ValueError(f"unexpected arguments after the spec: {' '.join(rest)}")
    if args.workers is not None and args.workers < 1:
        raise ValueError("--workers must be at least 1")
    from fathom.orchestration.runner.sweep.execute import run_sweep
    from fathom.orchestration.runner.sweep.report import build_report
    from fathom.orchestration.runner.sweep.spec import load_spec
    from fathom.scenario import ROOT

    spec = load_spec(head)
    out = Path(args.out) if args.out else ROOT / "runs" / f"sweep-{spec.name}"
    if args.fresh and out.exists():
        shutil.rmtree(out)
    if say:
        say(f"{spec.name}: {spec.cases} cases of {spec.base} -> {out}")
    res = run_sweep(spec, out, address=args.address, workers=args.workers, progress=say,
                    record_failures=max(0, args.record_failures))
    report = build_report(out, spec, wall_s=res.wall_s)
    if say:
        say(f"ran {res.ran} case(s) ({res.skipped} already stored) on {res.workers} worker(s), {len(res.nodes)} node(s), "
            f"in {res.wall_s:.1f} s ({res.startup_s:.1f} s start-up): {res.failed} failed, {res.errors} errors")
        say(f"results: {res.results}")
        say(f"report:  {report}")
    return 0
