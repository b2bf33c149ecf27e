"""A scenario's verdict, the same for ``fathom sim`` and ``fathom up``."""

from __future__ import annotations

import bisect
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path


# Every time in a result is "run time": seconds since the run started (`fathom up`: when it
# began, the recording's run_time timeline; `fathom sim`: the virtual clock's zero). The
# operator starts at operator_start_s on that clock; the *_s durations below count from it.
TIME_ORIGIN_DOC = "run_time: seconds since the run started (the recording's run_time timeline)"


@dataclass
class ScenarioResult:
    scenario: str
    runner: str  # "sim" | "up" | "compose"
    success: bool
    reason: str
    time_to_complete_s: float | None  # duration: operator start -> valve turned
    grasp_time_s: float | None  # duration: operator start -> grasp
    grasp_pos_error_m: float | None
    grasp_rot_error_deg: float | None
    valve_angle_deg: float
    modes: list[tuple[float, str, str]] = field(default_factory=list)  # (run time the engine entered it, mode, reason)
    autonomous: bool = False
    operator_moves: int | None = None  # direct mode: moves made
    direction_change_rad: float | None = None  # operator's hand: mean change of direction per 1 cm (Fig. 11)
    tool_direction_change_rad: float | None = None  # the same for the robot's tool
    bandwidth: dict = field(default_factory=dict)  # per direction: bytes, messages, kbit/s mean
    bandwidth_by_mode: dict = field(default_factory=dict)  # per engine mode: seconds, kbit/s per direction
    # the arm's 1 kHz loop (up/compose): steps, late_steps (ended after the next tick, skipped
    # ticks included), late_fraction, max_late_ms, step_us_p99, step_us_max, priority
    arm_loop: dict = field(default_factory=dict)
    # fathom up's supervision (the processes it restarted; empty under compose, where Docker
    # restarts them): {service, exited_at, exit_code, restarted_at, attempt}, times in seconds
    # since the operator's start
    restarts: list = field(default_factory=list)
    # restarts as the judge hears them on the wire, under fathom up and compose alike
    # (fathom.orchestration.runner.judge.RESTARTS_HEARD): a new sender id on a service's signed stream (arm,
    # engine, operator, link), a new id on the registry's liveliness token, a router's new Zenoh id.
    # {service, heard_at: run time of the new process's first message, silent_s: since the old
    # one's last, boot: 2 for its first restart, sender: the new id, hex}
    restarts_seen: list = field(default_factory=list)
    hold_speed_max_m_s: float | None = None  # the tool's fastest speed while a service was down
    link_coding: dict = field(default_factory=dict)  # the operator stream's codec, packets, reconstruction error
    wall_s: float = 0.0
    sim_s: float = 0.0
    seed: int = 0
    operator_start_s: float | None = None  # run time of the operator's first state
    link_states: list[tuple[float, str]] = field(default_factory=list)  # (run time, the link's state word) on each change
    link_start_s: float | None = None  # run time the link's accounting (and its bandwidth timeline) starts
    time_origin: dict = field(default_factory=lambda: {"timeline": "run_time"})  # what t = 0 is, see TIME_ORIGIN_DOC

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=2)

    def write(self, path: Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.to_json())
        return path


def summarize_bandwidth(stats: dict) -> dict:
    """Per direction and key: bytes and messages delivered (totals and per second over the run),
    from the link's accounting."""
    out = {}
    elapsed = max(float(stats.get("elapsed_s", 0.0)), 1e-9)
    for direction, body in stats.get("directions", {}).items():
        keys = {}
        total_bytes = 0
        for key, k in body.get("keys", {}).items():
            delivered = k.get("delivered", {})
            b = int(delivered.get("bytes", 0))
            n = int(delivered.get("messages", 0))
            keys[key] = {"bytes": b, "messages": n, "messages_s": n / elapsed, "kbit_s": 8 * b / elapsed / 1000.0}
            total_bytes += b
        out[direction] = {"bytes": total_bytes, "kbit_s_mean": 8 * total_bytes / elapsed / 1000.0, "keys": keys}
    return out


