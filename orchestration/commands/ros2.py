"""``fathom ros2 face``: the ROS 2 face on the offshore island (rmw_zenoh's conventions);
``fathom ros2 record``: a run's ROS 2 messages into an MCAP file while it runs."""

from __future__ import annotations

NAME = "ros2"
HELP = "ROS 2 over Zenoh on the offshore island: 'face' publishes joint states, tf, tool pose and mode; 'record' writes run.mcap"


def add_arguments(parser) -> None:
    from fathom.orchestration.commands._service import add_service_arguments

    parser.add_argument("part", choices=["face", "record", "arm-node"],
                        help="face: fathom's state as ROS 2 topics; record: the run as MCAP; "
                             "arm-node: the MuJoCo arm as a ROS 2 node (a stand-in for an arm behind ros2_control)")
    add_service_arguments(parser, "ros2", "offshore Zenoh router endpoint (default tcp/127.0.0.1:7448)")
    parser.add_argument("--domain-id", dest="domain_id", type=int, help="ROS_DOMAIN_ID (default 0)")
    parser.add_argument("--namespace", help="ROS 2 namespace (default: the root)")
    parser.add_argument("--rate", dest="rate_hz", type=float, help="joint states / tf rate, Hz (0: every arm state)")
    parser.add_argument("--onshore", help="record: the onshore router's endpoint")
    parser.add_argument("--out", help="record: the MCAP file to write (default RUN_DIR/run.mcap)")
    parser.add_argument("--valve-pose", help="arm-node: true valve pose 'x y z qw qx qy qz' in the ROV frame")


def run(args) -> int:
    import json
    import logging
    import sys

    from fathom.bus.session import StopRequested
    from fathom.orchestration.commands._service import common_overrides
    from fathom.signals import StopOnSignal
    from fathom.config import load_settings
    from fathom.services.ros2.settings import Ros2Settings
    from fathom.wire.auth import AuthConfigError

    try:
        settings = load_settings(Ros2Settings, args.config, domain_id=args.domain_id, namespace=args.namespace,
                                 rate_hz=args.rate_hz, **common_overrides(args))
    except ValueError as exc:
        print(f"fathom ros2: error: {exc}", file=sys.stderr)
        return 2
    logging.basicConfig(level=settings.log_level, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    stopper = StopOnSignal(exit_within_s=settings.stop_timeout_s, name="fathom ros2")
    try:
        if args.part == "face":
            from fathom.services.ros2.face import serve

            stats = serve(settings, stopper.event)
        elif args.part == "arm-node":
            from fathom.orchestration.commands.arm import _floats
            from fathom.services.arm.settings import ArmSettings
            from fathom.services.ros2.arm_node import serve

            arm = load_settings(ArmSettings, args.config, router=args.router,
                                valve_pose=_floats(args.valve_pose) if args.valve_pose else None)
            stats = serve(arm, settings, stopper.event)
        else:
            from pathlib import Path

            from fathom.services.ros2.record import serve

            if not args.onshore:
                print("fathom ros2 record: error: --onshore is required", file=sys.stderr)
                return 2
            stats = serve(settings, args.onshore, settings.router, Path(args.out or settings.run_dir / "run.mcap"), stopper.event)
    except StopRequested as exc:
        print(f"fathom ros2: {exc}", file=sys.stderr)
        return stopper.exit_code
    except (ConnectionError, AuthConfigError) as exc:
        print(f"fathom ros2: error: {exc}", file=sys.stderr)
        return 1
    print(f"fathom ros2 {args.part}: stopped " + json.dumps(stats), flush=True)
    return 0
