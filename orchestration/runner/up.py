"""``fathom up [SCENARIO]``: the whole system as local processes on loopback, in real time.

Two routers (onshore, offshore), the registry (seeded with the example model when empty), the
link with the scenario's profile, the arm, the engine and the operator, each its own process
(:mod:`fathom.launch`). This process only supervises: it cuts the link through its control API
when the scenario says so, watches progress (mode, link, distance to the handle, valve), stops
everything (also on Ctrl-C) and writes ``runs/<id>/``: result.json, the link accounting and its
bandwidth report, and the service logs.
"""

from __future__ import annotations

import json
import signal
import threading
import time
import uuid
from datetime import datetime, timezone
from pathlib import Path

from fathom.bus import free_port
from fathom.bus.access import ENV_CREDENTIALS, ENV_USER, write_credentials
from fathom.launch import Deployment, ServiceSpec, StartFailed
from fathom.orchestration.runner.judge import Supervisor
from fathom.orchestration.runner.result import ScenarioResult
from fathom.scenario import Scenario
from fathom.signals import StopOnSignal
from fathom.telemetry import Telemetry
from fathom.wire.auth import write_key_file


def new_run_dir(scenario: Scenario, base: Path) -> Path:
    stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
    run = Path(base) / f"{stamp}-{scenario.name}"
    n = 1
    while run.exists():
        n += 1
        run = Path(base) / f"{stamp}-{scenario.name}-{n}"
    run.mkdir(parents=True)
    return run


def _kill_at(dep: Deployment, sup: "Supervisor", plan: list[tuple], stop: threading.Event, progress) -> None:
    """Chaos: SIGKILL each named service ``t`` seconds after the operator's first state; an
    entry ``(t, name, pause_s)`` instead stops it (SIGSTOP) for ``pause_s`` and lets it go on
    (SIGCONT): a process that hangs, and whatever it publishes falls silent."""
    import os

    while sup.watch.operator_start is None and not stop.wait(0.05):
        pass
    for t, name, *pause in sorted(plan):
        if stop.wait(max(0.0, sup.watch.operator_start + t - time.monotonic())):
            return
        try:
            run = dep.get(name)
            if pause:
                os.killpg(run.proc.pid, signal.SIGSTOP)
                progress(f"[up] chaos: stopped {name} (SIGSTOP) at t={t:.2f} s for {pause[0]:g} s")
                stop.wait(pause[0])
                os.killpg(run.proc.pid, signal.SIGCONT)
                progress(f"[up] chaos: {name} goes on (SIGCONT)")
            else:
                os.killpg(run.proc.pid, signal.SIGKILL)
                progress(f"[up] chaos: killed {name} (SIGKILL) at t={t:.2f} s")
        except (KeyError, ProcessLookupError) as exc:
            progress(f"[up] chaos: could not kill {name}: {exc}")


def preflight(sc: Scenario) -> None:
    """What would otherwise fail only once the services run, checked before anything starts:
    the config file (FATHOM_CONFIG) and environment for every service's settings, the link
    profile and the model file the scenario names. Raises ValueError / FileNotFoundError with
    one line that says what is wrong (the CLI prints it and exits 2; no run folder is made)."""
    from fathom.config import load_settings
    from fathom.services.arm.settings import ArmSettings
    from fathom.services.engine.settings import EngineSettings
    from fathom.services.link.profile import load_profile
    from fathom.services.link.settings import LinkSettings
    from fathom.services.operator.settings import OperatorSettings
    from fathom.services.registry.settings import RegistrySettings

    for cls in (RegistrySettings, LinkSettings, ArmSettings, EngineSettings, OperatorSettings):
        load_settings(cls)
    load_profile(sc.path(sc.link.profile))
    model = sc.path(sc.model)
    if not model.is_file():
        raise FileNotFoundError(f"scenario {sc.name}: model file not found: {model}")


def preflight_registry(registry_dir: Path) -> None:
    """The registry store this run serves: where it holds the engine's or the operator's task
    already (the scenario's model then only seeds other stores), it must have the version they
    fetch (``model_ref``, alias ``active`` by default). Said here, before anything starts, with
    the aliases it has and the command that fixes it, instead of at the operator's start."""
    from fathom.config import load_settings
    from fathom.registry.errors import NotFoundError
    from fathom.services.engine.settings import EngineSettings
    from fathom.services.operator.settings import OperatorSettings
    from fathom.services.registry.store import DB_NAME, Store

    if not (Path(registry_dir) / DB_NAME).is_file():
        return  # a new store: the registry seeds it from the scenario's model
    with Store(registry_dir) as store:
        held = set(store.tasks())
        for cls in (EngineSettings, OperatorSettings):
            s = load_settings(cls)
            if s.task in held:
                try:
                    store.resolve(s.task, s.model_ref)
                except NotFoundError as exc:
                    raise ValueError(f"registry store {registry_dir}: {exc}") from None


