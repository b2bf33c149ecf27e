"""The targets ``fathom eval`` judges its results against, and its verdicts (met or not)."""

from __future__ import annotations

# The stated targets (the exit status of `fathom eval`). Reported without one: the time-indexed
# position RMSE (mostly timing; its time-aligned figure is reported beside it) and the coded
# stream's share of the 50 Hz packets (the kbit/s targets carry the bandwidth promise).
TARGETS = {
    "test_rmse_rot_rad": 0.1,
    "discrepancy_success": 1.0,
    "cut_completion": 0.99,
    "mixed_speedup_vs_direct": 5.0,
    "coded_uplink_kbps": 3.0,  # mixed over GEO, all of the uplink
    "coded_downlink_kbps": 8.0,
    "coded_one_loss_max_mm": 15.0,  # the worst any one lost operator packet does to the path
}


def verdicts(r: dict) -> list[tuple[str, float | None, str, float, bool]]:
    """One row per stated target (TARGETS): (check, measured value, "<=" or ">=", target, met).
    Only these get a verdict; the planar examples have no target (the paper's Fig. 5 is
    qualitative) and are reported without one."""
    tele = r["teleop"]
    rows = [
        ("test_rmse_rot", r["rmse"]["test_rot_rad"], "<=", TARGETS["test_rmse_rot_rad"]),
        ("discrepancy", r["discrepancy"]["success_rate"], ">=", TARGETS["discrepancy_success"]),
        ("cut", r["cut"]["completion_rate"], ">=", TARGETS["cut_completion"]),
        ("speedup", tele.get("speedup"), ">=", TARGETS["mixed_speedup_vs_direct"]),
        *(codec_checks(r["codecs"]) if "codecs" in r else ()),
    ]
    out = []
    for name, value, op, target in rows:
        met = value is not None and (value <= target if op == "<=" else value >= target)
        out.append((name, None if value is None else float(value), op, float(target), bool(met)))
    return out


def checks(r: dict) -> dict:
    """Met or not, per stated target (results.json's ``checks``)."""
    return {name: met for name, _, _, _, met in verdicts(r)}


def codec_checks(c: dict) -> list[tuple[str, float | None, str, float]]:
    """The coded link's targets on the predictive codec (those its profiles allow to judge), as
    (check, measured value, "<=" or ">=", target) rows for :func:`verdicts`."""
    rows = c["profiles"]
    out = []
    geo = rows.get("geo-vsat", {}).get("predictive")
    if geo:
        out += [
            ("coded_geo_uplink_kbps", geo["mixed_uplink_kbit_s"], "<=", TARGETS["coded_uplink_kbps"]),
            ("coded_geo_downlink_kbps", geo["mixed_downlink_kbit_s"], "<=", TARGETS["coded_downlink_kbps"]),
            ("coded_reconstruction_rms_mm", geo["pos_rms_mm"], "<=", 2.0),
            ("coded_reconstruction_rms_deg", geo["rot_rms_deg"], "<=", 1.0),
            ("coded_reconstruction_max_mm", geo["pos_max_mm"], "<=", 10.0),
        ]
    one = c.get("one_loss", {}).get("predictive")
    if one:  # the same bound, whichever one packet a run loses
        out.append(("coded_reconstruction_max_after_any_one_loss_mm", one["one_lost_pos_max_mm"], "<=", TARGETS["coded_one_loss_max_mm"]))
    for p in ("geo-vsat", "geo-lossy"):
        v = rows.get(p, {}).get("predictive")
        if v:
            out.append((f"coded_success_{p}", v["success_rate"], ">=", 1.0))
            out.append((f"coded_time_vs_raw_{p}", None if v["time_vs_raw"] is None else abs(v["time_vs_raw"]), "<=", 0.05))
    deg = rows.get("degraded", {}).get("predictive")
    if deg and deg.get("operator_share_of_uplink") is not None:
        out.append(("coded_degraded_operator_share", deg["operator_share_of_uplink"], "<=", 0.10))
    return out
