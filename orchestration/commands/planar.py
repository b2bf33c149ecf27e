"""`fathom planar`: the paper's planar examples (Sect. 4) as figures like Fig. 5."""

from __future__ import annotations

import json
from pathlib import Path

NAME = "planar"
HELP = "learn the 2- and 3-frame planar tasks, reproduce them in a changed robot space, draw Fig. 5"


def add_arguments(p):
    p.add_argument("--out", type=Path, default=Path("out/planar"), help="output folder (default out/planar)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--frames", type=int, choices=(2, 3), action="append", help="only this task (repeatable)")


def run(args) -> int:
    from fathom.planar import example

    ok = True
    summary = {}
    for n_frames in args.frames or (2, 3):
        print(f"[planar] {n_frames}-frame task: learning ...", flush=True)
        result = example.run(n_frames, seed=args.seed)
        png = example.figure(result, args.out / f"planar_{n_frames}frames.png")
        verdict = result.success()
        summary[f"{n_frames}frames"] = verdict
        passed = all(v for k, v in verdict.items() if not k.endswith("_m"))
        ok &= passed
        details = ", ".join(f"{k}={v:.4f}" if isinstance(v, float) else f"{k}={v}" for k, v in verdict.items())
        print(f"[planar] {n_frames}-frame task: {'OK' if passed else 'FAILED'} ({details}) -> {png}", flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2))
    return 0 if ok else 1
