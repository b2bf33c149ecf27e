"""`fathom learn`: fit a TP-HSMM to a recorded demonstration set and write the model file."""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "learn"
HELP = "learn a TP-HSMM from a demonstration set (fathom demos record) and write a model file"


def add_arguments(p):
    p.add_argument("demos", type=Path, help="dataset .npz with x (M,T,7), frame_poses (M,P,7), frame_names, dt")
    p.add_argument("--out", type=Path, required=True, help="model file to write")
    p.add_argument("--states", type=_states, default=5,
                   help="K, the number of states (paper Sect. 5.3: 5), or 'auto': chosen by leave-one-demo-out "
                        "reproduction error over --states-range, the curve printed")
    p.add_argument("--states-range", type=int, nargs=2, default=(2, 8), metavar=("LO", "HI"),
                   help="the K tried by --states auto")
    p.add_argument("--method", choices=("em", "paper"), default="em",
                   help="em: the full TP-HSMM EM (default); paper: TP-GMM EM then counted transitions")
    p.add_argument("--topology", choices=("left-right", "ergodic"), default="left-right")
    p.add_argument("--train", type=int, default=None, help="use only the first N demos (the rest are held out)")
    p.add_argument("--task", default="valve")
    p.add_argument("--seed", type=int, default=0)


def _states(text: str):
    if text == "auto":
        return text
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--states takes a positive integer or 'auto', got {text!r}") from None


def run(args) -> int:
    import sys
    import time
    import warnings

    from fathom.dataset import load_dataset
    from fathom.tphsmm import TPHSMM, FitWarning

    demos, frames, names, dt = load_dataset(args.demos)
    n = args.train or len(demos)
    if not 2 <= n <= len(demos):
        raise ValueError(f"--train must be between 2 and {len(demos)}, got {n}")
    t0 = time.perf_counter()
    model = TPHSMM(n_states=args.states, states_range=tuple(args.states_range), method=args.method,
                   topology=args.topology, seed=args.seed, dt=dt, task=args.task, frame_names=names)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", FitWarning)
        model.fit(demos[:n], frames[:n])
    ms = (time.perf_counter() - t0) * 1e3
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    from fathom.tphsmm.diagnostic import report_lines, warnings_for

    diag = model.diagnostic_
    if diag is not None:
        print("fit check on the training demonstrations:")
        for line in report_lines(diag, pose=model.layout_ == "pose"):
            print("  " + line)
        for text in warnings_for(diag, pose=model.layout_ == "pose"):
            print(f"warning: {text}", file=sys.stderr)
    if model.n_states_curve_ is not None:
        print("K  leave-one-demo-out reproduction error (whitened by the demos' spread)")
        for k, err in model.n_states_curve_:
            print(f"{k:<2} {err:.4f}{'  <- chosen' if k == model.n_states_ else ''}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    model.save(args.out)
    print(f"learned {model!r} from {n} demos in {ms:.1f} ms ({model.n_iter_} EM iterations) -> {args.out}")
    print(f"model id {model.model_id}")
    return 0
