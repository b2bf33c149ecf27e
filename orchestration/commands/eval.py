"""``fathom eval [--quick]``: reproduce the paper's evaluations; writes eval/<id>/report.md.

Exit status: 0 when every stated target (``TARGETS`` in :mod:`fathom.orchestration.runner.eval_verdicts`, also in
results.json) is met, 1 when one is missed (``--allow-missed``: 0 anyway, e.g. to only
regenerate the report), 130 on Ctrl-C.
"""

from __future__ import annotations

from pathlib import Path

NAME = "eval"
HELP = "reproduce the paper's evaluations (simulated operators): eval/<id>/report.md, figures, results.json"


def add_arguments(parser) -> None:
    parser.add_argument("--quick", action="store_true", help="small case counts (CI): about 45 s on 2 cores")
    parser.add_argument("--out", type=Path, default=Path("eval"),
                        help="base folder, relative to the current directory (default ./eval)")
    parser.add_argument("--workers", type=int, default=2, help="parallel simulator processes")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--allow-missed", action="store_true",
                        help="exit 0 even when a stated target is missed (the verdicts are still printed)")


def run(args) -> int:
    from fathom.orchestration.runner.evaluate import run_eval, verdicts

    if args.workers < 1:
        raise ValueError(f"--workers must be at least 1, got {args.workers}")
    results, out = run_eval(quick=args.quick, out_base=args.out, workers=args.workers,
                            progress=lambda m: print(m, flush=True), seed=args.seed)
    print(f"[eval] done in {results['wall_s']:.0f} s -> {out / 'report.md'}")
    missed = []
    for name, value, op, target, met in verdicts(results):
        shown = "-" if value is None else f"{value:.4g}"
        print(f"[eval]   {name:<14} {shown:>8} (target {op} {target:g})  {'met' if met else 'NOT met'}")
        if not met:
            missed.append(name)
    if missed:
        print(f"[eval] {len(missed)} stated target(s) missed: {', '.join(missed)}"
              + (" (--allow-missed: exit 0)" if args.allow_missed else ""))
        return 0 if args.allow_missed else 1
    return 0
