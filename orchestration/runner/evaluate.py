"""``fathom eval``: the paper's evaluations, reproduced on simulated operators (Sect. 4-5).

Writes ``eval/<id>/report.md``, figures and ``results.json``. Every number comes from a run
made here: recorded valve demonstrations (``models/valve_demos.npz``), the in-process simulator
(:mod:`fathom.orchestration.runner.sim`, the same cores as the services) and the core benchmark. The operators
are simulated (scripted humans and a move-and-wait person), not people.
"""

from __future__ import annotations

import json
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
from numba import njit

from fathom.environment import library_default
from fathom.scenario import ROOT, Scenario, load_scenario

from .eval_verdicts import TARGETS, checks, codec_checks, verdicts  # noqa: F401 (the eval's public names)

# (full, quick) sizes
SIZES = {
    "planar_cases": (50, 10),
    "discrepancy_cases": (50, 12),
    "cut_cases": (100, 20),
    "teleop_trials": (15, 4),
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
    from fathom.dataset import load_dataset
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
    library_default("MUJOCO_GL", "egl")
    from fathom.orchestration.runner.sim import run_sim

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
    library_default("MUJOCO_GL", "egl")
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
    """Every codec of the operator stream (raw, deadband, predictive) on every link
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
    """The coded downlink: the operator's view of the arm in mixed mode, per way of sending it,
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


# ---------------------------------------------------------------- the whole evaluation
def run_eval(quick: bool = False, out_base: Path = ROOT / "eval", workers: int = 2, progress=print, seed: int = 0) -> tuple[dict, Path]:
    library_default("MUJOCO_GL", "egl")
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
    progress("[eval] 8/9 the operator stream's codecs on every link profile")
    results["codecs"] = codec_comparison(workers, progress, seed, quick)
    progress("[eval] 9/9 generalization of the learning core (fathom bench generalize)")
    from fathom.tphsmm.generalize import bench_generalize

    results["generalize"] = bench_generalize(quick=quick, out=out)
    results["wall_s"] = time.perf_counter() - t0
    results["checks"] = checks(results)
    from .eval_figures import figures
    from .eval_report import report_md

    (out / "results.json").write_text(json.dumps(_strip(results), indent=1))
    figures(results, out)
    (out / "report.md").write_text(report_md(results))
    return results, out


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
