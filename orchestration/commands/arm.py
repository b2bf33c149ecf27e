"""``fathom arm``: the offshore arm (MuJoCo + Pinocchio impedance loop at 1 kHz) on Zenoh."""

from __future__ import annotations

NAME = "arm"
HELP = "the offshore ROV arm: 1 kHz impedance torque loop in MuJoCo, publishes state and perceived frames"


def _floats(text: str) -> list[float]:
    try:
        return [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise ValueError(f"expected numbers separated by spaces or commas, got {text!r}") from None


def add_arguments(parser) -> None:
    parser.add_argument("--config", help="YAML settings file (section 'arm')")
    parser.add_argument("--router", help="offshore Zenoh router endpoint (default tcp/127.0.0.1:7448)")
    parser.add_argument("--valve-pose", help="true valve pose 'x y z qw qx qy qz' in the ROV frame")
    parser.add_argument("--buoyancy", type=float, help="buoyancy fraction of every arm link (gravcomp)")
    parser.add_argument("--headless", action="store_true", default=None,
                        help="free-running on a virtual clock, faster than real time (tests, simulation)")
    parser.add_argument("--time-scale", type=float, help="headless: pace at this multiple of real time (0: flat out)")
    parser.add_argument("--duration", dest="duration_s", type=float, help="stop after this many seconds of loop time")
    parser.add_argument("--state-rate", dest="state_rate_hz", type=float, help="ARM_STATE rate, Hz (default 200)")
    parser.add_argument("--frames-rate", dest="frames_rate_hz", type=float, help="ARM_FRAMES rate, Hz (default 10)")
    parser.add_argument("--camera-rate", dest="camera_rate_hz", type=float, help="ARM_CAMERA JPEG rate, Hz (0: off)")
    parser.add_argument("--frame-noise", dest="frame_noise_pos_std", type=float, help="perceived valve position noise std, m")
    parser.add_argument("--seed", type=int, help="seed of the perception noise")
    parser.add_argument("--auth-key-file", dest="auth_key_file", help="pre-shared key file (else $FATHOM_AUTH_KEY)")
    parser.add_argument("--insecure-dev", action="store_const", const=True, dest="insecure_dev",
                        help="run without a pre-shared key (development only)")
    parser.add_argument("--state-file", dest="state_file",
                        help="simulated world's state: resumed from at start when present, kept up to date while running")
    parser.add_argument("--stats-file", help="write the final loop statistics (JSON) here")
    parser.add_argument("--rt-priority", dest="rt_priority", type=int, help="SCHED_FIFO priority of the loop (needs CAP_SYS_NICE; default 0: off)")
    parser.add_argument("--connect-wait", dest="connect_wait_s", type=float, help="seconds to wait for the router at start (default 30)")
    parser.add_argument("--backend", choices=("mujoco", "ros2"), default="mujoco",
                        help="mujoco: this process is the MuJoCo arm; ros2: drive an arm behind ros2_control over ROS 2 (settings: section 'ros2')")
    parser.add_argument("--log-level", dest="log_level")


def run(args) -> int:
    import json
    import logging
    import sys

    # the camera renders offscreen; the GL backend is chosen when mujoco is first imported
    from fathom.environment import library_default

    library_default("MUJOCO_GL", "egl")

    from fathom.bus.session import StopRequested
    from fathom.config import load_settings
    from fathom.signals import StopOnSignal
    from fathom.services.arm.service import serve
    from fathom.services.arm.settings import ArmSettings
    from fathom.wire.auth import AuthConfigError

    settings = load_settings(
        ArmSettings, args.config, router=args.router,
        valve_pose=_floats(args.valve_pose) if args.valve_pose else None, buoyancy=args.buoyancy,
        headless=args.headless, time_scale=args.time_scale, duration_s=args.duration_s,
        state_rate_hz=args.state_rate_hz, frames_rate_hz=args.frames_rate_hz, camera_rate_hz=args.camera_rate_hz,
        frame_noise_pos_std=args.frame_noise_pos_std, seed=args.seed, log_level=args.log_level,
        connect_wait_s=args.connect_wait_s, rt_priority=args.rt_priority,
        auth_key_file=args.auth_key_file, insecure_dev=args.insecure_dev, state_file=args.state_file,
    )
    logging.basicConfig(level=settings.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    stopper = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom arm")
    if getattr(args, "backend", "mujoco") == "ros2":
        from fathom.services.ros2.backend import serve as serve_ros2
        from fathom.services.ros2.settings import Ros2Settings

        try:
            ros2 = load_settings(Ros2Settings, args.config, router=args.router, auth_key_file=args.auth_key_file,
                                 insecure_dev=args.insecure_dev)
        except ValueError as exc:
            print(f"fathom arm: error: {exc}", file=sys.stderr)
            return 2
        serve = lambda s, stop: serve_ros2(s, ros2, stop)  # noqa: E731
    try:
        stats = serve(settings, stopper.event)
    except StopRequested as exc:  # a signal while waiting for the router: stop at once
        print(f"fathom arm: {exc}", file=sys.stderr)
        return stopper.exit_code
    except ConnectionError as exc:  # no router within connect_wait_s: one line, not a traceback
        print(f"fathom arm: error: {exc}", file=sys.stderr)
        return 1
    except AuthConfigError as exc:
        print(f"fathom arm: error: {exc}", file=sys.stderr)
        return 2
    print("fathom arm: stopped " + json.dumps({k: round(v, 3) if isinstance(v, float) else v for k, v in stats.items()}), flush=True)
    if args.stats_file:
        with open(args.stats_file, "w") as fh:
            json.dump(stats, fh, indent=2)
    return 0
