"""The judge of a run of real processes (``fathom up``, ``fathom watch``, compose's judge):
:class:`Supervisor` watches the islands over Zenoh (modes, link, the arm, the operator, every
service's restarts), cuts the link when the scenario says so, and writes the verdict
(``result.json``) when the run ends.
"""

from __future__ import annotations

import contextlib
import json
import threading
import time
from pathlib import Path

import numpy as np
import zenoh

from fathom import scene
from fathom.bus import open_session
from fathom.bus.subscribe import sample_size
from fathom.linkcode import decode_packet, is_stream_packet
from fathom.orchestration.runner.result import ScenarioResult
from fathom.orchestration.runner.supervise import RestartPolicy
from fathom.orchestration.runner.up_result import display_coding, link_coding, loop_timing, watched_result
from fathom.scenario import Scenario
from fathom.telemetry import NullTelemetry
from fathom.wire import keys
from fathom.wire.auth import Verifier, sender_of
from fathom.wire.codec import decode
from fathom.wire.messages import ArmLoopTiming, ArmState, EngineStatus, OperatorState


# The stream whose signer names each watched service's process: a Signer draws its 4 B sender
# id at random when the process starts (fathom.wire.auth), so a new id on that stream is a new
# process, a restart, whether or not the judge sees processes (compose's does not).
BOOT_STREAMS = {keys.ARM_STATE: "arm", keys.ENGINE_STATUS: "engine", keys.OPERATOR_STATE: "operator",
                keys.LINK_STATS: "link"}
# every service whose restarts the judge tells apart on the wire: those with a boot stream, the
# registry by its liveliness token (REGISTRY_ALIVE/<id>), each router by its Zenoh id
RESTARTS_HEARD = frozenset(BOOT_STREAMS.values()) | {"registry", "router-onshore", "router-offshore"}
MAX_BOOTS = 64  # sender ids remembered per service (bounded: a run has a handful)
MAX_RESTARTS_SEEN = 256  # restarts kept for result.json, all services together (the rest counted)
# after the verdict, how long the judge waits for a restarted service's new process to be heard
RESTART_HEAR_WAIT_S = 10.0


def _zenoh_id(text: str) -> bytes:
    """A Zenoh id (hex text) as bytes, the form of a sender id."""
    try:
        return bytes.fromhex(text if len(text) % 2 == 0 else "0" + text)
    except ValueError:
        return text.encode()