def run_up(scenario: Scenario, *, runs_dir: Path = Path("runs"), registry_dir: Path = Path("var") / "registry",
           progress=print, ready_timeout_s: float = 60.0, operator: str = "script",
           console_port: int | None = None,
           kill_plan: list[tuple] | None = None) -> tuple[ScenarioResult, Path]:
    """``kill_plan``: (seconds after the operator's start, service) to SIGKILL, or (seconds,
    service, pause s) to SIGSTOP for that long (chaos tests)."""
    sc = scenario
    preflight(sc)
    preflight_registry(registry_dir)
    t_wall = time.perf_counter()
    run_start = time.time()  # the run clock's zero: progress, result.json, recording, bandwidth report
    run = new_run_dir(sc, runs_dir)
    key_file = write_key_file(run / "link.key")
    key = key_file.read_text().strip().encode()
    # Zenoh users of this deployment: the routers admit only them (fathom.bus.access)
    credentials = write_credentials(run / "zenoh-users.txt")
    ports = {"onshore": free_port(), "offshore": free_port()}
    on, off = (f"tcp/127.0.0.1:{ports[i]}" for i in ("onshore", "offshore"))
    env = {"FATHOM_AUTH_KEY_FILE": str(key_file), "FATHOM_RUN_DIR": str(run), "MUJOCO_GL": "egl",
           ENV_CREDENTIALS: str(credentials),
           # one Rerun recording for the run: every service's part shares id and start (fathom.telemetry)
           "FATHOM_RECORDING_ID": str(uuid.uuid4()), "FATHOM_RUN_START": repr(run_start)}
    # where a console attaches to this deployment (`fathom console --run RUN`: key and credentials beside it)
    (run / "deployment.json").write_text(json.dumps({"onshore": on, "offshore": off, "operator": operator,
                                                     "scenario": str(_scenario_file(sc, run))}, indent=1))
    direct = sc.operator.mode == "direct"
    specs = [
        ServiceSpec("router-onshore", ["router", "--listen", on, "--island", "onshore"], ready_port=ports["onshore"]),
        ServiceSpec("router-offshore", ["router", "--listen", off, "--island", "offshore"], ready_port=ports["offshore"]),
        # each starts once what it needs is ready (compose.yaml's depends_on: the same graph)
        ServiceSpec("registry", ["registry", "--router", on, "--store", str(registry_dir), "--seed-from", str(sc.path(sc.model))],
                    ready_line="fathom registry ready", needs=("router-onshore",)),
        ServiceSpec("link", ["link", "--onshore", on, "--offshore", off, "--profile", str(sc.path(sc.link.profile)),
                             "--seed", str(sc.link.seed), "--run-dir", str(run), "--stats-file", str(run / "link_stats.json")],
                    ready_line="fathom link:", settle_s=0.5, needs=("router-onshore", "router-offshore")),
        ServiceSpec("arm", ["arm", "--router", off, "--valve-pose", " ".join(map(str, sc.scene.robot_valve)),
                            "--state-file", str(run / "arm_world.npz"),  # a restarted arm finds the world where it was
                            "--frame-noise", str(sc.scene.perception_noise_m), "--camera-rate", "25" if direct else "0",
                            "--stats-file", str(run / "arm_stats.json")], settle_s=0.5,
                    env=sc.arm_downlink_env(direct, person=operator != "script"), needs=("router-offshore",)),
        ServiceSpec("engine", ["engine", "--router", off, "--cache-dir", str(run / "engine-cache"),
                               "--restore-policy", sc.engine.restore_policy], ready_line="fathom engine ready",
                    needs=("registry", "link", "arm"),
                    env={"FATHOM_ENGINE_OPERATOR_TIMEOUT_S": str(sc.engine.operator_timeout_s),
                         "FATHOM_ENGINE_REACH_CHECK": str(sc.engine.reach_check).lower()}),
        ServiceSpec("operator", ["operator", "--router", on, "--scenario", str(_scenario_file(sc, run))],
                    ready_line="fathom operator ready", needs=("registry", "engine", "mcap")),
    ]
    ros2_env = sc.ros2.env(sc.arm.backend)
    if sc.arm.backend == "ros2":  # the engine drives the arm through ROS 2; the MuJoCo arm is a ROS 2 node ("robot")
        i = next(n for n, spec in enumerate(specs) if spec.name == "arm")
        arm = specs[i]
        specs[i:i + 1] = [
            ServiceSpec("robot", ["ros2", "arm-node", "--router", off, "--valve-pose", " ".join(map(str, sc.scene.robot_valve))],
                        ready_line="fathom ros2 arm-node ready", env=dict(ros2_env), needs=("router-offshore",)),
            ServiceSpec("arm", [*arm.args, "--backend", "ros2"], ready_line="fathom arm ready", env={**arm.env, **ros2_env},
                        needs=("router-offshore", "robot")),
        ]
    # run.mcap: the run's ROS 2 messages, written while it runs (a watcher on both islands)
    specs.insert(len(specs) - 1, ServiceSpec("mcap", ["ros2", "record", "--onshore", on, "--router", off,
                                                      "--out", str(run / "run.mcap")], ready_line="fathom ros2 record ready",
                                             env=ros2_env, needs=("link",)))
    if sc.ros2.face:  # ROS 2 topics on the offshore island (docs/ros2.md); the user "ros2" at its router
        specs.insert(len(specs) - 1, ServiceSpec("ros2-face", ["ros2", "face", "--router", off], ready_line="fathom ros2 face ready",
                                 env=ros2_env, needs=("router-offshore",)))
    if operator == "console":  # a person in the browser instead of the scripted operator, no time limit
        from fathom.services.console.access import write_token_file

        port = console_port or free_port()
        # the page's token, one per run (a restarted console keeps it): only in the printed URL
        token = write_token_file(run / "console.token")
        specs[-1] = ServiceSpec("console", ["console", "--router", on, "--scenario", str(_scenario_file(sc, run)), "--port", str(port),
                                            "--token-file", str(run / "console.token"),
                                            "--stats-file", str(run / "console_stats.json")], ready_line="fathom console ready",
                                needs=specs[-1].needs)
        progress(f"[up] operator station: http://127.0.0.1:{port}/?token={token} (run folder {run})")
    elif operator == "none":  # the person attaches a console of their own; the judge waits for them
        specs.pop()
        progress(f"[up] no operator: attach a person with `fathom console --run {run}` (run folder {run})")
    stop = threading.Event()
    stopper = StopOnSignal(stop)
    reason = "interrupted"
    for spec in specs:  # each service logs in to its router as itself
        # (the console publishes what the operator would: it logs in as the operator)
        spec.env[ENV_USER] = ("router" if spec.name.startswith("router") else "operator" if spec.name == "console"
                              else "ros2" if spec.name == "ros2-face" else "watch" if spec.name == "mcap" else spec.name)
    # the supervisor's part of the recording opens at the first restart (none in a calm run)
    sup = Supervisor(sc, on, off, key, progress, time_limit=operator == "script", auth={"credentials": credentials, "user": "watch"},
                     open_recording=lambda: Telemetry.open("supervisor", run, env["FATHOM_RECORDING_ID"],
                                                           start_time=float(env["FATHOM_RUN_START"])),
                     run_start=run_start)
    by_name = {spec.name: spec for spec in specs}
    try:
        with Deployment(run, env) as dep, sup:
            islands = set()

            def on_ready(spec):
                if spec.name.startswith("router-"):
                    islands.add(spec.name)
                    if len(islands) == 2:  # both islands up: the supervisor watches them
                        sup.attach()

            try:
                dep.start_all(specs, timeout=ready_timeout_s, should_stop=stop.is_set,
                              on_start=lambda spec: progress(f"[up] starting {spec.name}"), on_ready=on_ready)
            except StartFailed as exc:  # its log's tail says why: into the verdict, not a traceback
                reason = f"{exc.name} failed to start: {_last_error_line(str(exc))}"
                progress(f"[up] {reason} (log: {run / 'logs' / (exc.name + '.log')})")
            if kill_plan and not stop.is_set():
                threading.Thread(target=_kill_at, args=(dep, sup, kill_plan, stop, progress), daemon=True).start()
            if not stop.is_set() and reason == "interrupted":  # every service started
                # supervision: a service that exits is restarted (with back-off), the operator
                # aside: it exits by itself when its script is over
                reason = sup.run(stop, dead=lambda: [(r.spec.name, r.proc.returncode) for r in dep.running
                                                     if not r.alive and r.spec.name != "operator"],
                                 restart=lambda name: dep.start(by_name[name], wait_ready=False))
        try:  # the services' parts (run/rerun/*.rrd) -> run/recording.rrd, for `fathom view RUN`
            from fathom.telemetry import merge_run

            merge_run(run)
        except ValueError as exc:
            progress(f"[up] recording merge failed: {exc}")
        result = sup.finish(reason, run, time.perf_counter() - t_wall, stats_file=run / "link_stats.json",
                            arm_stats_file=run / "arm_stats.json")
    finally:
        # only now: a SIGTERM or Ctrl-C while the run is being judged (its services stopped, the
        # recording merged, result.json written) would otherwise end the process without its verdict
        stopper.restore()
    return result, run


def _last_error_line(text: str) -> str:
    """The most telling line of a failed start's log tail (its last error, else its last line)."""
    lines = [ln.strip() for ln in text.splitlines()[1:] if ln.strip()]
    for ln in reversed(lines):
        if "error" in ln.lower():
            return ln
    return lines[-1] if lines else text.splitlines()[0]


def _scenario_file(sc: Scenario, run: Path) -> Path:
    path = run / "scenario.json"
    path.write_text(sc.model_dump_json(indent=2))
    return path
