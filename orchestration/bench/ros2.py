"""``fathom bench ros2``: what the ROS 2 face costs, and how late its topics are.

Three figures, one run, real processes on a real Zenoh router (loopback):

- ``cpu_percent_100hz`` / ``_200hz`` / ``_1khz``: the face process's CPU (user + system, percent
  of one core) while it turns signed arm states arriving at 100 Hz, 200 Hz (the arm's default
  state rate, what a deployment feeds it) and 1 kHz into
  /joint_states, /tf and the tool pose;
- ``added_latency_ms_median`` (and p99): per arm state, when its /joint_states arrives at a
  subscriber minus when the arm state itself arrives at that subscriber (same clock, same
  router, a session apart from the one that puts the states): what the face adds on the wire.
  Goal: median <= 1 ms;
- ``..._warm_off``: the same CPU and latency figures with the face's warm-up ahead of each
  state off (``warm_lead_s=0``), in the same run: what the warm-up costs and gains;
- ``relay_latency_ms_median_100hz`` / ``_200hz`` / ``_1khz`` (and p99): the reference for the figure above,
  in the same run: the same states through a process that only forwards their bytes (one Zenoh
  session, a callback that puts what it gets), so the difference to the face's figure is the
  face's own work (verify, decode, convert, CDR) and what is left is the extra hop itself;
- ``late_steps_face_off`` / ``late_steps_face_on``: the arm's own 1 kHz loop (``fathom arm``,
  real time, publishing its state at 1 kHz) in alternating phases without and with the face
  reading every one of those states. The same machine, the same run; the phases alternate so
  a change of load during the run falls on both.
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from fathom.services.arm.settings import ArmSettings


def _wait_port(port: int, timeout: float = 30.0) -> None:
    from fathom.launch import _port_open

    deadline = time.monotonic() + timeout
    while not _port_open(port):
        if time.monotonic() > deadline:
            raise RuntimeError("the bench's Zenoh router did not open its port within 30 s")
        time.sleep(0.05)


def _start_face(router: str, env: dict, log: Path) -> subprocess.Popen:
    face = subprocess.Popen([sys.executable, "-m", "fathom", "ros2", "face", "--router", router], env=env,
                            stdout=subprocess.PIPE, stderr=open(log, "a"), text=True)
    line = face.stdout.readline()
    if "ready" not in line:
        face.kill()
        raise RuntimeError(f"the ROS 2 face did not start: {line!r} (log {log})")
    return face


def _stop(p: subprocess.Popen) -> None:
    if p.poll() is None:
        p.terminate()
        try:
            p.wait(10.0)
        except subprocess.TimeoutExpired:
            p.kill()


RELAY_KEY = "fathom/bench/relay"
# the arm states' rates: 100 Hz, the arm's own default (what a deployment feeds the face: 200 Hz)
# and 1 kHz
RATES_HZ = (100, int(ArmSettings.model_fields["state_rate_hz"].default), 1000)


def _tag(hz: int) -> str:
    return "1khz" if hz == 1000 else f"{hz}hz"


def _relay(router: str) -> None:
    """The bare hop: every arm state's bytes put again, unchanged, on :data:`RELAY_KEY`."""
    from fathom.bus import open_session
    from fathom.wire import keys

    with open_session(connect=[router]) as session:
        pub = session.declare_publisher(RELAY_KEY)
        sub = session.declare_subscriber(keys.ARM_STATE, lambda sample: pub.put(sample.payload.to_bytes()))
        print("ready", flush=True)
        sys.stdin.read()  # until the bench closes our stdin
        sub.undeclare()


