"""Start one fathom service for the scenario named by $FATHOM_SCENARIO (default mixed-geo).

compose.yaml uses this as the entrypoint of the services whose settings come from the scenario
(registry, link, arm, engine, operator), so ``FATHOM_SCENARIO=cut-midway docker compose up``
runs any scenario, with the same flags ``fathom up`` gives the same services
(fathom.orchestration.runner.up.run_up). The scenario's flags go first; the flags compose.yaml gives (routers,
paths) follow and so win. Then it execs ``fathom SERVICE ...``: the service is the container's
main process, signals reach it directly.

    python docker/scenario_exec.py arm --router tcp/router-offshore:7447
    python docker/scenario_exec.py --print arm      # show the command instead of running it

``FATHOM_ARM_BACKEND`` (``mujoco`` or ``ros2``; unset: the scenario's ``arm.backend``) does what
``fathom up --arm-backend`` does: with ``ros2`` the arm service is the ROS 2 backend
(``fathom arm --backend ros2``) and the ``ros2 arm-node`` service (compose's ``robot``, profile
``ros2``) is the MuJoCo arm as a ROS 2 node, each with the scenario's ``ros2`` settings.

Priority (the arm's 1 kHz loop): started as root with CAP_SYS_NICE (compose.yaml gives the arm
``user: "0"`` and ``cap_add: [SYS_NICE]``) and ``FATHOM_EXEC_NICE=-10``, it lowers its nice value
to that, then drops to the image's service user ``fathom`` before the exec: the service runs
unprivileged and every thread it starts inherits the nice value (a process may always raise its
own nice again, as the arm's camera process does). Without the capability it says so and goes on.

With ``FATHOM_EXEC_KEEP_SYS_NICE=1`` (docker/compose.rt.yaml) the service user also keeps
CAP_SYS_NICE, and only it, as an ambient capability across the exec: the arm's loop can then ask
for SCHED_FIFO itself, inside the real-time budget the overlay gives its container.
(RLIMIT_RTPRIO would do without a capability, but raising it needs CAP_SYS_RESOURCE, which a
daemon run without it cannot grant.)
"""

from __future__ import annotations

import ctypes
import os
import shlex
import sys

DEFAULT_SCENARIO = "mixed-geo"
BACKENDS = ("mujoco", "ros2")
# The operator stops on its own after the scenario's time limit; under compose the judge (watch)
# must see the end first, or compose's abort-on-exit would stop the judge before its verdict.
OPERATOR_GRACE_S = 30.0


def scenario_flags(service: str, sc, ref: str) -> tuple[list[str], dict[str, str]]:
    """The flags and environment ``fathom up`` derives from scenario ``sc`` (named ``ref``) for ``service``."""
    if service == "registry":
        return ["--seed-from", str(sc.path(sc.model))], {}
    if service == "link":
        return ["--profile", str(sc.path(sc.link.profile)), "--seed", str(sc.link.seed)], {}
    if service == "arm":
        direct = sc.operator.mode == "direct"
        flags = ["--valve-pose", " ".join(map(str, sc.scene.robot_valve)),
                 "--frame-noise", str(sc.scene.perception_noise_m),
                 "--camera-rate", "25" if direct else "0"]
        if sc.arm.backend == "ros2":  # the engine's arm is the one behind ROS 2 (the "robot" service)
            return [*flags, "--backend", "ros2"], {**sc.arm_downlink_env(direct), **sc.ros2.env(sc.arm.backend)}
        return flags, sc.arm_downlink_env(direct)
    if service == "engine":
        return (["--restore-policy", sc.engine.restore_policy],
                {"FATHOM_ENGINE_OPERATOR_TIMEOUT_S": str(sc.engine.operator_timeout_s),
                 "FATHOM_ENGINE_REACH_CHECK": str(sc.engine.reach_check).lower()})
    if service == "operator":
        run_for = sc.time_limit_s + sc.operator.start_delay_s + OPERATOR_GRACE_S
        return ["--scenario", ref, "--run-for", f"{run_for:g}"], {}
    if service == "console":  # a person: no time limit, the scenario's scene, rate and codec
        return ["--scenario", ref], {}
    if service == "ros2-arm-node":  # the MuJoCo arm as a ROS 2 node: the scene's valve
        if sc.arm.backend != "ros2":
            raise ValueError(f"the ROS 2 arm node drives nothing with the {sc.arm.backend} arm backend: "
                             "set FATHOM_ARM_BACKEND=ros2 (or arm.backend: ros2 in the scenario)")
        return ["--valve-pose", " ".join(map(str, sc.scene.robot_valve))], sc.ros2.env(sc.arm.backend)
    if service == "ros2":  # the ROS 2 services (the MCAP recorder, the face): the scenario's ros2 section
        return [], sc.ros2.env(sc.arm.backend)
    raise ValueError(f"no scenario settings for service {service!r} "
                     "(expected registry, link, arm, engine, operator, console or ros2)")