def bandwidth_by_mode(stats: dict, mode_changes: list[tuple[float, str]]) -> dict:
    """kbit/s per engine mode and direction, from the link's delivery timeline (``stats`` with
    ``timeline``, on the clock of ``mode_changes``: (time the engine entered a mode, mode)); the
    last mode lasts until the end of the link's accounting.

    Each timeline bin counts for the mode the engine was in at the bin's middle. Messages are
    binned by their delivery, so the first bins of a mode may still carry a link latency's worth
    of the mode before: use bins much shorter than the modes last."""
    changes = sorted((float(t), m) for t, m in mode_changes)
    if not changes or not any(body.get("timeline") for body in stats.get("directions", {}).values()):
        return {}
    t0 = float(stats.get("t_start", 0.0))
    t_end = t0 + float(stats.get("elapsed_s", 0.0))
    starts = [t for t, _ in changes]
    seconds: dict[str, float] = {}
    for (t, m), t_next in zip(changes, starts[1:] + [max(t_end, starts[-1])]):
        seconds[m] = seconds.get(m, 0.0) + (t_next - t)
    out = {m: {"seconds": s} for m, s in seconds.items()}
    for direction, body in stats.get("directions", {}).items():
        tl = body.get("timeline")
        if not tl:
            continue
        bin_s = float(tl["bin_s"])
        sent = dict.fromkeys(seconds, 0.0)
        for t_s, n_bytes, *_ in tl["rows"]:
            mid = t0 + t_s + 0.5 * bin_s
            i = bisect.bisect_right(starts, mid) - 1
            if i >= 0:
                sent[changes[i][1]] += n_bytes
        for m, s in seconds.items():
            out[m][f"{direction}_kbit_s"] = 8.0 * sent[m] / s / 1000.0 if s > 0 else 0.0
    return out


def reconstruction_error(pairs) -> dict:
    """RMS and max of the receiver's reconstruction against the sender's true stream, from
    (position error m, orientation error deg) pairs; empty if there are none."""
    import numpy as np

    if not len(pairs):
        return {}
    a = np.asarray(pairs, dtype=float)
    return {"samples": int(len(a)), "pos_rms_mm": float(np.sqrt(np.mean(a[:, 0] ** 2)) * 1e3),
            "pos_max_mm": float(a[:, 0].max() * 1e3), "rot_rms_deg": float(np.sqrt(np.mean(a[:, 1] ** 2))),
            "rot_max_deg": float(a[:, 1].max())}


def display_error(arm_truth, shown) -> dict:
    """The operator's view of the arm (mixed mode's downlink) against the arm itself: ``shown``
    holds (receiver time, time shown, pose 7) rows, ``arm_truth`` (stamp, pose 7) rows, both on
    the arm's clock. The error at the time shown, how old what was shown was (age), and the error
    against the arm at a steady age (the least seen): that plus how far the arm moved while a
    held pose aged beyond it (what a sparse copy costs the display). Empty if nothing was shown."""
    import numpy as np

    from fathom.linkcode.errors import stream_errors

    if not len(shown):
        return {}
    rows = np.asarray(shown, dtype=float).reshape(-1, 9)
    ages = rows[:, 0] - rows[:, 1]
    steady = np.column_stack([rows[:, 0] - ages.min(), rows[:, 2:]])
    behind = reconstruction_error(stream_errors(arm_truth, steady))
    return {**reconstruction_error(stream_errors(arm_truth, rows[:, 1:])),
            "age_mean_s": float(ages.mean()), "age_max_s": float(ages.max()), "steady_age_s": float(ages.min()),
            "pos_rms_mm_at_steady_age": behind.get("pos_rms_mm"), "pos_max_mm_at_steady_age": behind.get("pos_max_mm")}


def coding_line(result: ScenarioResult) -> str | None:
    """One line on the operator stream's coding, for the runners' summaries (None for raw)."""
    c = result.link_coding
    if not c or c.get("codec", "raw") == "raw" or "packets" not in c:
        return None
    line = (f"operator stream {c['codec']}: {c['packets']} packets for {c['samples']} samples "
            f"({100 * c.get('packet_ratio', 0.0):.1f} %), {c.get('missed', 0)} missed")
    if c.get("waited_s"):  # the waiting receiver: what the losses cost instead of a wrong pose
        line += f" (the engine waited {c['waited_s']:.2f} s, played past {c.get('skipped_s', 0.0):.2f} s of stream)"
    rec = c.get("reconstruction") or {}
    if rec:
        line += (f"; reconstruction {rec['pos_rms_mm']:.2f} mm RMS ({rec['pos_max_mm']:.1f} max), "
                 f"{rec['rot_rms_deg']:.2f} deg RMS ({rec['rot_max_deg']:.1f} max)")
    up = result.bandwidth_by_mode.get("mixed", {}).get("uplink_kbit_s")
    if up is not None:
        line += f"; uplink {up:.1f} kbit/s while mixed"
    return line


def display_line(result: ScenarioResult) -> str | None:
    """One line on mixed mode's coded downlink (the arm display), None where it was not coded."""
    d = (result.link_coding or {}).get("downlink") or {}
    if d.get("codec") != "predictive" or "packets" not in d:
        return None
    line = f"arm display coded: {d['packets']} packets for {d['samples']} samples ({100 * d['packet_ratio']:.1f} %)"
    shown = d.get("display") or {}
    if shown:
        line += (f"; shown {shown['pos_rms_mm']:.2f} mm RMS ({shown['pos_max_mm']:.1f} max) off the arm, "
                 f"{shown['age_mean_s']:.2f} s old")
    down = result.bandwidth_by_mode.get("mixed", {}).get("downlink_kbit_s")
    if down is not None:
        line += f"; downlink {down:.1f} kbit/s while mixed"
    return line