def _start_relay(router: str, env: dict) -> subprocess.Popen:
    relay = subprocess.Popen([sys.executable, "-m", "fathom.orchestration.bench.ros2", "relay", router], env=env,
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    if "ready" not in relay.stdout.readline():
        relay.kill()
        raise RuntimeError("the bench's relay process did not start")
    return relay


def _relay_latency(states: list, relayed: list) -> list[float]:
    """Per arm state, when its relayed copy arrived minus when it arrived itself (ms)."""
    arrived = {r.payload: r.t_recv for r in states}
    return [(r.t_recv - arrived[r.payload]) * 1e3 for r in relayed if r.payload in arrived]


def _feed(session, rate_hz: float, seconds: float, signer) -> int:
    """Signed arm states at ``rate_hz`` for ``seconds`` (then 0.3 s for the last to arrive)."""
    from fathom.wire import codec, keys
    from fathom.wire.messages import ArmState

    pub = session.declare_publisher(keys.ARM_STATE)
    q = np.linspace(0.1, 0.6, 6)
    n = int(rate_hz * seconds)
    t_next = time.monotonic()
    for i in range(n):
        now = time.time()
        m = ArmState(seq=i, stamp=now, q=q, dq=q, tool_pose=[0.9, 0.1, -0.1, 1.0, 0.0, 0.0, 0.0], tool_twist=[0.0] * 6,
                     tau=q, grasped=False, valve_angle=0.0)
        p = codec.encode(m)
        pub.put(p, attachment=signer.sign(keys.ARM_STATE, p, now))
        t_next += 1.0 / rate_hz
        time.sleep(max(0.0, t_next - time.monotonic()))
    time.sleep(0.3)
    pub.undeclare()
    return n


def _feed_phase(session, face_pid: int, rate_hz: float, seconds: float, signer, js_inbox, state_inbox) -> dict:
    """Signed arm states at ``rate_hz`` for ``seconds``; the face's CPU and added latency."""
    import psutil

    from fathom.ros2 import convert
    from fathom.wire import codec, keys
    from fathom.wire.messages import ArmState

    proc = psutil.Process(face_pid)
    js_inbox.drain(), state_inbox.drain()
    c0, w0 = sum(proc.cpu_times()[:2]), time.monotonic()
    n = _feed(session, rate_hz, seconds, signer)
    c1, w1 = sum(proc.cpu_times()[:2]), time.monotonic()
    # arrival of each arm state (by its stamp) and of the joint state made from it (header stamp)
    from fathom.ros2 import types

    arrived = {round(codec.decode(r.payload, ArmState).stamp, 6): r.t_recv for r in state_inbox.drain()}
    lat = []
    for r in js_inbox.drain():
        js = types.deserialize(r.payload, convert.JOINT_STATE)
        t = round(convert.seconds(js.header.stamp), 6)
        if t in arrived:
            lat.append((r.t_recv - arrived[t]) * 1e3)
    return {"cpu_percent": 100.0 * (c1 - c0) / (w1 - w0), "sent": n, "received": len(lat),
            "latency_ms": lat}


def _arm_phase(router: str, env: dict, run: Path, seconds: float, face: bool, n: int) -> dict:
    stats = run / f"arm_{n}.json"
    face_p = _start_face(router, env, run / "face.log") if face else None
    try:
        arm = subprocess.run([sys.executable, "-m", "fathom", "arm", "--router", router, "--duration", str(seconds),
                              "--state-rate", "1000", "--stats-file", str(stats)], env=env, capture_output=True, text=True,
                             timeout=seconds + 120)
    finally:
        if face_p is not None:
            _stop(face_p)
    if arm.returncode != 0 or not stats.exists():
        raise RuntimeError(f"fathom arm failed (exit {arm.returncode}): {arm.stderr[-600:]}")
    return json.loads(stats.read_text())


def bench_ros2(seconds: float = 6.0, arm_seconds: float = 8.0, arm_rounds: int = 2, progress=lambda m: None) -> dict:
    from fathom.bus import free_port, open_session, subscribe
    from fathom.environment import child_env, library_default
    from fathom.bus.subscribe import Inbox
    from fathom.ros2 import face as fc
    from fathom.ros2 import names, types
    from fathom.wire import keys
    from fathom.wire.auth import Signer, write_key_file

    out: dict = {"load_average_1m_at_start": round(os.getloadavg()[0], 2)}
    with tempfile.TemporaryDirectory(prefix="fathom-bench-ros2-") as tmp:
        run = Path(tmp)
        key_file = write_key_file(run / "link.key")
        key = key_file.read_text().strip().encode()
        port = free_port()
        router = f"tcp/127.0.0.1:{port}"
        library_default("MUJOCO_GL", "egl")
        env = child_env({"FATHOM_AUTH_KEY_FILE": str(key_file), "FATHOM_RUN_DIR": str(run), "FATHOM_TELEMETRY": "false"})
        router_p = subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", router], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            _wait_port(port)
            js_key = names.topic_key(0, "/" + fc.JOINT_STATES, "sensor_msgs/msg/JointState",
                                     types.type_info("sensor_msgs/msg/JointState").hash)
            face = _start_face(router, env, run / "face.log")
            try:
                # the arm states go out on one session and are timed on another: a session's own
                # subscribers get its puts in the put call, without the router, and the
                # reference must cross the router like the joint states made from it
                with open_session(connect=[router]) as session, open_session(connect=[router]) as listener:
                    _, js_inbox = subscribe(listener, js_key, Inbox(max_bytes=4096))
                    _, state_inbox = subscribe(listener, keys.ARM_STATE)
                    time.sleep(0.5)
                    signer = Signer(key)
                    # the face as shipped, then without its warm-up ahead of each state (the
                    # reference for what that costs and gains)
                    for suffix, lead in (("", None), ("_warm_off", "0")):
                        if lead is not None:
                            _stop(face)
                            face = _start_face(router, {**env, "FATHOM_ROS2_WARM_LEAD_S": lead}, run / "face.log")
                            time.sleep(0.5)
                        for hz in RATES_HZ:
                            progress(f"face{' without warm-up' if lead else ''} at {hz} Hz arm states for {seconds} s")
                            r = _feed_phase(session, face.pid, hz, seconds, signer, js_inbox, state_inbox)
                            tag = _tag(hz) + suffix
                            lat = np.asarray(r["latency_ms"]) if r["latency_ms"] else np.asarray([float("nan")])
                            out[f"cpu_percent_{tag}"] = round(r["cpu_percent"], 1)
                            out[f"joint_states_received_{tag}"] = f"{r['received']}/{r['sent']}"
                            out[f"added_latency_ms_median_{tag}"] = round(float(np.median(lat)), 3)
                            out[f"added_latency_ms_p99_{tag}"] = round(float(np.percentile(lat, 99)), 3)
                    # the reference: the same feed through a process that only forwards it
                    _stop(face)
                    _, relay_inbox = subscribe(listener, RELAY_KEY, Inbox(max_bytes=4096))
                    relay = _start_relay(router, env)
                    try:
                        time.sleep(0.5)
                        for hz in RATES_HZ:
                            progress(f"bare relay at {hz} Hz for {seconds} s (the reference)")
                            relay_inbox.drain(), state_inbox.drain()
                            _feed(session, hz, seconds, signer)
                            lat = np.asarray(_relay_latency(state_inbox.drain(), relay_inbox.drain()) or [float("nan")])
                            tag = _tag(hz)
                            out[f"relay_latency_ms_median_{tag}"] = round(float(np.median(lat)), 3)
                            out[f"relay_latency_ms_p99_{tag}"] = round(float(np.percentile(lat, 99)), 3)
                    finally:
                        relay.stdin.close()
                        _stop(relay)
            finally:
                _stop(face)
            late = {False: [], True: []}
            steps = {False: 0, True: 0}
            max_late = {False: 0.0, True: 0.0}
            for i in range(arm_rounds):
                for on in (False, True) if i % 2 == 0 else (True, False):
                    progress(f"arm loop {arm_seconds} s, face {'on' if on else 'off'} (round {i + 1}/{arm_rounds})")
                    st = _arm_phase(router, env, run, arm_seconds, on, len(late[on]) * 2 + on)
                    late[on].append(st["late_steps"])
                    steps[on] += st["steps"]
                    max_late[on] = max(max_late[on], st["max_late_ms"])
        finally:
            _stop(router_p)
    for on, name in ((False, "off"), (True, "on")):
        out[f"late_steps_face_{name}"] = sum(late[on])
        out[f"late_steps_face_{name}_per_phase"] = late[on]
        out[f"loop_steps_face_{name}"] = steps[on]
        out[f"max_late_ms_face_{name}"] = round(max_late[on], 3)
    out["added_latency_ms_median"] = max(out[f"added_latency_ms_median_{_tag(hz)}"] for hz in RATES_HZ)
    out["latency_ok"] = bool(out["added_latency_ms_median"] <= 1.0)
    out["load_average_1m_at_end"] = round(os.getloadavg()[0], 2)
    return out


if __name__ == "__main__" and sys.argv[1:2] == ["relay"]:
    _relay(sys.argv[2])
