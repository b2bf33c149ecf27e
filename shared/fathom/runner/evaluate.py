"""``fathom eval``: the paper's evaluations, reproduced on simulated operators (Sect. 4-5).

Writes ``eval/<id>/report.md``, figures and ``results.json``. Every number comes from a run
made here: recorded valve demonstrations (``models/valve_demos.npz``), the in-process simulator
(:mod:`fathom.runner.sim`, the same cores as the services) and the core benchmark. The operators
are simulated (scripted humans and a move-and-wait person), not people.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
from numba import njit

from fathom.scenario import ROOT, Scenario, load_scenario

# (full, quick) sizes
SIZES = {
    "planar_cases": (50, 10),
    "discrepancy_cases": (50, 12),
    "cut_cases": (100, 20),
    "teleop_trials": (15, 4),
}
# The stated targets (the exit status of `fathom eval`). Reported without one: the time-indexed
# position RMSE (mostly timing; its time-aligned figure is reported beside it) and the coded
# stream's share of the 50 Hz packets (the kbit/s targets carry the bandwidth promise).
TARGETS = {
    "test_rmse_rot_rad": 0.1,
    "discrepancy_success": 1.0,
    "cut_completion": 0.99,
    "mixed_speedup_vs_direct": 5.0,
    "coded_uplink_kbps": 3.0,  # issue 12: mixed over GEO, all of the uplink
    "coded_downlink_kbps": 8.0,
    "coded_one_loss_max_mm": 15.0,  # the worst any one lost operator packet does to the path
}


# ---------------------------------------------------------------- 1. Sect. 5.3 reproduction RMSE
@njit(cache=True)
def time_aligned_rmse(a: np.ndarray, b: np.ndarray) -> float:
    """RMS distance between two paths (T, d) after dynamic time warping: the spatial part of a
    time-indexed RMSE (steps (1, 0), (0, 1), (1, 1); the mean is over the warping path)."""
    n, m = a.shape[0], b.shape[0]
    cost = np.full((n + 1, m + 1), np.inf)
    steps = np.zeros((n + 1, m + 1))
    cost[0, 0] = 0.0
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            c = 0.0
            for d in range(a.shape[1]):
                c += (a[i - 1, d] - b[j - 1, d]) ** 2
            best, length = cost[i - 1, j - 1], steps[i - 1, j - 1]
            if cost[i - 1, j] < best:
                best, length = cost[i - 1, j], steps[i - 1, j]
            if cost[i, j - 1] < best:
                best, length = cost[i, j - 1], steps[i, j - 1]
            cost[i, j] = best + c
            steps[i, j] = length + 1.0
    return np.sqrt(cost[n, m] / steps[n, m])


def reproduction_rmse(demos_file: Path, model_file: Path, n_train: int) -> dict:
    from fathom.commands.learn import load_dataset
    from fathom.tphsmm import TPHSMM
    from fathom.tphsmm import quaternion as quat

    demos, frames, _, _ = load_dataset(demos_file)
    model = TPHSMM.load(model_file)
    rows = []
    for k, (x, fs) in enumerate(zip(demos, frames)):
        plan = model.reproduce(fs, x[0], n_steps=len(x))
        pos = float(np.sqrt(np.mean(np.sum((plan.x[:, :3] - x[:, :3]) ** 2, axis=1))))
        rot = float(np.sqrt(np.mean(quat.angle_between(plan.x[:, 3:], x[:, 3:]) ** 2)))
        end = float(np.linalg.norm(plan.x[-1, :3] - x[-1, :3]))
        aligned = float(time_aligned_rmse(np.ascontiguousarray(plan.x[:, :3]), np.ascontiguousarray(x[:, :3])))
        rows.append({"demo": k, "set": "train" if k < n_train else "test", "pos_m": pos, "rot_rad": rot, "end_m": end,
                     "pos_time_aligned_m": aligned,
                     "plan": plan.x.tolist(), "demo_x": x.tolist()})

    def agg(which, field):
        vals = [r[field] for r in rows if r["set"] == which]
        return float(np.sqrt(np.mean(np.square(vals)))) if vals else float("nan")

    return {
        "train_pos_m": agg("train", "pos_m"), "train_rot_rad": agg("train", "rot_rad"),
        "test_pos_m": agg("test", "pos_m"), "test_rot_rad": agg("test", "rot_rad"),
        "train_pos_time_aligned_m": agg("train", "pos_time_aligned_m"), "test_pos_time_aligned_m": agg("test", "pos_time_aligned_m"),
        "rows": rows, "paper": {"train": [0.047, 0.31], "test": [0.053, 0.38]},
    }


# ---------------------------------------------------------------- 2. Sect. 4 planar
def planar_success(cases: int, seed: int = 0) -> dict:
    from fathom.planar import example, tasks
    from fathom.tphsmm import TPHSMM

    out = {}
    for n_frames in (2, 3):
        n_demos, K = example.SETUPS[n_frames]
        demos, frames, _ = tasks.make_task(n_frames, n_demos, seed=seed)
        model = TPHSMM(n_states=K, seed=seed).fit(demos, frames)
        rng = np.random.default_rng(seed + 100 + n_frames)
        ok_plan = ok_map = 0
        for _ in range(cases):
            op_scene = tasks.random_scene(n_frames, rng)
            rb_scene = example.changed_scene(op_scene, rng)
            op_path = tasks.demo_path(op_scene, 200, rng)
            _, mapped = model.mapper(op_scene.frames, rb_scene.frames).map(op_path)
            plan = model.reproduce(rb_scene.frames, mapped[0], 300).x
            goal = rb_scene.poses[1]
            good_plan, good_map = tasks.reached(plan, goal), tasks.reached(mapped, goal)
            if n_frames == 3:
                good_plan &= tasks.passes_between_lines(plan, rb_scene.poses[2])
                good_map &= tasks.passes_between_lines(mapped, rb_scene.poses[2])
            ok_plan += good_plan
            ok_map += good_map
        out[f"{n_frames}frames"] = {"cases": cases, "autonomous_success": ok_plan / cases, "mapped_success": ok_map / cases}
    return out


# ---------------------------------------------------------------- scenario cases (simulated)
def _moved_valve(rng: np.random.Generator, base: list[float], max_m: float, max_deg: float) -> list[float]:
    from fathom.tphsmm import quaternion as quat

    v = np.asarray(base, dtype=float)
    d = rng.normal(size=3)
    d *= rng.uniform(0, max_m) / np.linalg.norm(d)
    axis = rng.normal(size=3)
    q = quat.mul(quat.from_axis_angle(axis, np.radians(rng.uniform(-max_deg, max_deg))), v[3:])
    return np.concatenate([v[:3] + d, q]).tolist()


def _run_case(args) -> dict:
    os.environ.setdefault("MUJOCO_GL", "egl")
    from fathom.runner.sim import run_sim

    scenario_json, seed, video = args
    sc = Scenario.model_validate_json(scenario_json)
    r = run_sim(sc, seed=seed, video=video)
    d = asdict(r)
    d["modes"] = [list(m) for m in r.modes]
    return d


def _run_cases(scenarios: list[tuple[Scenario, int]], workers: int, progress, video: bool | None = None) -> list[dict]:
    """``video``: False skips rendering the direct mode's camera (it only adds to the traffic)."""
    jobs = [(sc.model_dump_json(), seed, video) for sc, seed in scenarios]
    results = []
    # fresh interpreters, not forks: a fork of a process that holds GL or Zenoh threads can
    # crash (EGL) or deadlock in the child
    os.environ.setdefault("MUJOCO_GL", "egl")
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        for i, r in enumerate(pool.map(_run_case, jobs), 1):
            results.append(r)
            if progress and (i % max(1, len(jobs) // 5) == 0 or i == len(jobs)):
                progress(f"  {i}/{len(jobs)} done")
    return results


def discrepancy_sweep(cases: int, workers: int, progress, seed: int = 0) -> dict:
    """Mixed teleop with the robot's valve moved up to 20 cm and turned up to 45 degrees."""
    base = load_scenario("mixed-geo")
    rng = np.random.default_rng(seed + 7)
    scs = []
    for i in range(cases):
        scene = base.scene.model_copy(update={"robot_valve": _moved_valve(rng, base.scene.operator_valve, 0.20, 45.0)})
        scs.append((base.model_copy(update={"scene": scene, "name": f"discrepancy-{i}"}), seed + i))
    res = _run_cases(scs, workers, progress)
    ok = [r["success"] for r in res]
    err = [r["grasp_pos_error_m"] for r in res if r["grasp_pos_error_m"] is not None]
    return {"cases": cases, "success_rate": float(np.mean(ok)), "grasp_error_m_mean": float(np.mean(err)) if err else None,
            "failures": [r["reason"] for r in res if not r["success"]][:10], "runs": res}


def cut_sweep(cases: int, workers: int, progress, seed: int = 0) -> dict:
    """Sect. 5.6: the link cut at a uniformly random moment of the task."""
    base = load_scenario("cut-midway")
    # the verdict is "the task got done": a cut in the last moments may find it already done
    base = base.model_copy(update={"success": base.success.model_copy(update={"require_autonomous": False})})
    rng = np.random.default_rng(seed + 11)
    scs = []
    for i in range(cases):
        link = base.link.model_copy(update={"cut_at_fraction": float(rng.uniform(0.02, 0.98))})
        scene = base.scene.model_copy(update={"robot_valve": _moved_valve(rng, base.scene.operator_valve, 0.10, 20.0)})
        scs.append((base.model_copy(update={"link": link, "scene": scene, "name": f"cut-{i}"}), seed + i))
    res = _run_cases(scs, workers, progress)
    done = [r for r in res if r["success"]]
    return {"cases": cases, "completion_rate": len(done) / cases,
            "finished_autonomously": sum(1 for r in done if r["autonomous"]) / cases,
            "time_to_complete_s_mean": float(np.mean([r["time_to_complete_s"] for r in done])) if done else None,
            "failures": [r["reason"] for r in res if not r["success"]][:10], "runs": res}


def _trials(base: Scenario, valves: list, prefix: str, seed: int) -> list[tuple[Scenario, int]]:
    """One scenario per robot valve pose, each with its own seed."""
    return [(base.model_copy(update={"scene": base.scene.model_copy(update={"robot_valve": v}), "name": f"{prefix}-{i}"}), seed + i)
            for i, v in enumerate(valves)]


def teleop_comparison(trials: int, workers: int, progress, seed: int = 0, reactions: tuple[float, ...] = ()) -> dict:
    """Sects. 5.4-5.5: direct teleop with video over GEO (move-and-wait) vs mixed teleop.
    ``reactions``: other reaction times of the simulated direct-teleop person to rerun its
    trials with (without video), to show how much the speed-up owes to that one parameter."""
    rng = np.random.default_rng(seed + 13)
    valves = [_moved_valve(rng, load_scenario("mixed-geo").scene.operator_valve, 0.08, 15.0) for _ in range(trials)]
    out = {}
    for mode, name in (("direct", "direct-geo"), ("mixed", "mixed-geo")):
        progress(f" {mode}: {trials} trials")
        res = _run_cases(_trials(load_scenario(name), valves, mode, seed), workers, progress)
        times = [r["time_to_complete_s"] for r in res if r["success"]]
        reach = [r["grasp_time_s"] for r in res if r["success"] and r["grasp_time_s"] is not None]
        dirs = [r["direction_change_rad"] for r in res if r["direction_change_rad"] is not None]
        tool_dirs = [r["tool_direction_change_rad"] for r in res if r.get("tool_direction_change_rad") is not None]
        out[mode] = {"trials": trials, "success_rate": float(np.mean([r["success"] for r in res])),
                     "reach_s_mean": _mean(reach), "reach_s_std": _std(reach),
                     "time_s_mean": _mean(times), "time_s_std": _std(times),
                     "direction_change_rad_mean": _mean(dirs), "tool_direction_change_rad_mean": _mean(tool_dirs),
                     "bandwidth": _mean_bandwidth(res), "runs": res}
    # The paper's trials end "once the handle is placed within the distance between the robot
    # fingers" (Sect. 5.4.2): the reach to the grasp, which is what its 58.9 s / 5.69 s time.
    # The target compares those; the whole task (turn included) is reported beside it.
    if out["direct"]["reach_s_mean"] and out["mixed"]["reach_s_mean"]:
        out["speedup"] = out["direct"]["reach_s_mean"] / out["mixed"]["reach_s_mean"]
    if out["direct"]["time_s_mean"] and out["mixed"]["time_s_mean"]:
        out["speedup_whole_task"] = out["direct"]["time_s_mean"] / out["mixed"]["time_s_mean"]
    out["paper"] = {"direct_s": [58.9, 24.4], "mixed_s": [5.69, 1.9]}
    direct = load_scenario("direct-geo")
    rows = []
    for reaction in reactions:
        base = direct.model_copy(update={"operator": direct.operator.model_copy(update={"reaction_s": reaction})})
        progress(f" direct, reaction {reaction} s: {trials} trials (no video)")
        res = _run_cases(_trials(base, valves, f"direct-r{reaction}", seed), workers, progress, video=False)
        reach = _mean([r["grasp_time_s"] for r in res if r["success"] and r["grasp_time_s"] is not None])
        rows.append({"reaction_s": reaction, "direct_reach_s_mean": reach,
                     "speedup": reach / out["mixed"]["reach_s_mean"] if reach and out["mixed"]["reach_s_mean"] else None})
    out["reaction_sensitivity"] = rows
    return out


def _mean(values: list[float]) -> float | None:
    return float(np.mean(values)) if values else None


def _std(values: list[float]) -> float | None:
    return float(np.std(values)) if values else None


def _mean_bandwidth(results: list[dict]) -> dict:
    out = {}
    for direction in ("uplink", "downlink"):
        kbps = [r["bandwidth"].get(direction, {}).get("kbit_s_mean", 0.0) for r in results]
        out[direction] = {"kbit_s_mean": float(np.mean(kbps)) if kbps else 0.0}
    return out


BANDWIDTH_MODES = ("mixed", "autonomous", "direct")


def bandwidth_by_profile(workers: int, progress, seed: int = 0, quick: bool = False) -> dict:
    """Traffic per engine mode on each link profile, from the link's accounting: a mixed run,
    a run whose operator asks for autonomy at the start (autonomous with the link up), and the
    direct baseline with its video; each mode's kbit/s is read from the run's delivery timeline
    while the engine was in it."""
    from fathom.services.link.profile import load_profile

    profiles = ["lab", "geo-vsat", "leo"] if quick else ["lab", "geo-vsat", "leo", "l-band", "degraded"]
    mixed, direct = load_scenario("mixed-geo"), load_scenario("direct-geo")
    auto = mixed.model_copy(update={"operator": mixed.operator.model_copy(update={"request_autonomous_at_s": 0.5})})
    runs = {"mixed": mixed, "autonomous": auto, "direct": direct}
    scs = [(sc.model_copy(update={"link": sc.link.model_copy(update={"profile": f"netem/{p}.yaml"}), "name": f"bw-{mode}-{p}"}), seed)
           for p in profiles for mode, sc in runs.items()]
    res = iter(_run_cases(scs, workers, progress))
    out = {}
    for p in profiles:
        prof = load_profile(ROOT / "netem" / f"{p}.yaml")
        row = {"capacity_kbps": {d: prof.direction(d).bandwidth_kbps for d in ("uplink", "downlink")}}
        for mode in runs:
            r = next(res)
            m = r["bandwidth_by_mode"].get(mode, {})
            row[mode] = {"success": r["success"], "seconds": m.get("seconds", 0.0),
                         "uplink": m.get("uplink_kbit_s", 0.0), "downlink": m.get("downlink_kbit_s", 0.0),
                         "grasp_time_s": r["grasp_time_s"]}
        out[p] = row
    return out


CODEC_PROFILES = ("lab", "geo-vsat", "leo", "l-band", "degraded", "geo-lossy")
# (row, codec, tolerances over the scenario's): "extrapolating" is the predictive codec without
# the playout lag, as shipped before it (3 mm, the loss hedge on), and "no wait" the
# interpolating one as shipped before the wait (it guesses what a lost packet held), for comparison
EXTRAPOLATING = {"lag_s": 0.0, "wait_s": 0.0, "pos_tol_m": 0.003, "hedge_factor": 3.0}
CODEC_VARIANTS = (("raw", "raw", {}), ("deadband", "deadband", {}),
                  ("extrapolating", "predictive", EXTRAPOLATING),
                  ("no wait", "predictive", {"wait_s": 0.0}),
                  ("predictive", "predictive", {}))
# the coders the single-loss probe replays (tolerances over the scenario's, as above): the hedge
# (a copy of the last packet once a receiver without it would be 2 tolerances off) beside them
PROBE_VARIANTS = (("extrapolating", EXTRAPOLATING),
                  ("no wait", {"wait_s": 0.0}),
                  ("no wait, hedge 2", {"wait_s": 0.0, "hedge_factor": 2.0}),
                  ("predictive", {}))


def codec_comparison(workers: int, progress, seed: int = 0, quick: bool = False) -> dict:
    """Issue 12: every codec of the operator stream (raw, deadband, predictive) on every link
    profile, the mixed-geo task on the same seeds: task result, operator packets against the
    50 Hz stream, traffic while mixed (the operator state's own share of the uplink), and the
    engine's reconstruction error against the operator's true stream. The seeds (100 + i) are
    not the ones the tolerances were chosen on (0-4)."""
    from fathom.services.link.profile import load_profile

    profiles = ("geo-vsat", "degraded", "geo-lossy") if quick else CODEC_PROFILES
    seeds = [seed + 100 + i for i in range(3)]
    # the targets are stated on geo-vsat's mean over the three seeds: quick runs them there too,
    # and the first seed alone on its other profiles
    profile_seeds = {p: seeds if p == "geo-vsat" or not quick else seeds[:1] for p in profiles}
    base = load_scenario("mixed-geo")

    def link(p, codec, tol):
        t = base.link.tolerances.model_copy(update=tol)
        return base.link.model_copy(update={"profile": f"netem/{p}.yaml", "codec": codec, "tolerances": t})

    scs = [(base.model_copy(update={"link": link(p, codec, tol), "name": f"codec-{name}-{p}"}), s)
           for p in profiles for name, codec, tol in CODEC_VARIANTS for s in profile_seeds[p]]
    names = [name for name, _, _ in CODEC_VARIANTS]
    res = iter(_run_cases(scs, workers, progress))
    out = {}
    for p in profiles:
        prof = load_profile(ROOT / "netem" / f"{p}.yaml")
        cap = prof.direction("uplink").bandwidth_kbps
        row = {"uplink_capacity_kbps": cap}
        for c in names:
            runs = [next(res) for _ in profile_seeds[p]]
            mixed = [r["bandwidth_by_mode"].get("mixed", {}) for r in runs]
            state = [r["bandwidth"]["uplink"]["keys"].get("fathom/operator/state", {}) for r in runs]
            rec = [r["link_coding"].get("reconstruction") or {} for r in runs]
            packets_s = [k.get("messages_s", 0.0) for k in state]
            row[c] = {
                "success_rate": float(np.mean([r["success"] for r in runs])),
                "time_s_mean": _mean([r["time_to_complete_s"] for r in runs if r["success"]]),
                "packet_ratio": _mean([r["link_coding"].get("packet_ratio", 1.0) for r in runs]),
                "operator_packets_s": _mean(packets_s),
                "operator_kbit_s": _mean([k.get("kbit_s", 0.0) for k in state]),
                "mixed_uplink_kbit_s": _mean([m.get("uplink_kbit_s", 0.0) for m in mixed]),
                "mixed_downlink_kbit_s": _mean([m.get("downlink_kbit_s", 0.0) for m in mixed]),
                "missed": int(sum(r["link_coding"].get("missed", 0) for r in runs)),
                "waited_s": float(sum(r["link_coding"].get("waited_s", 0.0) for r in runs)),
                "skipped_s": float(sum(r["link_coding"].get("skipped_s", 0.0) for r in runs)),
                "pos_rms_mm": float(np.sqrt(np.mean([x["pos_rms_mm"] ** 2 for x in rec]))) if all(rec) else None,
                "pos_max_mm": max(x["pos_max_mm"] for x in rec) if all(rec) else None,
                "rot_rms_deg": float(np.sqrt(np.mean([x["rot_rms_deg"] ** 2 for x in rec]))) if all(rec) else None,
                "rot_max_deg": max(x["rot_max_deg"] for x in rec) if all(rec) else None,
            }
            if cap:
                # the operator state's share of the uplink while mixed (its kbit/s over the run is
                # diluted by the hold before the operator starts, so take it per mixed second)
                secs = [m.get("seconds", 0.0) for m in mixed]
                byt = [k.get("bytes", 0) for k in state]
                per_s = [8 * b / s_ / 1000.0 for b, s_ in zip(byt, secs) if s_ > 0]
                row[c]["operator_share_of_uplink"] = _mean(per_s) / cap if per_s else None
        raw_t = row["raw"]["time_s_mean"]
        for c in names:
            t = row[c]["time_s_mean"]
            row[c]["time_vs_raw"] = t / raw_t - 1.0 if t and raw_t else None
        out[p] = row
    return {"seeds": seeds, "profile_seeds": profile_seeds, "profiles": out,
            "display": display_comparison(workers, progress, seeds[:1] if quick else seeds, quick),
            "one_loss": single_loss_comparison(seeds, progress)}


def single_loss_comparison(seeds: list[int], progress) -> dict:
    """Every coder of PROBE_VARIANTS on the scripted operator's true stream of each seed, with
    each packet lost in turn (``fathom.linkcode.loss_probe``): what the worst single loss costs,
    where a simulated link shows only the packets its seed drops. kbit/s: the operator stream
    alone, with geo-vsat's per-message costs (compact envelope, key id, modem overhead)."""
    from fathom.linkcode.loss_probe import probe_single_losses
    from fathom.services.link.profile import load_profile
    from fathom.services.operator.core import OperatorCore
    from fathom.tphsmm import TPHSMM
    from fathom.wire.auth import COMPACT_ENVELOPE_BYTES

    base = load_scenario("mixed-geo")
    model = TPHSMM.load(base.path(base.model))
    per_packet = COMPACT_ENVELOPE_BYTES + 2 + load_profile(ROOT / "netem" / "geo-vsat.yaml").overhead_bytes
    streams = []
    for s in seeds:
        plan = base.operator.model_copy(update={"seed": s})
        op = OperatorCore(plan, model, base.scene.operator_valve, robot_valve=base.scene.robot_valve)
        streams.append((*op.scripted_stream(), op.mapper.importance))
    out = {}
    for name, tol in PROBE_VARIANTS:
        progress(f"[eval]   one lost packet at a time: {name}")
        config = base.link.model_copy(update={"tolerances": base.link.tolerances.model_copy(update=tol)}).codec_config("predictive")
        rows = [probe_single_losses(config, ts, x, h, weights=w).summary(per_packet) for ts, x, h, w in streams]
        out[name] = {"kbit_s": _mean([r["kbit_s"] for r in rows]), "packets_s": _mean([r["packets_s"] for r in rows]),
                     "lossless_pos_rms_mm": float(np.sqrt(np.mean([r["lossless_pos_rms_mm"] ** 2 for r in rows]))),
                     "lossless_pos_max_mm": max(r["lossless_pos_max_mm"] for r in rows),
                     "one_lost_pos_median_mm": float(np.median([r["one_lost_pos_median_mm"] for r in rows])),
                     "one_lost_pos_max_mm": max(r["one_lost_pos_max_mm"] for r in rows),
                     "one_lost_rot_max_deg": max(r["one_lost_rot_max_deg"] for r in rows)}
    return out


# (row, the scenario's link.downlink over mixed-geo's): the full state alone at 1 Hz (as before
# the coded display) and at the direct mode's 5 Hz, and the coded tool pose as shipped
DISPLAY_VARIANTS = (("full state 1 Hz", {"codec": "raw", "full_state_hz": 1.0}),
                    ("full state 5 Hz", {"codec": "raw", "full_state_hz": 5.0}),
                    ("coded (shipped)", {}))
DISPLAY_PROFILES = ("geo-vsat", "leo", "degraded")


def display_comparison(workers: int, progress, seeds: list[int], quick: bool = False) -> dict:
    """Issue 12's downlink: the operator's view of the arm in mixed mode, per way of sending it,
    on held-out seeds: the arm's key and the whole downlink while mixed (kbit/s), and the pose
    shown against the arm's (at the time shown, and at a steady age), and its age."""
    profiles = ("geo-vsat",) if quick else DISPLAY_PROFILES
    base = load_scenario("mixed-geo")

    def link(p, dl):
        return base.link.model_copy(update={"profile": f"netem/{p}.yaml", "downlink": base.link.downlink.model_copy(update=dl)})

    scs = [(base.model_copy(update={"link": link(p, dl), "name": f"display-{name}-{p}"}), s)
           for p in profiles for name, dl in DISPLAY_VARIANTS for s in seeds]
    res = iter(_run_cases(scs, workers, progress))
    out = {}
    for p in profiles:
        row = {}
        for name, _ in DISPLAY_VARIANTS:
            runs = [next(res) for _ in seeds]
            shown = [r["link_coding"].get("downlink", {}).get("display") or {} for r in runs]
            ok = all(shown)
            row[name] = {
                "arm_kbit_s": _mean([r["bandwidth"]["downlink"]["keys"].get("fathom/arm/state/down", {}).get("kbit_s", 0.0) for r in runs]),
                "mixed_downlink_kbit_s": _mean([r["bandwidth_by_mode"].get("mixed", {}).get("downlink_kbit_s", 0.0) for r in runs]),
                "pos_rms_mm": float(np.sqrt(np.mean([x["pos_rms_mm"] ** 2 for x in shown]))) if ok else None,
                "pos_max_mm": max(x["pos_max_mm"] for x in shown) if ok else None,
                "age_mean_s": _mean([x["age_mean_s"] for x in shown]) if ok else None,
                "age_max_s": max(x["age_max_s"] for x in shown) if ok else None,
                "steady_rms_mm": float(np.sqrt(np.mean([x["pos_rms_mm_at_steady_age"] ** 2 for x in shown]))) if ok else None,
                "steady_max_mm": max(x["pos_max_mm_at_steady_age"] for x in shown) if ok else None,
            }
        out[p] = row
    return out


# ---------------------------------------------------------------- report
def run_eval(quick: bool = False, out_base: Path = ROOT / "eval", workers: int = 2, progress=print, seed: int = 0) -> tuple[dict, Path]:
    os.environ.setdefault("MUJOCO_GL", "egl")
    from fathom.tphsmm.bench import bench_core

    t0 = time.perf_counter()
    idx = 1 if quick else 0
    n = {k: v[idx] for k, v in SIZES.items()}
    stamp = datetime.now(timezone.utc).strftime("%Y%m%dT%H%M%S")
    out = Path(out_base) / f"{stamp}{'-quick' if quick else ''}"
    out.mkdir(parents=True, exist_ok=True)
    results: dict = {"quick": quick, "sizes": n, "targets": TARGETS, "simulated_operators": True}
    progress("[eval] 1/9 reproduction RMSE (Sect. 5.3)")
    results["rmse"] = reproduction_rmse(ROOT / "models" / "valve_demos.npz", ROOT / "models" / "valve.tphsmm", n_train=6)
    progress("[eval] 2/9 planar examples (Sect. 4)")
    results["planar"] = planar_success(n["planar_cases"], seed)
    progress(f"[eval] 3/9 discrepancy sweep, {n['discrepancy_cases']} cases (Sect. 3.5)")
    results["discrepancy"] = discrepancy_sweep(n["discrepancy_cases"], workers, progress, seed)
    progress(f"[eval] 4/9 link cut at a random moment, {n['cut_cases']} cases (Sect. 5.6)")
    results["cut"] = cut_sweep(n["cut_cases"], workers, progress, seed)
    progress(f"[eval] 5/9 direct vs mixed over GEO, {n['teleop_trials']} trials each (Sects. 5.4-5.5)")
    results["teleop"] = teleop_comparison(n["teleop_trials"], workers, progress, seed, reactions=() if quick else (0.5, 1.0, 2.0))
    progress("[eval] 6/9 bandwidth per link profile")
    results["bandwidth"] = bandwidth_by_profile(workers, progress, seed, quick)
    progress("[eval] 7/9 fitting and replanning times")
    results["bench_core"] = bench_core(repeats=5 if quick else 20)
    progress("[eval] 8/9 the operator stream's codecs on every link profile (issue 12)")
    results["codecs"] = codec_comparison(workers, progress, seed, quick)
    progress("[eval] 9/9 generalization of the learning core (fathom bench generalize)")
    from fathom.tphsmm.generalize import bench_generalize

    results["generalize"] = bench_generalize(quick=quick, out=out)
    results["wall_s"] = time.perf_counter() - t0
    results["checks"] = checks(results)
    (out / "results.json").write_text(json.dumps(_strip(results), indent=1))
    figures(results, out)
    (out / "report.md").write_text(report_md(results))
    return results, out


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
    """Issue 12's targets on the predictive codec (those its profiles allow to judge), as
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


def _strip(r: dict) -> dict:
    """results.json without the bulky per-run traces."""
    r = json.loads(json.dumps(r, default=float))
    for row in r["rmse"]["rows"]:
        row.pop("plan", None)
        row.pop("demo_x", None)
    for key in ("discrepancy", "cut"):
        for run in r[key]["runs"]:
            run.pop("bandwidth", None)
    for mode in ("direct", "mixed"):
        for run in r["teleop"][mode]["runs"]:
            run.pop("bandwidth", None)
    return r


def figures(r: dict, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Fig. 9-like: reproduced vs demonstrated positions for the test demos
    rows = [row for row in r["rmse"]["rows"] if row["set"] == "test"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for row in rows:
        plan, demo = np.asarray(row["plan"]), np.asarray(row["demo_x"])
        for a, ax in enumerate(axes):
            ax.plot(demo[:, a], "r-", lw=1)
            ax.plot(plan[:, a], "b-", lw=1)
    for row in r["rmse"]["rows"]:
        if row["set"] == "train":
            demo = np.asarray(row["demo_x"])
            for a, ax in enumerate(axes):
                ax.plot(demo[:, a], "k-", lw=0.5, alpha=0.5)
    for a, ax in enumerate(axes):
        ax.set_title(f"tool {'xyz'[a]} (m): train (black), test (red), model (blue)")
        ax.set_xlabel("step")
    fig.tight_layout()
    fig.savefig(out / "reproduction.png", dpi=100)
    plt.close(fig)
    # Fig. 11-like: time to complete and change of direction, direct vs mixed
    tele = r["teleop"]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    modes = ["direct", "mixed"]
    means = [tele[m].get("reach_s_mean") or 0 for m in modes]
    stds = [tele[m].get("reach_s_std") or 0 for m in modes]
    axes[1].bar(modes, means, yerr=stds, color=["tab:grey", "tab:blue"], ecolor="red")
    axes[1].set_ylabel("time to reach the handle (s)")
    x = np.arange(len(modes))
    axes[0].bar(x - 0.2, [tele[m]["direction_change_rad_mean"] or 0 for m in modes], 0.4, color="tab:grey", label="operator's hand")
    axes[0].bar(x + 0.2, [tele[m].get("tool_direction_change_rad_mean") or 0 for m in modes], 0.4, color="tab:blue", label="robot's tool")
    axes[0].set_xticks(x, modes)
    axes[0].set_ylabel("mean change of direction per cm (rad)")
    axes[0].legend()
    fig.suptitle("simulated operators over GEO")
    fig.tight_layout()
    fig.savefig(out / "teleop.png", dpi=100)
    plt.close(fig)
    # bandwidth per mode and profile, against the link's capacity
    bw = r["bandwidth"]
    names = list(bw)
    x = np.arange(len(names))
    fig, axes = plt.subplots(1, 2, figsize=(12, 3.8), sharey=True)
    for ax, direction in zip(axes, ("uplink", "downlink")):
        for k, mode in enumerate(BANDWIDTH_MODES):
            ax.bar(x + (k - 1) * 0.27, [max(bw[p][mode][direction], 1e-3) for p in names], 0.27, label=mode)
        caps = [bw[p]["capacity_kbps"][direction] for p in names]
        ax.scatter([i for i, c in enumerate(caps) if c], [c for c in caps if c], marker="_", s=900, color="k", label="link capacity")
        ax.set_yscale("log")
        ax.set_ylim(0.5, 3e4)
        ax.set_xticks(x, names)
        ax.set_title(direction)
    axes[0].set_ylabel("mean kbit/s while in the mode")
    axes[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(out / "bandwidth.png", dpi=100)
    plt.close(fig)


def _fmt(v, spec=".3f"):
    return "-" if v is None else format(v, spec)


def report_md(r: dict) -> str:
    rm, tele, c = r["rmse"], r["teleop"], r["checks"]
    mark = lambda ok: "met" if ok else "**not met**"  # noqa: E731
    lines = [
        f"# fathom evaluation{' (quick)' if r['quick'] else ''}",
        "",
        "All operators here are **simulated** (a scripted human in the local scene; a move-and-wait",
        "person for direct teleoperation), not the paper's volunteers. Runs use the in-process",
        "simulator on the same cores as the services. Wall time: " + f"{r['wall_s']:.0f} s.",
        "",
        "## 1. Reproduction RMSE (Sect. 5.3)",
        "",
        "| set | position (m) | orientation (rad) | paper | position, time-aligned (m) |",
        "|---|---:|---:|---|---:|",
        f"| train | {rm['train_pos_m']:.3f} | {rm['train_rot_rad']:.3f} | 0.047 / 0.31 | {rm['train_pos_time_aligned_m']:.3f} |",
        f"| test | {rm['test_pos_m']:.3f} | {rm['test_rot_rad']:.3f} | 0.053 / 0.38 | {rm['test_pos_time_aligned_m']:.3f} |",
        "",
        f"Target: test orientation <= {TARGETS['test_rmse_rot_rad']} rad ({mark(c['test_rmse_rot'])}), time-indexed as in the paper.",
        "The time-indexed position error has no target: most of it is timing: each demonstration pauses and",
        "changes pace at its own moments, which a reproduction from the frames alone cannot know; after",
        "dynamic time warping of the reproduction onto the demonstration (last column) what is left is the",
        "spatial error of the model's path.",
        "",
        "![reproduction](reproduction.png)",
        "",
        "## 2. Planar examples (Sect. 4)",
        "",
        "| task | cases | autonomous success | mapped operator success |",
        "|---|---:|---:|---:|",
    ]
    for k, v in r["planar"].items():
        lines.append(f"| {k} | {v['cases']} | {v['autonomous_success']:.0%} | {v['mapped_success']:.0%} |")
    d, cu = r["discrepancy"], r["cut"]
    lines += [
        "",
        "## 3. Discrepancy sweep (Sect. 3.5)",
        "",
        f"Mixed teleop over GEO, robot valve moved up to 20 cm and turned up to 45 degrees from the operator's: "
        f"**{d['success_rate']:.0%}** of {d['cases']} cases (target 100 %: {mark(c['discrepancy'])}); mean grasp error {_fmt(d['grasp_error_m_mean'], '.4f')} m.",
        "",
        "## 4. Link cut at a random moment (Sect. 5.6)",
        "",
        f"The task was completed in **{cu['completion_rate']:.0%}** of {cu['cases']} cases (target >= 99 %: {mark(c['cut'])}), "
        f"{cu['finished_autonomously']:.0%} of them by the engine on its own (a cut in the last moments finds the valve already turning); "
        f"mean time to finish {_fmt(cu['time_to_complete_s_mean'], '.1f')} s from the operator's start.",
        "",
        "## 5. Direct vs mixed teleoperation over GEO (Sects. 5.4-5.5)",
        "",
        "| mode | trials | success | reach to grasp (s) | whole task (s) | change of direction, hand / tool (rad) | up kbit/s | down kbit/s |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for m in ("direct", "mixed"):
        t = tele[m]
        lines.append(f"| {m} | {t['trials']} | {t['success_rate']:.0%} | {_fmt(t.get('reach_s_mean'), '.1f')} +- {_fmt(t.get('reach_s_std'), '.1f')} | "
                     f"{_fmt(t['time_s_mean'], '.1f')} +- {_fmt(t['time_s_std'], '.1f')} | "
                     f"{_fmt(t['direction_change_rad_mean'], '.2f')} / {_fmt(t.get('tool_direction_change_rad_mean'), '.2f')} | "
                     f"{t['bandwidth']['uplink']['kbit_s_mean']:.1f} | {t['bandwidth']['downlink']['kbit_s_mean']:.1f} |")
    lines += [
        "",
        f"Reaching the handle, mixed is **{_fmt(tele.get('speedup'), '.1f')}x** faster (target >= 5x: {mark(c['speedup'])}); "
        f"over the whole task (the 90 degree turn included) {_fmt(tele.get('speedup_whole_task'), '.1f')}x. "
        "The paper's volunteers, timed to the handle between the fingers as here: 58.9 +- 24.4 s direct, 5.69 +- 1.9 s mixed (10.4x).",
        "",
        "These are simulated people. The move-and-wait person aims every move at where the handle looks to be",
        "and waits for the delayed picture to settle; it is faster than the paper's volunteers (a conservative",
        "baseline) and its path is straighter: the change of direction (mean angle between successive 1 cm",
        "chords, of the operator's hand and of the robot's tool) does not reproduce the paper's coarse direct",
        "motions, since the volunteers' exploratory corrections are not modelled.",
        "",
    ]
    sens = tele.get("reaction_sensitivity") or []
    if len(sens) > 1:
        lines += [
            "The direct time is mostly moves and waits, so it scales with the person's reaction time (the time to",
            "judge the delayed picture of the arm at rest and decide the next move; 1 s by default, not fitted to",
            "the paper). The same trials, direct mode without its video (which only adds traffic), per reaction time:",
            "",
            "| reaction (s) | direct reach (s) | speed-up |",
            "|---:|---:|---:|",
        ]
        lines += [f"| {row['reaction_s']:.1f} | {_fmt(row['direct_reach_s_mean'], '.1f')} | {_fmt(row['speedup'], '.1f')}x |" for row in sens]
        lines.append("")
    lines += [
        "![teleop](teleop.png)",
        "",
        "## 6. Bandwidth per mode and link profile",
        "",
        "Mean kbit/s up / down while the engine was in each mode, from the link's accounting (messages as",
        "delivered, with authentication envelopes and the modem overhead): a mixed run, a run whose",
        "operator asks for autonomy at its start (autonomous with the link up) and the direct baseline",
        "with its 25 fps video. Direct mode also gives the time to the handle (s); * marks a failed run.",
        "",
        "| profile | capacity up / down | mixed | autonomous | direct | direct reach (s) |",
        "|---|---:|---:|---:|---:|---:|",
    ]

    def cap(v):
        return "unlimited" if v is None else f"{v:g}"

    for p, v in r["bandwidth"].items():
        cells = [f"{v[m]['uplink']:.1f} / {v[m]['downlink']:.1f}{'' if v[m]['success'] else ' *'}" for m in BANDWIDTH_MODES]
        lines.append(f"| {p} | {cap(v['capacity_kbps']['uplink'])} / {cap(v['capacity_kbps']['downlink'])} | {' | '.join(cells)} | "
                     f"{_fmt(v['direct']['grasp_time_s'], '.1f')} |")
    b = r["bench_core"]
    lines += [
        "",
        "![bandwidth](bandwidth.png)",
        "",
        "## 7. Fitting and replanning (fathom bench core)",
        "",
        "| fit (ms) | product (us) | forward T=200 (ms) | LQT gains (ms) | replan (ms) | h + map (us) |",
        "|---:|---:|---:|---:|---:|---:|",
        f"| {b['fit_ms']} | {b['product_us']} | {b['forward_ms_T200']} | {b['lqt_gains_ms']} | {b['replan_ms']} | {b['importance_map_us']} |",
        "",
        "The paper: ~3 s to fit, sampling below 1 ms.",
        "",
    ]
    lines += codec_md(r["codecs"])
    if "generalize" in r:
        from fathom.tphsmm.generalize import report_lines

        lines += report_lines(r["generalize"])
    return "\n".join(lines)


def codec_md(c: dict) -> list[str]:
    lines = [
        "## 8. Coding the operator stream (issue 12)",
        "",
        f"The mixed-geo task on every link profile with each codec of the operator stream (seeds {c['seeds']}"
        + ("" if len({len(v) for v in c.get("profile_seeds", {}).values()}) <= 1 else
           "; " + ", ".join(f"{p}: {v}" for p, v in c["profile_seeds"].items())) + "): raw",
        "50 Hz states, a deadband (the receiver holds the last sample), the extrapolating predictive codec",
        "(both ends extrapolate the last sample with the velocity, acceleration and turn rate it carries;",
        "3 mm, loss hedge), the interpolating one without the wait (the engine plays the stream the",
        "scenario's `lag_s` behind and interpolates between knots; h_t from the shared model; past its newest",
        "knot it extrapolates, whatever was lost) and the predictive codec as shipped (the same, but it",
        "extrapolates at most `wait_s` and then waits, and plays past what lost packets held). Packets: the",
        "share of the 50 Hz samples sent. Uplink / downlink: kbit/s",
        "while mixed, everything on the link (the operator's frames; the link's heartbeats where a direction idles). Operator",
        "share: the operator state's kbit/s while mixed over the uplink's capacity. Error: the engine's",
        "reconstruction against the operator's true stream, RMS / max. Time: to complete, against raw.",
        "Missed: packets lost over the seeds; waited: the engine's playout behind its nominal clock (s).",
        "",
        "| profile | codec | success | time (s) | vs raw | packets | up / down kbit/s | operator share | error mm | error deg | missed / waited |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for p, row in c["profiles"].items():
        for name in (n for n, _, _ in CODEC_VARIANTS):
            v = row[name]
            share = v.get("operator_share_of_uplink")
            err_mm = "-" if v["pos_rms_mm"] is None else f"{v['pos_rms_mm']:.2f} / {v['pos_max_mm']:.1f}"
            err_deg = "-" if v["rot_rms_deg"] is None else f"{v['rot_rms_deg']:.2f} / {v['rot_max_deg']:.1f}"
            vs = "-" if v["time_vs_raw"] is None else f"{100 * v['time_vs_raw']:+.1f} %"
            lines.append(f"| {p} | {name} | {100 * v['success_rate']:.0f} % | {_fmt(v['time_s_mean'], '.2f')} | {vs} | "
                         f"{100 * v['packet_ratio']:.1f} % | {v['mixed_uplink_kbit_s']:.1f} / {v['mixed_downlink_kbit_s']:.1f} | "
                         f"{'-' if share is None else f'{100 * share:.1f} %'} | {err_mm} | {err_deg} | "
                         f"{v['missed']} / {v.get('waited_s', 0.0):.1f} |")
    lines.append("")
    if c.get("one_loss"):
        lines += [
            "One lost packet at a time (`fathom.linkcode.loss_probe`): the scripted operator's true stream of each",
            "seed, coded once and received over a fixed 0.3 s delay with each packet lost in turn (and none). A",
            "simulated link shows the packets its seed drops; this is the worst any one loss does. kbit/s: the",
            "operator stream alone, with geo-vsat's per-message costs. Errors: position, against the true stream.",
            "",
            "| coder | packets / s | kbit/s | no loss: RMS / max mm | one lost: median / worst mm | one lost: worst deg |",
            "|---|---:|---:|---:|---:|---:|",
        ]
        for name, v in c["one_loss"].items():
            lines.append(f"| {name} | {v['packets_s']:.2f} | {v['kbit_s']:.2f} | {v['lossless_pos_rms_mm']:.2f} / "
                         f"{v['lossless_pos_max_mm']:.1f} | {v['one_lost_pos_median_mm']:.1f} / {v['one_lost_pos_max_mm']:.1f} | "
                         f"{v['one_lost_rot_max_deg']:.1f} |")
        lines.append("")
    if c.get("display"):
        lines += [
            f"The downlink in mixed mode: the operator's view of the arm (seeds {min(c.get('profile_seeds', {}).values(), key=len, default=c['seeds'])}), sent as the full arm state alone",
            "or as the arm's tool pose coded the same way (knots where the display, 0.25 s behind, would be off by",
            "3 mm or 2 degrees; the full state every 5 s beside it). Shown: the displayed pose against the arm at the",
            "time it shows, RMS / max; age: how old that is; at a steady age: against the arm at the least age seen",
            "(what a held copy costs while it ages).",
            "",
            "| profile | display | arm key kbit/s | downlink kbit/s | shown mm | age s (mean / max) | at a steady age mm |",
            "|---|---|---:|---:|---:|---:|---:|",
        ]
        for p, row in c["display"].items():
            for name, v in row.items():
                shown = "-" if v["pos_rms_mm"] is None else f"{v['pos_rms_mm']:.2f} / {v['pos_max_mm']:.1f}"
                age = "-" if v["age_mean_s"] is None else f"{v['age_mean_s']:.2f} / {v['age_max_s']:.2f}"
                steady = "-" if v["steady_rms_mm"] is None else f"{v['steady_rms_mm']:.1f} / {v['steady_max_mm']:.1f}"
                lines.append(f"| {p} | {name} | {v['arm_kbit_s']:.2f} | {v['mixed_downlink_kbit_s']:.1f} | {shown} | {age} | {steady} |")
        lines.append("")
    return lines
