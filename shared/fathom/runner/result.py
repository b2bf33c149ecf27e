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
    """Per direction and key: bytes and messages delivered, from the link's accounting."""
    out = {}
    elapsed = max(float(stats.get("elapsed_s", 0.0)), 1e-9)
    for direction, body in stats.get("directions", {}).items():
        keys = {}
        total_bytes = 0
        for key, k in body.get("keys", {}).items():
            delivered = k.get("delivered", {})
            b = int(delivered.get("bytes", 0))
            keys[key] = {"bytes": b, "messages": int(delivered.get("messages", 0))}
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
