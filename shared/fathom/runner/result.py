"""A scenario's verdict, the same for ``fathom sim`` and ``fathom up``."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path


@dataclass
class ScenarioResult:
    scenario: str
    runner: str  # "sim" | "up" | "compose"
    success: bool
    reason: str
    time_to_complete_s: float | None  # operator start -> valve turned
    grasp_time_s: float | None  # operator start -> grasp
    grasp_pos_error_m: float | None
    grasp_rot_error_deg: float | None
    valve_angle_deg: float
    modes: list[tuple[float, str, str]] = field(default_factory=list)  # (t from operator start, mode, reason)
    autonomous: bool = False
    operator_moves: int | None = None  # direct mode: moves made
    direction_change_rad: float | None = None  # operator's hand: mean change of direction per 1 cm (Fig. 11)
    tool_direction_change_rad: float | None = None  # the same for the robot's tool
    bandwidth: dict = field(default_factory=dict)  # per direction: bytes, messages, kbit/s mean
    wall_s: float = 0.0
    sim_s: float = 0.0
    seed: int = 0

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
