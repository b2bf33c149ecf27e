"""``fathom up [SCENARIO]``: the whole system as local processes on loopback, in real time.

Two routers (onshore, offshore), the registry (seeded with the example model when empty), the
link with the scenario's profile, the arm, the engine and the operator, each its own process
(:mod:`fathom.launch`). This process only supervises: it cuts the link through its control API
when the scenario says so, watches progress (mode, link, distance to the handle, valve), stops
everything (also on Ctrl-C) and writes ``runs/<id>/``: result.json, the link accounting and its
bandwidth report, and the service logs.
"""

from __future__ import annotations

import contextlib
import json
import signal
import threading
import time
import uuid
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from fathom.bus import free_port, open_session
from fathom.launch import Deployment, ServiceSpec
from fathom.runner.result import ScenarioResult, bandwidth_by_mode, summarize_bandwidth
from fathom.scenario import Scenario
from fathom.services.arm import scene
from fathom.tphsmm import quaternion as quat
from fathom.wire import keys
from fathom.wire.auth import Verifier, write_key_file
from fathom.wire.codec import decode
from fathom.wire.messages import ArmState, EngineStatus, OperatorState


def new_run_dir(scenario: Scenario, base: Path) -> Path:
    stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
    run = Path(base) / f"{stamp}-{scenario.name}"
    n = 1
    while run.exists():
        n += 1
        run = Path(base) / f"{stamp}-{scenario.name}-{n}"
    run.mkdir(parents=True)
    return run


class _Watch:
    """What the supervisor sees: arm states offshore, engine status and operator start onshore."""

    def __init__(self, key: bytes):
        self.verifier = Verifier(key)
        self.lock = threading.Lock()
        self.arm: ArmState | None = None
        self.grasp: tuple[float, np.ndarray] | None = None
        self.status: EngineStatus | None = None
        self.modes: list[tuple[float, str, str]] = []
        self.operator_start: float | None = None
        self.done_at: float | None = None

    def on_arm(self, sample) -> None:
        msg = decode(sample.payload.to_bytes(), ArmState)
        now = time.monotonic()
        with self.lock:
            self.arm = msg
            if msg.grasped and self.grasp is None:
                self.grasp = (now, np.asarray(msg.tool_pose))

    def on_status(self, sample) -> None:
        att = sample.attachment
        payload = sample.payload.to_bytes()
        if not self.verifier.verify(str(sample.key_expr), payload, None if att is None else att.to_bytes(), time.time()):
            return
        msg = decode(payload, EngineStatus)
        with self.lock:
            if self.status is None or self.status.mode != msg.mode:
                self.modes.append((time.monotonic(), msg.mode, msg.link_health))
            self.status = msg

    def on_operator(self, sample) -> None:
        if self.operator_start is None:
            decode(sample.payload.to_bytes(), OperatorState)
            self.operator_start = time.monotonic()