class _Watch:
    """What the supervisor sees: arm states offshore, engine status and operator start onshore,
    and each service's restarts, from the sender ids of its authentic messages."""

    def __init__(self, key: bytes):
        self.verifier = Verifier(key, not_before=time.time())
        self.lock = threading.Lock()
        self.arm: ArmState | None = None
        self.grasp: tuple[float, np.ndarray] | None = None
        self.status: EngineStatus | None = None
        # for the failure's class (fathom.failure): the engine's reasons and reach verdicts as
        # heard, and the arm at 5 Hz; handle and joint limits are set by the supervisor
        self.reasons: list[tuple[float, str, str, str]] = []
        self.reach: list[tuple[float, str, float, float, str]] = []
        self.unreachable_heard: float | None = None
        self.arm_trace: list[tuple] = []
        self.handle: np.ndarray | None = None
        self.limits: tuple | None = None
        self.modes: list[tuple[float, str, str]] = []
        self.operator_start: float | None = None
        self.done_at: float | None = None
        # while a service is down (from its exit + 0.5 s to 1 s after its restart): the tool's
        # fastest speed, which should be a hold's (<= 5 cm/s)
        self.hold_from, self.hold_until = float("inf"), float("-inf")
        self.hold_speed_max: float | None = None
        self.loop: ArmLoopTiming | None = None  # the arm loop's timing, latest (1 Hz)
        self.last_seen: dict[str, float] = {}  # service -> when its stream was last heard
        # per service: its current process's sender id and when it was last heard (monotonic);
        # every id it has had; each restart seen: {service, heard_at (monotonic), silent_s, boot, sender}
        self.boot: dict[str, tuple[bytes, float]] = {}
        self.boots: dict[str, list[bytes]] = {}
        self.restarts_seen: list[dict] = []
        self.restarts_unkept = 0  # seen beyond MAX_RESTARTS_SEEN

    def _authentic(self, sample) -> bytes | None:
        """The payload of an authentic sample within its key's size bound, else None. On a
        service's boot stream (BOOT_STREAMS) its sender id is noted (:meth:`heard_from`)."""
        key_expr = str(sample.key_expr)
        if sample_size(sample) > keys.max_bytes(key_expr):
            return None
        att = sample.attachment
        att = None if att is None else att.to_bytes()
        payload = sample.payload.to_bytes()
        with self.lock:  # the Verifier's windows: one callback at a time
            ok = self.verifier.verify(key_expr, payload, att, time.time())
        if ok and key_expr in BOOT_STREAMS:
            self.heard_from(BOOT_STREAMS[key_expr], sender_of(att), time.monotonic())
        return payload if ok else None

    def heard_from(self, service: str, sender: bytes | None, now: float) -> dict | None:
        """An authentic message of ``service`` signed by ``sender`` at ``now`` (monotonic): the
        restart it shows (a sender id not seen before from that service), else None. An id
        heard before coming back (two processes signing at once) is no new restart."""
        if sender is None:
            return None
        with self.lock:
            current = self.boot.get(service)
            self.boot[service] = (sender, now)
            if current is None:
                self.boots[service] = [sender]
                return None
            if current[0] == sender:
                return None
            known = self.boots[service]
            if sender in known:
                return None
            known.append(sender)
            del known[:-MAX_BOOTS]
            seen = {"service": service, "heard_at": now, "silent_s": now - current[1], "boot": len(known), "sender": sender.hex()}
            if len(self.restarts_seen) < MAX_RESTARTS_SEEN:
                self.restarts_seen.append(seen)
            else:
                self.restarts_unkept += 1
            return seen

    def on_registry_token(self, sample) -> None:
        """The registry's liveliness token (REGISTRY_ALIVE/<session id>): a new id is a new
        process; a token gone marks when the old one went silent."""
        boot = _zenoh_id(str(sample.key_expr).rsplit("/", 1)[-1])
        if sample.kind == zenoh.SampleKind.PUT:
            self.heard_from("registry", boot, time.monotonic())
        else:
            self.went_silent("registry", boot, time.monotonic())

    def on_routers(self, island: str, router_ids: list, now: float) -> None:
        """The router ids this island's session is connected to now (polled): a router that
        comes back with a new id was restarted (its id is random per process)."""
        for rid in router_ids:
            self.heard_from(f"router-{island}", _zenoh_id(str(rid)), now)

    def went_silent(self, service: str, sender: bytes, now: float) -> None:
        """``service``'s process ``sender`` is gone at ``now``: its restart's silence counts from here."""
        with self.lock:
            current = self.boot.get(service)
            if current is not None and current[0] == sender:
                self.boot[service] = (sender, now)

    def on_link(self, sample) -> None:
        self._authentic(sample)  # the link's accounting (1 Hz): its sender id only

    def on_loop(self, sample) -> None:
        payload = self._authentic(sample)
        if payload is None:
            return
        msg = decode(payload, ArmLoopTiming)
        with self.lock:
            self.loop = msg

    def on_arm(self, sample) -> None:
        payload = self._authentic(sample)  # an unsigned ArmState must not end the task
        if payload is None:
            return
        msg = decode(payload, ArmState)
        now = time.monotonic()
        with self.lock:
            self.last_seen["arm"] = now
            self.arm = msg
            if self.hold_from <= now <= self.hold_until:  # a service is down: the arm should hold
                speed = float(np.linalg.norm(msg.tool_twist[:3]))
                self.hold_speed_max = max(self.hold_speed_max or 0.0, speed)
            if msg.grasped and self.grasp is None:
                self.grasp = (now, np.asarray(msg.tool_pose))
            if self.handle is not None and (not self.arm_trace or now - self.arm_trace[-1][0] >= 0.2):
                from fathom.failure import joint_margin

                margin = joint_margin(msg.q, *self.limits) if self.limits else (float("inf"), -1)
                self.arm_trace.append((now, float(np.linalg.norm(np.asarray(msg.tool_pose[:3]) - self.handle[:3])), bool(msg.grasped),
                                       float(np.degrees(msg.valve_angle)), *margin))

    def on_status(self, sample) -> None:
        payload = self._authentic(sample)
        if payload is None:
            return
        msg = decode(payload, EngineStatus)
        with self.lock:
            self.last_seen["engine"] = time.monotonic()
            now = time.monotonic()
            if self.status is None or self.status.mode != msg.mode:
                self.modes.append((now, msg.mode, msg.link_health))
            if not self.reasons or self.reasons[-1][1:] != (msg.mode, msg.reason, msg.reason_text):
                self.reasons.append((now, msg.mode, msg.reason, msg.reason_text))
            if not self.reach or self.reach[-1][1] != msg.reach:
                self.reach.append((now, msg.reach, msg.reach_miss_m, msg.reach_miss_rad, msg.reason_text))
            if msg.reach == "unreachable" and self.unreachable_heard is None:
                self.unreachable_heard = now
            self.status = msg

    def on_operator(self, sample) -> None:
        payload = self._authentic(sample)  # every sample: its sender id tells a restart
        if payload is None:
            return
        self.last_seen["operator"] = time.monotonic()
        if self.operator_start is None:
            if is_stream_packet(payload):
                decode_packet(payload)  # the coded stream's first packet (fathom.linkcode)
            else:
                decode(payload, OperatorState)
            self.operator_start = time.monotonic()


