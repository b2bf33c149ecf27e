"""Attacks on a running deployment, as real processes on loopback (``fathom bench security``,
``tests/security``). Each returns figures; none asserts: the tests and the bench read them.

- :func:`forged_targets`: forged, tampered, unsigned and replayed ``ArmTarget`` messages at a
  real arm process, also replayed into a restarted arm; counts what it accepted and how far
  the tool moved.
- :func:`oversized_targets`: 10 MB messages on every key (the arm's target key every other one),
  against a baseline run: the 1 kHz loop's worst lateness and skipped ticks.
- :func:`flood_link`: a flood of unauthenticated traffic at ``factor`` x the uplink's capacity
  on the operator's key while the real operator stream runs: what share of it is delivered.
- :func:`rogue_router`: a router-mode session connected to both islands' routers, with and
  without the deployment's credentials: do messages cross?
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
import typing
from pathlib import Path
from typing import Literal

import numpy as np

from fathom.bench import BenchFailed
from fathom.bus import free_port, open_session, subscribe
from fathom.bus.session import blocking_publisher
from fathom.bus.access import ENV_CREDENTIALS, write_credentials
from fathom.environment import child_env
from fathom.wire import keys
from fathom.wire.auth import Signer, write_key_file
from fathom.wire.codec import decode, encode
from fathom.wire.messages import ArmState, ArmTarget, OperatorState


@contextlib.contextmanager
def _proc(args: list[str], env: dict, log: Path):
    with open(log, "ab") as out:
        p = subprocess.Popen([sys.executable, "-m", "fathom", *args], env=child_env({**env, "PYTHONUNBUFFERED": "1"}),
                             stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        yield p
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(5)


def _wait(predicate, timeout: float, step: float = 0.05) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(step)
    return predicate()


class _Island:
    """One router (optionally with the deployment's users and access control), its endpoint."""

    def __init__(self, work: Path, island: str, credentials: Path | None):
        self.port = free_port()
        self.endpoint = f"tcp/127.0.0.1:{self.port}"
        args = ["router", "--listen", self.endpoint, "--island", island]
        env = {ENV_CREDENTIALS: str(credentials)} if credentials else {}
        self._cm = _proc(args, env, work / f"router-{island}.log")

    def __enter__(self):
        self.proc = self._cm.__enter__()
        import socket

        def up():
            with socket.socket() as s:
                return s.connect_ex(("127.0.0.1", self.port)) == 0
        if not _wait(up, 30):
            raise RuntimeError("router did not start")
        return self

    def __exit__(self, *exc):
        return self._cm.__exit__(*exc)


def _arm_stats(path: Path) -> dict:
    return json.loads(path.read_text()) if path.exists() else {}


def _attack_batch(rng, signer: Signer, attacker: Signer, history: list, n: int, now: float):
    """``n`` attack messages: (payload, attachment, kind) with kinds forged/tampered/unsigned/replayed."""
    goal = [1.9, 0.6, 0.4, 1.0, 0.0, 0.0, 0.0]  # far from anywhere the task goes
    for i in range(n):
        kind = ("forged", "tampered", "unsigned", "replayed")[i % 4]
        if kind == "forged":
            p = encode(ArmTarget(seq=i, stamp=now, pose=goal, twist=[0.0] * 6, stiffness=[0.0] * 36, damping=[0.0] * 36, mode="autonomous"))
            yield p, attacker.sign(keys.ARM_TARGET, p, now), kind
        elif kind == "unsigned":
            p = encode(ArmTarget(seq=i, stamp=now, pose=goal, twist=[0.0] * 6, stiffness=[0.0] * 36, damping=[0.0] * 36, mode="autonomous"))
            yield p, None, kind
        else:
            p, a = history[int(rng.integers(len(history)))]
            if kind == "tampered":
                b = bytearray(p)
                b[-20] ^= 0x10
                p = bytes(b)
            yield p, a, kind


def forged_targets(work: Path, n: int = 10_000, seed: int = 0, progress=None) -> dict:
    """Attack a real arm on its own island (no Zenoh credentials, as if the attacker were on
    the island: the signatures alone must hold) with ``n`` bad targets, then restart the arm
    and replay ``n`` genuine targets captured before the restart."""
    say = progress or (lambda m: None)
    work.mkdir(parents=True, exist_ok=True)
    key_file = write_key_file(work / "link.key")
    key = key_file.read_text().strip().encode()
    signer, attacker = Signer(key), Signer(os.urandom(32))
    rng = np.random.default_rng(seed)
    out: dict = {}
    state_file = work / "arm_world.npz"
    with _Island(work, "offshore", None) as island, open_session(island.endpoint) as s:
        _, states = subscribe(s, keys.ARM_STATE)
        env = {"FATHOM_AUTH_KEY_FILE": str(key_file)}

        def arm(stats: Path):
            return _proc(["arm", "--router", island.endpoint, "--stats-file", str(stats), "--state-file", str(state_file)],
                         env, work / "arm.log")

        history: list = []
        # blocking: every attack message reaches the arm (a dropped one would be refused by nobody)
        pub = blocking_publisher(s, keys.ARM_TARGET)
        with arm(work / "arm1.json") as p:
            if not _wait(lambda: states.queue.qsize() > 0, 60):
                raise RuntimeError("the arm never published its state")
            states.drain()
            # genuine targets: hold the tool where it is (what replays will carry)
            first = decode(states.get(2.0).payload, ArmState)
            here = list(first.tool_pose)
            for i in range(200):
                now = time.time()
                payload = encode(ArmTarget(seq=i, stamp=now, pose=here, twist=[0.0] * 6, stiffness=[0.0] * 36,
                                           damping=[0.0] * 36, mode="mixed"))
                a = signer.sign(keys.ARM_TARGET, payload, now)
                history.append((payload, a))
                pub.put(payload, attachment=a)
                time.sleep(0.005)
            time.sleep(0.3)
            states.drain()
            p0 = np.asarray(decode(states.get(2.0).payload, ArmState).tool_pose[:3])
            say(f"{n} forged / tampered / unsigned / replayed targets at the arm")
            kinds: dict = {}
            t0 = time.monotonic()
            for k, (payload, a, kind) in enumerate(_attack_batch(rng, signer, attacker, history, n, time.time())):
                pub.put(payload, attachment=a)
                kinds[kind] = kinds.get(kind, 0) + 1
                if k % 200 == 0:
                    time.sleep(0.01)
            time.sleep(1.0)
            got = [decode(r.payload, ArmState) for r in states.drain()]
            moved = max(float(np.linalg.norm(np.asarray(m.tool_pose[:3]) - p0)) for m in got)
            out["attack_s"] = round(time.monotonic() - t0, 2)
            p.send_signal(signal.SIGTERM)
            p.wait(20)
        st = _arm_stats(work / "arm1.json")
        out.update(sent=n, sent_by_kind=kinds, genuine=len(history), accepted=st.get("targets", -1) - len(history),
                   refused=st.get("targets_unauthenticated", -1), tool_moved_m=moved)
        say("restart the arm (SIGKILL) and replay what it accepted before")
        with arm(work / "arm2.json") as p:
            time.sleep(1.0)
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(5)
        with arm(work / "arm3.json") as p:
            states.drain()
            if not _wait(lambda: states.queue.qsize() > 0, 60):
                raise RuntimeError("the restarted arm never published its state")
            time.sleep(0.3)
            states.drain()
            p0 = np.asarray(decode(states.get(2.0).payload, ArmState).tool_pose[:3])
            for k in range(n):
                payload, a = history[k % len(history)]
                pub.put(payload, attachment=a)
                if k % 200 == 0:
                    time.sleep(0.01)
            time.sleep(1.0)
            got = [decode(r.payload, ArmState) for r in states.drain()]
            moved_after = max(float(np.linalg.norm(np.asarray(m.tool_pose[:3]) - p0)) for m in got)
            p.send_signal(signal.SIGTERM)
            p.wait(20)
        st = _arm_stats(work / "arm3.json")
        out.update(replayed_after_restart=n, accepted_after_restart=st.get("targets", -1),
                   refused_after_restart=st.get("targets_unauthenticated", -1), tool_moved_after_restart_m=moved_after)
    return out


def every_key() -> list[str]:
    """Every concrete key of the deployment (``fathom.wire.keys``; wildcards left out)."""
    return sorted({v for k, v in vars(keys).items() if k.isupper() and isinstance(v, str) and v.startswith(keys.ROOT + "/")
                   and "*" not in v})


def oversized_targets(work: Path, n: int | None = None, size: int = 10 * 1024 * 1024, duration_s: float = 10.0,
                      progress=None, genuine_after: int = 50) -> dict:
    """The arm's loop lateness with ``n`` messages of ``size`` bytes, one after another on every
    key of the deployment (:func:`every_key`, the arm's target key every other message; default
    two rounds), against a run of the same length without them."""
    say = progress or (lambda m: None)
    work.mkdir(parents=True, exist_ok=True)
    key_file = write_key_file(work / "link.key")
    others = [k for k in every_key() if k != keys.ARM_TARGET]
    n = 4 * len(others) if n is None else n
    plan = [keys.ARM_TARGET if i % 2 == 0 else others[(i // 2) % len(others)] for i in range(n)]
    out = {}
    with _Island(work, "offshore", None) as island, open_session(island.endpoint) as s:
        for phase in ("baseline", "attack"):
            say(f"arm for {duration_s:g} s ({phase})")
            stats = work / f"arm-{phase}.json"
            args = ["arm", "--router", island.endpoint, "--stats-file", str(stats), "--duration", str(duration_s)]
            with _proc(args, {"FATHOM_AUTH_KEY_FILE": str(key_file)}, work / "arm.log") as p:
                time.sleep(3.0)  # started and stepping
                if phase == "attack":
                    big = os.urandom(size)
                    for key in plan:
                        s.put(key, big)
                        time.sleep(0.05)
                    # and then genuine targets: the arm's session must still be up
                    signer = Signer(key_file.read_text().strip().encode())
                    _, states = subscribe(s, keys.ARM_STATE)
                    time.sleep(0.2)
                    state = states.get(20.0)  # a loaded machine starts the arm slowly
                    if state is None:
                        raise BenchFailed(f"the arm published no state within 23 s of its start (log: {work / 'arm.log'})")
                    here = list(decode(state.payload, ArmState).tool_pose)
                    for i in range(genuine_after):
                        now = time.time()
                        payload = encode(ArmTarget(seq=i, stamp=now, pose=here, twist=[0.0] * 6, stiffness=[0.0] * 36,
                                                   damping=[0.0] * 36, mode="mixed"))
                        s.put(keys.ARM_TARGET, payload, attachment=signer.sign(keys.ARM_TARGET, payload, now))
                        time.sleep(0.005)
                p.wait(duration_s + 60)
            st = _arm_stats(stats)
            out[f"{phase}_max_late_ms"] = round(st.get("max_late_ms", float("nan")), 2)
            out[f"{phase}_late_steps"] = st.get("late_steps")
            out[f"{phase}_skipped"] = st.get("skipped")
            out[f"{phase}_steps"] = st.get("steps")
            out[f"{phase}_targets_seen"] = {k: st.get(k) for k in ("targets", "targets_rejected", "targets_unauthenticated", "targets_oversize")}
    out["messages"], out["message_bytes"], out["keys"] = n, size, len(set(plan))
    return out


def flood_link(work: Path, factor: float = 10.0, duration_s: float = 8.0, profile: str = "netem/geo-vsat.yaml",
               progress=None) -> dict:
    """Real link between two routers; the operator stream (50 Hz, signed) plus unsigned traffic
    at ``factor`` x the uplink's capacity on the same key. Share of the stream delivered."""
    from fathom.scenario import ROOT
    from fathom.services.link.profile import load_profile

    say = progress or (lambda m: None)
    work.mkdir(parents=True, exist_ok=True)
    key_file = write_key_file(work / "link.key")
    key = key_file.read_text().strip().encode()
    prof = load_profile(ROOT / profile)
    capacity_bps = prof.uplink.bandwidth_kbps * 1000.0
    flood_size = 200
    flood_rate = factor * capacity_bps / 8.0 / flood_size  # messages/s
    signer = Signer(key)
    with _Island(work, "onshore", None) as on_i, _Island(work, "offshore", None) as off_i:
        args = ["link", "--onshore", on_i.endpoint, "--offshore", off_i.endpoint, "--profile", str(ROOT / profile),
                "--run-dir", str(work), "--stats-file", str(work / "link_stats.json")]
        # the attacker has its own session (its own transmit queue, as another process would)
        with _proc(args, {"FATHOM_AUTH_KEY_FILE": str(key_file)}, work / "link.log") as link, \
                open_session(on_i.endpoint) as on, open_session(on_i.endpoint) as rogue, \
                open_session(off_i.endpoint) as off:
            _, arrived = subscribe(off, keys.OPERATOR_STATE)
            time.sleep(3.0)
            say(f"operator stream + {flood_rate:.0f} unsigned msg/s ({factor:g}x {capacity_bps / 1000:g} kbit/s)")
            sent = flood = 0
            t0 = time.monotonic()
            next_op = t0
            junk = bytes(flood_size)
            while time.monotonic() - t0 < duration_s:
                now = time.monotonic()
                if now >= next_op:
                    sent += 1
                    stamp = time.time()
                    p = encode(OperatorState(seq=sent, stamp=stamp, model_id="00" * 8, pose=(1, 0, 0, 1, 0, 0, 0), h=(0.5, 0.5)))
                    on.put(keys.OPERATOR_STATE, p, attachment=signer.sign(keys.OPERATOR_STATE, p, stamp))
                    next_op += 0.02
                # the flood, paced to its rate in bursts of 10
                due = int((now - t0) * flood_rate) - flood
                for _ in range(min(max(due, 0), 200)):
                    rogue.put(keys.OPERATOR_STATE, junk)
                    flood += 1
                time.sleep(0.001)
            time.sleep(1.5)
            delivered = sum(1 for r in arrived.drain() if r.attachment is not None and len(r.payload) < flood_size)
            os.killpg(link.pid, signal.SIGTERM)
            link.wait(20)
    stats = json.loads((work / "link_stats.json").read_text())
    k = stats["directions"]["uplink"]["keys"].get(keys.OPERATOR_STATE, {})
    return {"operator_sent": sent, "operator_delivered": delivered, "operator_delivered_pct": round(100.0 * delivered / max(sent, 1), 2),
            "flood_sent": flood, "flood_rate_hz": round(flood / duration_s), "flood_x_capacity": round(flood * (flood_size + 40 + 21) * 8 / duration_s / capacity_bps, 1),
            "link_refused": {c: v["messages"] for c, v in k.get("dropped", {}).items()}}


def rogue_router(work: Path, progress=None) -> dict:
    """A router-mode session connected to both routers: with the deployment's users on, it
    cannot join either; without them (the control) it bridges the islands."""
    work.mkdir(parents=True, exist_ok=True)
    out = {}
    for protected in (True, False):
        creds = write_credentials(work / f"users-{protected}.txt") if protected else None
        with _Island(work, "onshore", creds) as on_i, _Island(work, "offshore", creds) as off_i:
            login = {"credentials": creds, "user": "operator"} if creds else {}
            login_off = {"credentials": creds, "user": "engine"} if creds else {}
            with open_session(on_i.endpoint, **login) as on, open_session(off_i.endpoint, **login_off) as off:
                _, got = subscribe(off, "fathom/**")
                bridge = None
                try:
                    bridge = open_session(connect=[on_i.endpoint, off_i.endpoint], listen=[f"tcp/127.0.0.1:{free_port()}"],
                                          mode="router")
                except ConnectionError:
                    pass
                time.sleep(1.5)
                for i in range(20):
                    on.put(keys.OPERATOR_COMMAND, b"crossed?")
                    time.sleep(0.02)
                time.sleep(0.5)
                crossed = sum(1 for r in got.drain() if r.key == keys.OPERATOR_COMMAND)
                if bridge is not None:
                    bridge.close()
        out["with_credentials_crossed" if protected else "without_credentials_crossed"] = crossed
    return out


Attack = Literal["targets", "oversized", "flood", "rogue_router"]
ATTACKS: tuple[str, ...] = typing.get_args(Attack)


def bench_security(n: int | None = None, oversized_s: float = 10.0, flood_s: float = 8.0, progress=None,
                   oversized_n: int | None = None, attacks: list[Attack] | None = None) -> dict:
    """``fathom bench security``: every attack above, figures flattened (``n`` forged messages,
    default 10 000; the arm runs ``oversized_s`` per phase of the oversized attack, which puts
    ``oversized_n`` messages of 10 MB, default four rounds of the deployment's keys; the link is
    flooded for ``flood_s``). ``attacks``: some of ``ATTACKS`` only (each starts a deployment
    of its own), default all."""
    import tempfile

    chosen = list(ATTACKS) if attacks is None else list(attacks)
    unknown = [a for a in chosen if a not in ATTACKS]
    if unknown or not chosen:
        raise ValueError(f"attacks: {', '.join(unknown) or 'none given'}; choose from {', '.join(ATTACKS)}")
    n = 10_000 if n is None else n
    out: dict = {}
    with tempfile.TemporaryDirectory(prefix="fathom-attack-") as tmp:
        work = Path(tmp)
        run = {"targets": lambda: forged_targets(work / "forged", n=n, progress=progress),
               "oversized": lambda: oversized_targets(work / "oversized", n=oversized_n, duration_s=oversized_s,
                                                      progress=progress),
               "flood": lambda: flood_link(work / "flood", duration_s=flood_s, progress=progress),
               "rogue_router": lambda: rogue_router(work / "rogue")}
        for name in chosen:
            for k, v in run[name]().items():
                out[f"{name}_{k}"] = v
    return out