class Supervisor:
    """Watches a running deployment through both islands and judges the scenario.

    Used by ``fathom up`` (after launching the processes) and by ``fathom watch`` (compose's
    one-shot judge). Cuts the link through its control API as the scenario schedules.
    """

    def __init__(self, scenario: Scenario, onshore: str, offshore: str, key: bytes, progress=print,
                 run_start: float | None = None):
        self.sc = scenario
        # The run's one clock ("run time", the recording's run_time timeline): seconds since
        # run_start (epoch s; env FATHOM_RUN_START, else now), kept here as a monotonic instant.
        self.run_start_epoch = run_start_epoch(run_start)
        self.origin = time.monotonic() - (time.time() - self.run_start_epoch)
        self.on, self.off, self.key = onshore, offshore, key
        self.progress = progress
        self.watch = _Watch(key)
        self.link_stats: dict = {}
        self.link_state = "up"  # the link's own word for its state (its control API), as `fathom sim` prints it
        self.link_changes: list[tuple[float, str]] = []  # (monotonic, state) on each change
        self._stack = contextlib.ExitStack()
        self.onshore = self.offshore = None

    def attach(self, timeout_s: float = 30.0) -> "Supervisor":
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                self.onshore = self._stack.enter_context(open_session(self.on))
                self.offshore = self._stack.enter_context(open_session(self.off))
                break
            except ConnectionError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
        w = self.watch
        self.offshore.declare_subscriber(keys.ARM_STATE, w.on_arm)
        self.offshore.declare_subscriber(keys.ENGINE_STATUS, w.on_status)  # offshore: a cut hides it onshore
        self.onshore.declare_subscriber(keys.OPERATOR_STATE, w.on_operator)
        return self

    def close(self) -> None:
        self._stack.close()

    def __enter__(self) -> "Supervisor":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def run(self, stop: threading.Event, dead=lambda: []) -> str:
        """Until success, the time limit, a dead service or ``stop``: the reason it ended."""
        sc, watch = self.sc, self.watch
        cuts = None
        next_print = 0.0
        next_link_poll = 0.0
        start_wait = time.monotonic()
        reason = "interrupted"
        while not stop.is_set():
            now = time.monotonic()
            gone = dead()
            if gone:
                reason = f"service exited: {', '.join(gone)}"
                break
            t0 = watch.operator_start
            if t0 is None and now - start_wait > 120.0:
                reason = "the operator never started"
                break
            if t0 is not None and cuts is None:
                cuts = _cut_plan(sc, t0)
            while cuts and now >= cuts[0][0]:
                _, duration = cuts.pop(0)
                try:
                    reply = _control(self.onshore, self.key, "cut", duration_s=duration)
                    self._link_state(reply.get("state", "cut"), time.monotonic(),
                                     "" if duration is None else f" for {duration:g} s")
                except Exception as exc:
                    self.progress(f"[up] t={now - self.origin:5.1f}s link cut refused: {exc}")
            if now >= next_link_poll:  # the link's own state (a profile's outages too), as it changes
                next_link_poll = now + 0.25
                try:
                    self._link_state(_control(self.onshore, self.key, "state", timeout_s=0.5).get("state", "?"), now)
                except Exception:
                    pass  # the link not answering is seen as a dead service
            with watch.lock:
                arm, status = watch.arm, watch.status
            if arm is not None and np.degrees(arm.valve_angle) >= sc.success.turn_deg and watch.done_at is None:
                watch.done_at = now
            if watch.done_at is not None and now > watch.done_at + 0.5:
                reason = "valve turned"
                break
            if t0 is not None and now > t0 + sc.time_limit_s:
                reason = f"time limit {sc.time_limit_s:g} s"
                break
            if now >= next_print and arm is not None:
                next_print = now + 1.0
                dist = np.linalg.norm(np.asarray(arm.tool_pose[:3]) - scene.grasp_pose(sc.scene.robot_valve)[:3])
                mode = status.mode if status else "?"
                self.progress(f"[up] t={now - self.origin:5.1f}s mode={mode:<10} link={self.link_state:<6} to-handle={dist:.3f} m valve={np.degrees(arm.valve_angle):5.1f} deg")
            time.sleep(0.05)
        try:  # the accounting, asked of the link (compose: its files are in its container)
            reply = _control(self.onshore, self.key, "stats")
            self.link_stats = reply.get("stats", reply)
        except Exception:
            self.link_stats = {}
        return reason

    def _link_state(self, state: str, now: float, detail: str = "") -> None:
        """Print the link's state the moment it changes (run time, the link's own word)."""
        if state == self.link_state:
            return
        self.link_state = state
        self.link_changes.append((now, state))
        self.progress(f"[up] t={now - self.origin:5.1f}s link={state}{detail}")

    def finish(self, reason: str, out_dir: Path, wall: float, stats_file: Path | None = None, runner: str = "up") -> ScenarioResult:
        stats = self.link_stats
        if stats_file is not None and stats_file.exists():
            try:
                doc = json.loads(stats_file.read_text())
                stats = doc if "directions" in doc else doc.get("body", stats)
            except (ValueError, AttributeError):
                pass
        elif stats and "directions" in stats:
            stats_file = Path(out_dir) / "link_stats.json"
            stats_file.write_text(json.dumps(stats, indent=1))
        result = _result(self.sc, self.watch, reason, stats, wall, self.origin, self.run_start_epoch, self.link_changes)
        result.runner = runner
        result.write(Path(out_dir) / "result.json")
        if stats_file is not None and stats_file.exists():
            from fathom.services.link.report import bandwidth_report

            try:
                bandwidth_report(stats_file, out_dir)
            except Exception as exc:  # a report is a convenience: the run's verdict stands
                self.progress(f"[up] bandwidth report failed: {exc}")
        return result


