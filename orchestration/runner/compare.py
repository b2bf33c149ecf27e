"""Bandwidth of runs side by side (mixed vs direct teleoperation, same task and profile)."""

from __future__ import annotations

import json
from pathlib import Path


def load_result(run: Path) -> dict:
    path = Path(run) / "result.json" if Path(run).is_dir() else Path(run)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"no result.json in {run}") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not a run result: {exc}") from None


def _kbps(result: dict, direction: str, key: str | None = None) -> float:
    bw = result.get("bandwidth", {}).get(direction, {})
    if key is None:
        return float(bw.get("kbit_s_mean", 0.0))
    total = float(bw.get("bytes", 0.0))
    if total <= 0:
        return 0.0
    return float(bw.get("kbit_s_mean", 0.0)) * bw.get("keys", {}).get(key, {}).get("bytes", 0) / total


def compare_markdown(runs: list[Path]) -> str:
    """One row per run: uplink, downlink, video and operator-state kbit/s, time to complete."""
    rows = [load_result(r) for r in runs]
    lines = [
        "| run | scenario | success | time to complete (s) | uplink kbit/s | operator state kbit/s | downlink kbit/s | video kbit/s |",
        "|---|---|---|---:|---:|---:|---:|---:|",
    ]
    for path, r in zip(runs, rows):
        t = r.get("time_to_complete_s")
        lines.append(
            f"| {Path(path).name} | {r.get('scenario')} | {r.get('success')} | {'-' if t is None else f'{t:.1f}'} | "
            f"{_kbps(r, 'uplink'):.1f} | {_kbps(r, 'uplink', 'fathom/operator/state'):.1f} | "
            f"{_kbps(r, 'downlink'):.1f} | {_kbps(r, 'downlink', 'fathom/arm/camera'):.1f} |"
        )
    mixed = [r for r in rows if "direct" not in r.get("scenario", "")]
    direct = [r for r in rows if "direct" in r.get("scenario", "")]
    if mixed and direct:
        up = max(_kbps(r, "uplink") for r in mixed)
        video = min(_kbps(r, "downlink", "fathom/arm/camera") for r in direct)
        if video > 0:
            lines += ["", f"Mixed-mode uplink (all keys) is 1/{video / max(up, 1e-9):.0f} of the direct mode's video downlink."]
    return "\n".join(lines) + "\n"
