"""``fathom demos record``: record scripted valve-reaching demonstrations in the MuJoCo scene."""

from __future__ import annotations

NAME = "demos"
HELP = "record kinesthetic-like valve demonstrations (scripted expert in the MuJoCo scene)"


def add_arguments(parser) -> None:
    sub = parser.add_subparsers(dest="demos_action", metavar="<action>")
    rec = sub.add_parser("record", help="record N demonstrations for random valve poses into an npz dataset")
    rec.add_argument("--n", type=int, default=8, help="number of demonstrations (default 8)")
    rec.add_argument("--seed", type=int, default=0, help="seed for valve poses, start poses and styles")
    rec.add_argument("--T", dest="T", type=int, default=200, help="samples per demonstration (default 200; 320 with --turn 90)")
    rec.add_argument("--turn", dest="turn_deg", type=float, default=0.0, help="also grasp and turn the valve this far (degrees; default 0: reach only)")
    rec.add_argument("--dt", type=float, default=0.02, help="sample period in s (default 0.02)")
    rec.add_argument("--start-jitter", type=float, default=0.1, help="uniform joint jitter of the start pose, rad")
    rec.add_argument("--out", default="models/valve_demos.npz", help="output file (default models/valve_demos.npz)")
    rec.add_argument("--quiet", action="store_true", help="no progress lines")
    rec.add_argument("--console", action="store_true", help="a person performs them at the operator station's page (fathom console)")
    rec.add_argument("--port", type=int, default=8765, help="with --console: the page's port (default 8765; 0: a free one)")
    show = sub.add_parser("show", help="summarise a dataset file")
    show.add_argument("path")
    show.add_argument("--plot", help="also draw the demonstrations into this PNG")


def run(args) -> int:
    import sys

    from fathom.services.demos.recorder import load_dataset, record_dataset, save_dataset

    action = getattr(args, "demos_action", None)
    if action == "show":
        data = load_dataset(args.path)
        meta = data["meta"]
        print(f"{args.path}: {data['x'].shape[0]} demos x {data['x'].shape[1]} samples, dt={data['dt']} s, "
              f"frames {data['frame_names']}, seed {data['seed']}, task {meta.get('task')}")
        for i, d in enumerate(meta.get("demos", [])):
            print(f"  demo {i}: valve at {[round(v, 3) for v in d['valve_pose'][:3]]}, "
                  f"end error {1000 * d['end_pos_error_m']:.2f} mm / {d['end_rot_error_deg']:.2f} deg")
        if args.plot:
            from fathom.services.demos.plot import plot_dataset

            print(f"wrote {plot_dataset(data, args.plot)}")
        return 0
    if action != "record":
        print("usage: fathom demos record|show ... (see fathom demos --help)", file=sys.stderr)
        return 2

    def progress(i, n, info):
        if not args.quiet:
            print(f"demo {i}/{n}: valve at {[round(v, 3) for v in info['valve_pose'][:3]]}, "
                  f"motion {info['style']['onset_s'] + info['style']['approach_s'] + info['style']['pause_s'] + info['style']['final_s']:.2f} s, "
                  f"end error {1000 * info['end_pos_error_m']:.2f} mm / {info['end_rot_error_deg']:.2f} deg, "
                  f"valve {info['valve_angle_deg']:.1f} deg",
                  file=sys.stderr, flush=True)

    if args.console:
        from fathom.services.console.demos import PersonDemoRecorder
        from fathom.services.console.record import record_with_console

        recorder = PersonDemoRecorder(args.n, seed=args.seed, T=args.T, dt=args.dt, turn=args.turn_deg > 0, start_jitter=args.start_jitter)
        say = (lambda m: None) if args.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
        print(f"recording {args.n} demonstrations from a person at the console", file=sys.stderr, flush=True)
        return 0 if record_with_console(recorder, args.out, port=args.port, progress=say) is not None else 1
    data = record_dataset(n=args.n, seed=args.seed, T=args.T, dt=args.dt, start_jitter=args.start_jitter, progress=progress,
                          turn_deg=args.turn_deg)
    path = save_dataset(args.out, data)
    print(f"wrote {path}: x {data['x'].shape}, frame_poses {data['frame_poses'].shape}, dt {float(data['dt'])} s")
    return 0