def preflight(sc: Scenario) -> None:
    """What would otherwise fail only once the services run, checked before anything starts:
    the config file (FATHOM_CONFIG) and environment for every service's settings, the link
    profile and the model file the scenario names. Raises ValueError / FileNotFoundError with
    one line that says what is wrong (the CLI prints it and exits 2; no run folder is made)."""
    from fathom.config import load_settings
    from fathom.services.arm.settings import ArmSettings
    from fathom.services.engine.settings import EngineSettings
    from fathom.services.link.profile import load_profile
    from fathom.services.link.service import LinkSettings
    from fathom.services.operator.settings import OperatorSettings
    from fathom.services.registry.settings import RegistrySettings

    for cls in (RegistrySettings, LinkSettings, ArmSettings, EngineSettings, OperatorSettings):
        load_settings(cls)
    load_profile(sc.path(sc.link.profile))
    model = sc.path(sc.model)
    if not model.is_file():
        raise FileNotFoundError(f"scenario {sc.name}: model file not found: {model}")


def run_up(scenario: Scenario, *, runs_dir: Path = Path("runs"), registry_dir: Path = Path("var") / "registry",
           progress=print, ready_timeout_s: float = 60.0) -> tuple[ScenarioResult, Path]:
    sc = scenario
    preflight(sc)
    t_wall = time.perf_counter()
    run_start = time.time()  # the run clock's zero: progress, result.json, recording, bandwidth report
    run = new_run_dir(sc, runs_dir)
    key_file = write_key_file(run / "link.key")
    key = key_file.read_text().strip().encode()
    ports = {"onshore": free_port(), "offshore": free_port()}
    on, off = (f"tcp/127.0.0.1:{ports[i]}" for i in ("onshore", "offshore"))
    env = {"FATHOM_AUTH_KEY_FILE": str(key_file), "FATHOM_RUN_DIR": str(run), "MUJOCO_GL": "egl",
           # one Rerun recording for the run: every service's part shares id and start (fathom.telemetry)
           "FATHOM_RECORDING_ID": str(uuid.uuid4()), "FATHOM_RUN_START": repr(run_start)}
    direct = sc.operator.mode == "direct"
    specs = [
        ServiceSpec("router-onshore", ["router", "--listen", on], ready_port=ports["onshore"]),
        ServiceSpec("router-offshore", ["router", "--listen", off], ready_port=ports["offshore"]),
        ServiceSpec("registry", ["registry", "--router", on, "--store", str(registry_dir), "--seed-from", str(sc.path(sc.model))],
                    ready_line="fathom registry ready"),
        ServiceSpec("link", ["link", "--onshore", on, "--offshore", off, "--profile", str(sc.path(sc.link.profile)),
                             "--seed", str(sc.link.seed), "--run-dir", str(run), "--stats-file", str(run / "link_stats.json")],
                    ready_line="fathom link:", settle_s=0.5),
        ServiceSpec("arm", ["arm", "--router", off, "--valve-pose", " ".join(map(str, sc.scene.robot_valve)),
                            "--frame-noise", str(sc.scene.perception_noise_m), "--camera-rate", "25" if direct else "0",
                            "--stats-file", str(run / "arm_stats.json")], settle_s=0.5),
        ServiceSpec("engine", ["engine", "--router", off, "--cache-dir", str(run / "engine-cache"),
                               "--restore-policy", sc.engine.restore_policy], ready_line="fathom engine ready",
                    env={"FATHOM_ENGINE_OPERATOR_TIMEOUT_S": str(sc.engine.operator_timeout_s)}),
        ServiceSpec("operator", ["operator", "--router", on, "--scenario", str(_scenario_file(sc, run))],
                    ready_line="fathom operator ready"),
    ]
    stop = threading.Event()
    previous = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
    reason = "interrupted"
    sup = Supervisor(sc, on, off, key, progress, run_start=run_start)
    try:
        with Deployment(run, env) as dep, sup:
            for spec in specs:
                if stop.is_set():
                    break
                progress(f"[up] starting {spec.name}")
                try:
                    dep.start(spec, timeout=ready_timeout_s)
                except RuntimeError as exc:  # its log's tail says why: into the verdict, not a traceback
                    reason = f"{spec.name} failed to start: {_last_error_line(str(exc))}"
                    progress(f"[up] {reason} (log: {run / 'logs' / (spec.name + '.log')})")
                    break
                if spec.name == "router-offshore":  # both islands up: the supervisor watches them
                    sup.attach()
            if not stop.is_set() and reason == "interrupted":  # every service started
                reason = sup.run(stop, dead=lambda: [r.spec.name for r in dep.running if not r.alive and r.spec.name != "operator"])
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
    try:  # the services' parts (run/rerun/*.rrd) -> run/recording.rrd, for `fathom view RUN`
        from fathom.telemetry import merge_run

        merge_run(run)
    except ValueError as exc:
        progress(f"[up] recording merge failed: {exc}")
    result = sup.finish(reason, run, time.perf_counter() - t_wall, stats_file=run / "link_stats.json")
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