# the services whose death leaves the arm holding (the others' leave the engine driving it)
HOLDS_WHILE_DOWN = ("engine", "arm")


class Supervisor:
    """Watches a running deployment through both islands and judges the scenario.

    Used by ``fathom up`` (after launching the processes) and by ``fathom watch`` (compose's
    one-shot judge). Cuts the link through its control API as the scenario schedules.
    """

    def __init__(self, scenario: Scenario, onshore: str, offshore: str, key: bytes, progress=print, time_limit: bool = True,
                 auth: dict | None = None, open_recording=None, run_start: float | None = None):
        self.auth = auth or {}  # Zenoh login (fathom.bus.access); env FATHOM_ZENOH_* when not given
        self.sc = scenario
        self.time_limit = time_limit  # False with a person at the console: no deadline
        # The run's one clock ("run time", the recording's run_time timeline): seconds since
        # run_start (epoch s; env FATHOM_RUN_START, else now), kept here as a monotonic instant.
        self.run_start_epoch = run_start_epoch(run_start)
        self.origin = time.monotonic() - (time.time() - self.run_start_epoch)
        self.on, self.off, self.key = onshore, offshore, key
        self.progress = progress
        self.watch = _Watch(key)
        self.watch.handle = scene.grasp_pose(scenario.scene.robot_valve)
        try:
            from fathom.reach import ArmKinematics

            kin = ArmKinematics.from_mjcf()
            self.watch.limits = (kin.lower, kin.upper)
        except (ValueError, OSError, ImportError):
            self.watch.limits = None  # no joint margins in the failure's evidence
        self._named_silent: set[str] = set()  # silent services already named (silent_beyond)
        self.link_stats: dict = {}
        self.restarts: list = []
        self._restarts_said = 0  # restarts seen on the wire (watch.restarts_seen) already said
        self._tel = NullTelemetry()  # the supervisor's part of the run's recording (restarts)
        self._open_tel = open_recording  # opens it, at the first restart (None: never)
        self.link_state = "up"  # the link's own word for its state (its control API), as `fathom sim` prints it
        self.link_changes: list[tuple[float, str]] = []  # (monotonic, state) on each change
        self._stack = contextlib.ExitStack()
        self.onshore = self.offshore = None

    def attach(self, timeout_s: float = 30.0) -> "Supervisor":
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                self.onshore = self._stack.enter_context(open_session(self.on, **self.auth))
                self.offshore = self._stack.enter_context(open_session(self.off, **self.auth))
                break
            except ConnectionError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.5)
        w = self.watch
        self.offshore.declare_subscriber(keys.ARM_STATE, w.on_arm)
        self.offshore.declare_subscriber(keys.ARM_LOOP, w.on_loop)
        self.offshore.declare_subscriber(keys.ENGINE_STATUS, w.on_status)  # offshore: a cut hides it onshore
        self.onshore.declare_subscriber(keys.OPERATOR_STATE, w.on_operator)
        self.offshore.declare_subscriber(keys.LINK_STATS, w.on_link)  # the link's restarts (its sender id)
        self.onshore.liveliness().declare_subscriber(f"{keys.REGISTRY_ALIVE}/*", w.on_registry_token, history=True)
        self._poll_routers(time.monotonic())
        return self

    def _poll_routers(self, now: float) -> None:
        """Which routers the judge's two sessions are connected to (a restarted one has a new id)."""
        for island, session in (("onshore", self.onshore), ("offshore", self.offshore)):
            try:
                self.watch.on_routers(island, list(session.info.routers_zid()), now)
            except Exception:  # a session between routers: nothing to tell this time
                pass

    def close(self) -> None:
        self._stack.close()
        self._tel.close()

    def __enter__(self) -> "Supervisor":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # How long a service's stream may fall silent before the judge calls it stopped (compose's
    # judge sees no processes): the arm publishes its state at 200 Hz, the engine its status at
    # 2 Hz; the margins let a badly overloaded machine stall a process for a second or two.
    SILENCE_S = {"arm": 3.0, "engine": 4.0}

    def _quiet(self) -> dict[str, float]:
        """Seconds since each watched service's stream was last heard (those heard once)."""
        now = time.monotonic()
        with self.watch.lock:
            seen = dict(self.watch.last_seen)
        return {name: now - seen[name] for name in self.SILENCE_S if name in seen}

    def silent(self) -> list[str]:
        """Services whose stream was heard once and then stopped (dead, paused or stuck)."""
        return [f"{name} (silent for {q:.1f} s)" for name, q in self._quiet().items() if q > self.SILENCE_S[name]]

    # A judge that sees no processes (compose's) cannot tell a dead service from one Docker is
    # restarting: a restarted arm container took longer than its 3 s to publish again
    RESTART_GRACE_S = 30.0

    def silent_beyond(self, grace_s: float | None = None) -> list[str]:
        """``silent`` for such a judge: a service is named the moment it falls silent (a
        warning), and returned, ending the run, only once it has been silent for ``grace_s``."""
        grace = self.RESTART_GRACE_S if grace_s is None else grace_s
        gone = []
        for name, quiet in self._quiet().items():
            if quiet <= self.SILENCE_S[name]:
                self._named_silent.discard(name)  # back (restarted, or a stall passed)
                continue
            if name not in self._named_silent:
                self._named_silent.add(name)
                self.progress(f"[watch] WARNING {name} silent for {quiet:.1f} s (dead, paused or stuck): the run ends "
                              f"if it stays silent for {grace:g} s (a restarted service comes back)")
            if quiet > grace:
                gone.append(f"{name} (silent for {quiet:.1f} s)")
        return gone

    def run(self, stop: threading.Event, dead=lambda: [], restart=None, policy: RestartPolicy | None = None) -> str:
        """Until success, the time limit, ``stop``, or a dead service: the reason it ended.

        With ``restart`` (a function starting a service again by name) a service that exits is
        restarted under ``policy``'s back-off and the run goes on: the task decides success,
        not whether every process lived. A service given up on ends the run."""
        sc, watch = self.sc, self.watch
        cuts = None
        next_print = 0.0
        next_link_poll = next_router_poll = 0.0
        start_wait = time.monotonic()
        late_said = 0
        reason = "interrupted"
        policy = policy or RestartPolicy()
        while not stop.is_set():
            now = time.monotonic()
            gone = dead()
            if gone and restart is None:
                reason = f"service exited: {', '.join(g[0] if isinstance(g, tuple) else g for g in gone)}"
                break
            for name, code in gone:
                if name in policy._pending:
                    continue
                due = policy.exited(name, now, code)
                if due is None:
                    break
                self.progress(f"[up] {name} exited (code {code}): restarting in {due - now:.1f} s")
                if self._open_tel is not None and not self._tel.enabled:
                    self._tel, self._open_tel = self._open_tel(), None
                if name in HOLDS_WHILE_DOWN:
                    with watch.lock:
                        watch.hold_from, watch.hold_until = now + 0.5, float("inf")
                self._tel.text("supervisor/restarts", f"{name} exited with code {code}; restart in {due - now:.1f} s", level="WARN",
                               t=now - self.origin)  # when seen, not once the recording opened (seconds later)
            if policy.gave_up:
                reason = f"service kept failing: {', '.join(policy.gave_up)} (exited {policy.max_restarts} times)"
                break
            for name in policy.due(now):
                try:
                    restart(name)
                    self.progress(f"[up] {name} restarted")
                    if name in HOLDS_WHILE_DOWN:
                        with watch.lock:
                            watch.hold_until = now + 1.0
                    self._tel.text("supervisor/restarts", f"{name} restarted", level="WARN", t=now - self.origin)
                except Exception as exc:  # could not even start: counts as another exit
                    self.progress(f"[up] {name} restart failed: {exc}")
            self.restarts = policy.history
            if now >= next_router_poll:
                next_router_poll = now + 0.5
                self._poll_routers(now)
            self._say_restarts_seen(now)
            t0 = watch.operator_start
            if self.time_limit and t0 is None and now - start_wait > 120.0:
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
                # the verdict stands from done_at; a service restarted during the run and not
                # heard back yet is waited for a little, so that result.json says it came back
                if not self._unheard_restarts(policy) or now > watch.done_at + RESTART_HEAR_WAIT_S:
                    reason = "valve turned"
                    break
            if self.time_limit and t0 is not None and now > t0 + sc.time_limit_s:
                reason = f"time limit {sc.time_limit_s:g} s"
                break
            if now >= next_print and arm is not None:
                next_print = now + 1.0
                dist = np.linalg.norm(np.asarray(arm.tool_pose[:3]) - scene.grasp_pose(sc.scene.robot_valve)[:3])
                mode = status.mode if status else "?"
                self.progress(f"[up] t={now - self.origin:5.1f}s mode={mode:<10} link={self.link_state:<6} to-handle={dist:.3f} m valve={np.degrees(arm.valve_angle):5.1f} deg")
                loop = watch.loop
                if loop is not None and loop.late_steps > late_said:
                    self.progress(f"[up] WARNING arm loop missed deadlines: {loop.late_steps - late_said} more late step(s), "
                                  f"{loop.late_steps} of {loop.steps + loop.skipped} "
                                  f"({100.0 * loop.late_steps / max(1, loop.steps + loop.skipped):.2f} %), "
                                  f"max {loop.max_late_ms:.2f} ms late (loop {loop.priority})")
                    late_said = loop.late_steps
            time.sleep(0.05)
        return reason

    def _unheard_restarts(self, policy: RestartPolicy) -> set[str]:
        """The services restarted in this run (and told apart on the wire) with no new
        process heard since their last restart."""
        last = {}
        for r in policy.history:
            if r.service in RESTARTS_HEARD:
                last[r.service] = max(last.get(r.service, r.exited_at), r.exited_at)
        with self.watch.lock:
            heard = {r["service"] for r in self.watch.restarts_seen if r["heard_at"] > last.get(r["service"], float("inf"))}
        return set(last) - heard

    def _say_restarts_seen(self, now: float) -> None:
        """Each restart seen on the wire (a new sender id), once: a progress line and the
        recording's supervisor/restarts."""
        with self.watch.lock:
            new = self.watch.restarts_seen[self._restarts_said:]
        self._restarts_said += len(new)
        for r in new:
            line = (f"{r['service']} restarted: a new process (sender id {r['sender']}) heard at run time "
                    f"{r['heard_at'] - self.origin:.1f} s, silent for {r['silent_s']:.1f} s before")
            self.progress(f"[up] t={now - self.origin:5.1f}s {line}")
            if self._open_tel is not None and not self._tel.enabled:
                self._tel, self._open_tel = self._open_tel(), None
            # at the moment it was heard (opening the recording at the first restart takes seconds)
            self._tel.text("supervisor/restarts", line, level="WARN", t=r["heard_at"] - self.origin)

    def final_accounting(self, wait_s: float, stats_file: Path | None = None) -> dict:
        """The link's final accounting (with its timeline): asked with a "finish" request on
        either island, or read from ``stats_file`` once the link wrote it; tried for ``wait_s``
        (a paused or unplugged link may come back), then {}."""
        deadline = time.monotonic() + wait_s
        said = False
        while True:
            for session in (self.onshore, self.offshore):
                try:
                    reply = _control(session, self.key, "finish", timeout_s=1.5)
                    return reply.get("stats") or {}
                except Exception:
                    pass
                if stats_file is not None and stats_file.exists():
                    try:
                        return json.loads(stats_file.read_text())
                    except ValueError:
                        pass
            if time.monotonic() > deadline:
                self.progress(f"[up] the link did not answer within {wait_s:g} s: no bandwidth accounting in this run's folder")
                return {}
            if not said:
                self.progress("[up] waiting for the link's final accounting (it does not answer yet)")
                said = True
            time.sleep(0.5)

    def _link_state(self, state: str, now: float, detail: str = "") -> None:
        """Print the link's state the moment it changes (run time, the link's own word)."""
        if state == self.link_state:
            return
        self.link_state = state
        self.link_changes.append((now, state))
        self.progress(f"[up] t={now - self.origin:5.1f}s link={state}{detail}")

    def finish(self, reason: str, out_dir: Path, wall: float, stats_file: Path | None = None, runner: str = "up",
               arm_stats_file: Path | None = None) -> ScenarioResult:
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
        result = watched_result(self.sc, self.watch, reason, stats, wall, self.origin, self.run_start_epoch, self.link_changes)
        result.link_coding = link_coding(Path(out_dir), self.sc.link.codec)
        downlink = display_coding(Path(out_dir))
        if downlink:
            result.link_coding["downlink"] = downlink
        result.runner = runner
        result.arm_loop = loop_timing(self.watch.loop, arm_stats_file)
        t0 = self.watch.operator_start or 0.0
        result.restarts = [r.as_dict(t0) for r in self.restarts]
        with self.watch.lock:
            result.restarts_seen = [{**r, "heard_at": r["heard_at"] - self.origin} for r in self.watch.restarts_seen]
            unkept = self.watch.restarts_unkept
        if unkept:
            self.progress(f"[up] WARNING {unkept} more restarts heard than result.json keeps ({len(result.restarts_seen)})")
        result.hold_speed_max_m_s = self.watch.hold_speed_max
        from fathom.orchestration.runner.failures import judge_failure  # the failure's class, from what was seen

        judge_failure(result, self.watch, self.sc, self.origin, Path(out_dir), crashed=reason if reason.startswith("service") else None)
        result.write(Path(out_dir) / "result.json")
        if stats_file is not None and stats_file.exists():
            from fathom.services.link.report import bandwidth_report

            try:
                bandwidth_report(stats_file, out_dir)
            except Exception as exc:  # a report is a convenience: the run's verdict stands
                self.progress(f"[up] bandwidth report failed: {exc}")
        return result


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
    """The run's start instant (epoch s): ``given``, else the common setting ``run_start``
    (env FATHOM_RUN_START, the config file's ``common:``), else now."""
    from fathom.config import ServiceSettings, load_settings

    if given is not None:
        return float(given)
    start = load_settings(ServiceSettings, None).run_start
    return time.time() if start is None else float(start)
