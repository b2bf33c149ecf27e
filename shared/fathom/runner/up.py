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
from fathom.linkcode import decode_packet, is_stream_packet
from fathom.linkcode import decode_packet, is_stream_packet
from fathom.runner.result import ScenarioResult, bandwidth_by_mode, summarize_bandwidth
from fathom.scenario import ROOT, Scenario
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
            payload = sample.payload.to_bytes()
            if is_stream_packet(payload):
                decode_packet(payload)  # the coded stream's first packet (fathom.linkcode)
            else:
                decode(payload, OperatorState)
            self.operator_start = time.monotonic()


class Supervisor:
    """Watches a running deployment through both islands and judges the scenario.

    Used by ``fathom up`` (after launching the processes) and by ``fathom watch`` (compose's
    one-shot judge). Cuts the link through its control API as the scenario schedules.
    """

    def __init__(self, scenario: Scenario, onshore: str, offshore: str, key: bytes, progress=print):
        self.sc = scenario
        self.on, self.off, self.key = onshore, offshore, key
        self.progress = progress
        self.watch = _Watch(key)
        self.link_stats: dict = {}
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
                    _control(self.onshore, self.key, "cut", duration_s=duration)
                    self.progress(f"[up] link cut{'' if duration is None else f' for {duration:g} s'}")
                except Exception as exc:
                    self.progress(f"[up] link cut refused: {exc}")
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
                t_rel = 0.0 if t0 is None else now - t0
                mode = status.mode if status else "?"
                link = status.link_health if status else "?"
                self.progress(f"[up] t={t_rel:5.1f}s mode={mode:<10} link={link:<7} to-handle={dist:.3f} m valve={np.degrees(arm.valve_angle):5.1f} deg")
            time.sleep(0.05)
        try:  # the accounting, asked of the link (compose: its files are in its container)
            reply = _control(self.onshore, self.key, "stats")
            self.link_stats = reply.get("stats", reply)
        except Exception:
            self.link_stats = {}
        return reason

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
        result = _result(self.sc, self.watch, reason, stats, wall)
        result.link_coding = link_coding(Path(out_dir), self.sc.link.codec)
        result.runner = runner
        result.write(Path(out_dir) / "result.json")
        if stats_file is not None and stats_file.exists():
            from fathom.services.link.report import bandwidth_report

            try:
                bandwidth_report(stats_file, out_dir)
            except Exception as exc:  # a report is a convenience: the run's verdict stands
                self.progress(f"[up] bandwidth report failed: {exc}")
        return result


def run_up(scenario: Scenario, *, runs_dir: Path = ROOT / "runs", registry_dir: Path = ROOT / "var" / "registry",
           progress=print, ready_timeout_s: float = 60.0) -> tuple[ScenarioResult, Path]:
    sc = scenario
    t_wall = time.perf_counter()
    run = new_run_dir(sc, runs_dir)
    key_file = write_key_file(run / "link.key")
    key = key_file.read_text().strip().encode()
    ports = {"onshore": free_port(), "offshore": free_port()}
    on, off = (f"tcp/127.0.0.1:{ports[i]}" for i in ("onshore", "offshore"))
    env = {"FATHOM_AUTH_KEY_FILE": str(key_file), "FATHOM_RUN_DIR": str(run), "MUJOCO_GL": "egl",
           # one Rerun recording for the run: every service's part shares id and start (fathom.telemetry)
           "FATHOM_RECORDING_ID": str(uuid.uuid4()), "FATHOM_RUN_START": repr(time.time())}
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
    sup = Supervisor(sc, on, off, key, progress)
    try:
        with Deployment(run, env) as dep, sup:
            for spec in specs:
                if stop.is_set():
                    break
                progress(f"[up] starting {spec.name}")
                dep.start(spec, timeout=ready_timeout_s)
                if spec.name == "router-offshore":  # both islands up: the supervisor watches them
                    sup.attach()
            if not stop.is_set():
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


def link_coding(run: Path, codec: str) -> dict:
    """The operator stream's coding in a run, from what the operator sent (its true stream) and
    what the engine reconstructed (``operator_stream.json``, ``engine_stream.json``)."""
    from fathom.runner.result import reconstruction_error, stream_errors

    out: dict = {"codec": codec}
    try:
        sent = json.loads((run / "operator_stream.json").read_text())
        got = json.loads((run / "engine_stream.json").read_text())
    except (OSError, ValueError):
        return out
    out.update(samples=sent["samples"], packets=sent["packets"], keyframes=sent["keyframes"], hedges=sent["hedges"],
               payload_bytes=sent["payload_bytes"], packet_ratio=sent["packets"] / max(1, sent["samples"]),
               received=got["received"], missed=got["missed"], rejected=got["rejected"])
    out["reconstruction"] = reconstruction_error(stream_errors(sent["stream"], got["stream"]))
    return out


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


def _control(session, key: bytes, op: str, **args) -> dict:
    from fathom.services.link.control import request_link

    return request_link(session, op, key=key, **args)


def _result(sc: Scenario, watch: _Watch, reason: str, link_stats: dict, wall: float) -> ScenarioResult:
    t0 = watch.operator_start or 0.0
    arm = watch.arm
    angle = float(np.degrees(arm.valve_angle)) if arm is not None else 0.0
    success = reason == "valve turned"
    grasp_err = (None, None)
    if watch.grasp is not None:
        handle = scene.grasp_pose(sc.scene.robot_valve)
        pose = watch.grasp[1]
        grasp_err = (float(np.linalg.norm(pose[:3] - handle[:3])), float(np.degrees(quat.angle_between(pose[3:], handle[3:]))))
    modes = [(t - t0, m, why) for t, m, why in watch.modes]
    autonomous = any(m == "autonomous" for _, m, _ in modes)
    if success and sc.success.require_autonomous and not autonomous:
        success, reason = False, "finished without the autonomous mode the scenario asks for"
    if success and grasp_err[0] is not None and (grasp_err[0] > sc.success.pos_tol_m or grasp_err[1] > sc.success.rot_tol_deg):
        success, reason = False, f"grasped {grasp_err[0]*100:.1f} cm / {grasp_err[1]:.1f} deg off the handle"
    return ScenarioResult(
        scenario=sc.name, runner="up", success=success, reason=reason,
        time_to_complete_s=None if watch.done_at is None else watch.done_at - t0,
        grasp_time_s=None if watch.grasp is None else watch.grasp[0] - t0,
        grasp_pos_error_m=grasp_err[0], grasp_rot_error_deg=grasp_err[1], valve_angle_deg=angle,
        modes=modes, autonomous=autonomous, bandwidth=summarize_bandwidth(link_stats) if link_stats else {},
        # the link's delivery timeline (1 s bins, its monotonic clock: the watcher's too) split
        # where the watcher saw the engine change mode
        bandwidth_by_mode=bandwidth_by_mode(link_stats, [(t, m) for t, m, _ in watch.modes]) if link_stats else {},
        wall_s=wall, sim_s=wall, seed=sc.operator.seed,
    )