def _cut_plan(sc: Scenario, t0: float) -> list[tuple[float, float | None]]:
    start = t0  # the operator's first state: where the scenario's clock starts
    plan = [(start + o.start_s, o.duration_s) for o in sc.link.outages]
    if sc.link.cut_at_fraction is not None:
        from fathom.services.operator.script import TaskScript

        nominal = TaskScript(sc.scene.operator_valve, seed=sc.operator.seed, speed=sc.operator.speed,
                             hesitations=sc.operator.hesitations).duration_s
        plan.append((start + sc.link.cut_at_fraction * nominal, None))
    return sorted(plan, key=lambda c: c[0])


def _control(session, key: bytes, op: str, timeout_s: float = 5.0, **args) -> dict:
    from fathom.services.link.control import request_link

    return request_link(session, op, key=key, timeout_s=timeout_s, **args)


def run_start_epoch(given: float | None = None) -> float:
    """The run's start instant (epoch s): ``given``, else env FATHOM_RUN_START, else now."""
    import os

    if given is not None:
        return float(given)
    env = os.environ.get("FATHOM_RUN_START")
    try:
        return float(env) if env else time.time()
    except ValueError:
        raise ValueError(f"FATHOM_RUN_START must be seconds since the epoch, got {env!r}") from None


def _result(sc: Scenario, watch: _Watch, reason: str, link_stats: dict, wall: float, origin: float,
            origin_epoch: float, link_changes=()) -> ScenarioResult:
    """The verdict, every time on the run clock (seconds since ``origin``, a monotonic instant)."""
    t0 = watch.operator_start
    arm = watch.arm
    angle = float(np.degrees(arm.valve_angle)) if arm is not None else 0.0
    success = reason == "valve turned"
    grasp_err = (None, None)
    if watch.grasp is not None:
        handle = scene.grasp_pose(sc.scene.robot_valve)
        pose = watch.grasp[1]
        grasp_err = (float(np.linalg.norm(pose[:3] - handle[:3])), float(np.degrees(quat.angle_between(pose[3:], handle[3:]))))
    modes = [(t - origin, m, why) for t, m, why in watch.modes]
    autonomous = any(m == "autonomous" for _, m, _ in modes)
    if success and sc.success.require_autonomous and not autonomous:
        success, reason = False, "finished without the autonomous mode the scenario asks for"
    if success and grasp_err[0] is not None and (grasp_err[0] > sc.success.pos_tol_m or grasp_err[1] > sc.success.rot_tol_deg):
        success, reason = False, f"grasped {grasp_err[0]*100:.1f} cm / {grasp_err[1]:.1f} deg off the handle"
    return ScenarioResult(
        scenario=sc.name, runner="up", success=success, reason=reason,
        time_to_complete_s=None if watch.done_at is None or t0 is None else watch.done_at - t0,
        grasp_time_s=None if watch.grasp is None or t0 is None else watch.grasp[0] - t0,
        grasp_pos_error_m=grasp_err[0], grasp_rot_error_deg=grasp_err[1], valve_angle_deg=angle,
        modes=modes, autonomous=autonomous, bandwidth=summarize_bandwidth(link_stats) if link_stats else {},
        # the link's delivery timeline (1 s bins, its monotonic clock: the watcher's too) split
        # where the watcher saw the engine change mode
        bandwidth_by_mode=bandwidth_by_mode(link_stats, [(t, m) for t, m, _ in watch.modes]) if link_stats else {},
        wall_s=wall, sim_s=wall, seed=sc.operator.seed,
        operator_start_s=None if t0 is None else t0 - origin,
        link_states=[(t - origin, state) for t, state in link_changes],
        link_start_s=float(link_stats["t_start"]) - origin if link_stats and "t_start" in link_stats else None,
        time_origin={"timeline": "run_time", "epoch_s": origin_epoch, "monotonic_s": origin},
    )