def command(argv: list[str], environ: dict[str, str]) -> tuple[list[str], dict[str, str]]:
    if not argv:
        raise ValueError("usage: scenario_exec.py [--print] SERVICE [FLAGS...]")
    from fathom.scenario import load_scenario

    service, given = argv[0], argv[1:]
    ref = environ.get("FATHOM_SCENARIO") or DEFAULT_SCENARIO
    sc = load_scenario(ref)
    backend = environ.get("FATHOM_ARM_BACKEND") or None
    if backend is not None:
        if backend not in BACKENDS:
            raise ValueError(f"FATHOM_ARM_BACKEND is {backend!r}: expected {' or '.join(BACKENDS)}")
        sc = sc.with_ros2(backend=backend)  # as `fathom up --arm-backend`
    if service == "ros2" and given[:1] == ["arm-node"]:  # `fathom ros2 arm-node`: its flags after the part
        flags, env = scenario_flags("ros2-arm-node", sc, ref)
        cmd = ["fathom", "ros2", "arm-node", *flags, *given[1:]]
    else:
        flags, env = scenario_flags(service, sc, ref)
        cmd = ["fathom", service, *flags, *given]
    return cmd, {**env, **{k: v for k, v in environ.items() if k in env}}


SERVICE_USER = "fathom"


def drop_root(nice: str | None) -> None:
    """As root: the nice value asked for (needs CAP_SYS_NICE), then the service user's ids."""
    if os.geteuid() != 0:
        return
    if nice:
        try:
            os.setpriority(os.PRIO_PROCESS, 0, int(nice))
            print(f"scenario_exec: nice {int(nice)}", flush=True)
        except (OSError, ValueError) as exc:
            print(f"scenario_exec: cannot set nice {nice} ({exc}); running at the default priority", flush=True)
    import pwd

    user = pwd.getpwnam(SERVICE_USER)
    keep = os.environ.get("FATHOM_EXEC_KEEP_SYS_NICE") == "1"
    libc = ctypes.CDLL(None, use_errno=True) if keep else None
    if keep:
        keep = libc.prctl(PR_SET_KEEPCAPS, 1, 0, 0, 0) == 0  # permitted caps survive the setuid
    os.setgroups([])
    os.setgid(user.pw_gid)
    os.setuid(user.pw_uid)
    os.environ["HOME"] = user.pw_dir
    if keep:
        try:
            _ambient_sys_nice(libc)
            print("scenario_exec: CAP_SYS_NICE kept for the service (SCHED_FIFO allowed)", flush=True)
        except OSError as exc:
            print(f"scenario_exec: cannot keep CAP_SYS_NICE ({exc}); no SCHED_FIFO for the service", flush=True)


PR_SET_KEEPCAPS, PR_CAP_AMBIENT, PR_CAP_AMBIENT_RAISE = 8, 47, 2
CAP_SYS_NICE = 23
_LINUX_CAPABILITY_VERSION_3 = 0x20080522


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32), ("inheritable", ctypes.c_uint32)]


def _ambient_sys_nice(libc) -> None:
    """After the setuid (with KEEPCAPS): CAP_SYS_NICE alone in the permitted, effective and
    inheritable sets, then raised as ambient, so the exec'd unprivileged service holds it."""
    bit = 1 << CAP_SYS_NICE
    data = (_CapData * 2)(_CapData(bit, bit, bit), _CapData(0, 0, 0))
    if libc.capset(ctypes.byref(_CapHeader(_LINUX_CAPABILITY_VERSION_3, 0)), data) != 0:
        raise OSError(ctypes.get_errno(), "capset: " + os.strerror(ctypes.get_errno()))
    if libc.prctl(PR_CAP_AMBIENT, PR_CAP_AMBIENT_RAISE, CAP_SYS_NICE, 0, 0) != 0:
        raise OSError(ctypes.get_errno(), "prctl(PR_CAP_AMBIENT_RAISE): " + os.strerror(ctypes.get_errno()))


def main(argv: list[str]) -> int:
    show = bool(argv) and argv[0] == "--print"
    if show:
        argv = argv[1:]
    try:
        cmd, env = command(argv, dict(os.environ))
    except (ValueError, OSError) as exc:
        print(f"scenario_exec: {exc}", file=sys.stderr)
        return 2
    if show:
        print(" ".join([*(f"{k}={shlex.quote(v)}" for k, v in env.items()), shlex.join(cmd)]))
        return 0
    print(f"scenario_exec: {os.environ.get('FATHOM_SCENARIO') or DEFAULT_SCENARIO}: {shlex.join(cmd)}", flush=True)
    os.environ.update(env)
    drop_root(os.environ.get("FATHOM_EXEC_NICE"))
    os.execvp(cmd[0], cmd)
    return 127  # not reached


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
