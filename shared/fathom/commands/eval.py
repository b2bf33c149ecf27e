"""``fathom eval [--quick]``: reproduce the paper's evaluations; writes eval/<id>/report.md."""

from __future__ import annotations

from pathlib import Path

NAME = "eval"
HELP = "reproduce the paper's evaluations (simulated operators): eval/<id>/report.md, figures, results.json"


def add_arguments(parser) -> None:
    parser.add_argument("--quick", action="store_true", help="small case counts (CI): a few minutes")
    parser.add_argument("--out", type=Path, default=None, help="base folder (default ./eval)")
    parser.add_argument("--workers", type=int, default=2, help="parallel simulator processes")
    parser.add_argument("--seed", type=int, default=0)


def run(args) -> int:
    from fathom.runner.evaluate import run_eval
    from fathom.scenario import ROOT

    results, out = run_eval(quick=args.quick, out_base=args.out or ROOT / "eval", workers=args.workers,
                            progress=lambda m: print(m, flush=True), seed=args.seed)
    print(f"[eval] done in {results['wall_s']:.0f} s -> {out / 'report.md'}")
    for name, ok in results["checks"].items():
        print(f"[eval]   {name:<16} {'met' if ok else 'NOT met'}")
    return 0
