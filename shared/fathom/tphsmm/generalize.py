"""Generalization benchmark of the learning core: ``fathom bench generalize``.

Three task sets, each with the TP-HSMM (full EM, and the paper's method) beside two
references run on the same splits (:mod:`fathom.tphsmm.references`): the time-aligned
per-step product (an oracle that knows the time index) and time-driven TP-GMR.

(a) ``synthetic``: a seeded pose task of our own (7-D [p, q], 200 steps, two frames - a start
    and a goal pose - each moved ~10 cm and turned ~0.2 rad per demo; the motion lifts in the
    start frame, crosses, approaches and ends at an offset in the goal frame, at a pace of its
    own). N = 4, 6, 10 training demos; the test frames are new draws no demo had.
    Hyper-parameters were chosen on the tuning seeds (0-2); the figures are on REPORT_SEEDS.
(b) ``letters``: leave-one-out on the 2Dletters sets (frames at each letter's first and last
    point); C was the tuning letter, S is reported (C is listed too, marked). Every method's
    number of states or components (LETTER_K) was chosen by one rule on C: the lowest median
    leave-one-out RMSE over K in LETTER_GRID (:func:`choose_letter_k` reruns it); time-driven
    GMR with the benchmark's 5 components is kept beside it as "gmr_5".
(c) ``valve``: leave-one-out on the recorded valve demos (models/valve_demos.npz).
"""

from __future__ import annotations

import time
import warnings
from pathlib import Path

import numpy as np

from fathom.tphsmm import quaternion as quat
from fathom.tphsmm.families import REPORT_SEEDS as REPORT_SEEDS_FAMILIES
from fathom.tphsmm.frames import Frame

TUNING_SEEDS = (0, 1, 2)
REPORT_SEEDS = (100, 101, 102, 103, 104)
N_DEMOS = (4, 6, 10)
N_TEST = 5  # held-out frame pairs per seed
T = 200
METHODS = ("tphsmm", "tphsmm_expected", "tphsmm_mix", "tphsmm_paper", "oracle", "gmr")
# the letters: each method's K, chosen on the tuning letter C by the lowest median LOO RMSE over
# LETTER_GRID (choose_letter_k; measured: see the README). A letter's curves need many short
# states, a pose task's phases few (the synthetic and valve sets keep 5).
LETTER_GRID = (5, 10, 15, 20, 25, 30)
LETTER_K = {"tphsmm": 15, "tphsmm_expected": 30, "tphsmm_mix": 30, "tphsmm_mix_hsmm": 10, "tphsmm_mix_lqt": 20,
            "tphsmm_paper": 10, "gmr": 30}
LETTER_METHODS = ("tphsmm", "tphsmm_expected", "tphsmm_mix", "tphsmm_mix_hsmm", "tphsmm_mix_lqt", "tphsmm_paper",
                  "oracle", "gmr", "gmr_5")
LETTER_STATES = LETTER_K["tphsmm_mix"]  # the chosen TP-HSMM retrieval's K
REFERENCE_STATES = 5  # the benchmark's GMR setting, kept as "gmr_5"


# ---------------------------------------------------------------- (a) the synthetic pose task
def _random_turn(rng, angle_mean: float = 0.2) -> np.ndarray:
    axis = rng.normal(size=3)
    return quat.from_axis_angle(axis / np.linalg.norm(axis), rng.uniform(0.5, 1.5) * angle_mean)


def _random_pose(rng, p0, q0, move: float = 0.1) -> np.ndarray:
    d = rng.normal(size=3)
    p = np.asarray(p0) + d / np.linalg.norm(d) * rng.uniform(0.5, 1.5) * move
    return np.concatenate([p, quat.mul(_random_turn(rng), q0)])


START_P, START_Q = np.array([0.3, -0.2, 0.1]), quat.from_axis_angle([0, 0, 1], 0.0)
GOAL_P, GOAL_Q = np.array([0.6, 0.25, 0.05]), quat.from_axis_angle([0, 0, 1], np.pi / 2)
LIFT = np.array([0.0, 0.0, 0.12])  # in the start frame
APPROACH = np.array([-0.12, 0.0, 0.05])  # in the goal frame
END = np.array([-0.03, 0.0, 0.0])  # in the goal frame: the motion ends at an offset
END_TURN = quat.from_axis_angle([0, 1, 0], 0.3)  # the tool's orientation in the goal frame


def _mj(s):
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def pose_task_demo(start: np.ndarray, goal: np.ndarray, rng, n_steps: int = T, noise: float = 1e-3) -> np.ndarray:
    """One demonstration (T, 7) between a start and a goal frame pose, at a pace of its own."""
    Rs, Rg = quat.to_rotation_matrix(start[3:]), quat.to_rotation_matrix(goal[3:])
    pts = [start[:3], start[:3] + Rs @ (LIFT * rng.uniform(0.85, 1.15)),
           goal[:3] + Rg @ (APPROACH * rng.uniform(0.85, 1.15)), goal[:3] + Rg @ END]
    fr = np.array([rng.uniform(0.15, 0.22), rng.uniform(0.3, 0.4), rng.uniform(0.18, 0.25)])
    lengths = np.maximum(np.round(fr * n_steps).astype(int), 2)
    hold = n_steps - lengths.sum()
    bulge = rng.normal(0, 0.02, 3)
    segs = []
    for k, n in enumerate(lengths):
        s = _mj(np.linspace(0, 1, n + 1)[1:])[:, None]
        seg = pts[k] + (pts[k + 1] - pts[k]) * s
        if k == 1:
            seg = seg + np.sin(np.pi * s) * bulge  # the crossing bends its own way
        segs.append(seg)
    p = np.vstack([pts[0][None], *segs, np.repeat(pts[3][None], hold - 1, axis=0)])
    q0, q1 = start[3:], quat.mul(goal[3:], END_TURN)
    q1 = quat.align_hemisphere(q1, q0)
    r = quat.log(quat.mul(q1, quat.conj(q0)))
    progress = _mj(np.clip(np.arange(n_steps) / max(lengths.sum(), 1), 0, 1))
    q = quat.mul(quat.exp(progress[:, None] * r), q0)
    p = p + rng.normal(0, noise, p.shape)
    q = quat.make_continuous(quat.normalize(q + rng.normal(0, noise, q.shape)))
    return np.concatenate([p, q], axis=1)


def pose_task(n_demos: int, seed: int, n_test: int = N_TEST):
    """(train demos, train frames, test demos, test frames) of the synthetic pose task."""
    rng = np.random.default_rng(seed)

    def draw(n):
        demos, frames = [], []
        for _ in range(n):
            s, g = _random_pose(rng, START_P, START_Q), _random_pose(rng, GOAL_P, GOAL_Q)
            demos.append(pose_task_demo(s, g, rng))
            frames.append([Frame.from_pose(s), Frame.from_pose(g)])
        return demos, frames

    train = draw(n_demos)
    test = draw(n_test)  # frames no training demo had
    return train[0], train[1], test[0], test[1]


# ---------------------------------------------------------------- methods and metrics
def _errors(x: np.ndarray, y: np.ndarray) -> dict:
    """Time-indexed errors of a reproduction x against a demonstration y."""
    out = {"rmse": float(np.sqrt(np.mean(np.sum((x[:, :3] - y[:, :3]) ** 2, axis=1)))) if x.shape[1] == 7
           else float(np.sqrt(np.mean(np.sum((x - y) ** 2, axis=1)))),
           "final": float(np.linalg.norm((x[-1] - y[-1])[:3] if x.shape[1] == 7 else x[-1] - y[-1]))}
    if x.shape[1] == 7:
        out["rot_rmse"] = float(np.sqrt(np.mean(quat.angle_between(x[:, 3:], y[:, 3:]) ** 2)))
    return out


def _fit_all(demos, frames, n_states: int, dt: float):
    from fathom.tphsmm import TPHSMM
    from fathom.tphsmm.references import TimeGMR

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the paper's fit warns on few demos; its figures say it
        models = {
            "tphsmm": TPHSMM(n_states=n_states, dt=dt).fit(demos, frames),
            "tphsmm_paper": TPHSMM(n_states=n_states, dt=dt, method="paper").fit(demos, frames),
        }
    models["gmr"] = TimeGMR(n_states=n_states).fit(demos, frames)
    return models


def _reproduce_all(models, demos, frames, x0, new_frames, n_steps: int) -> dict:
    from fathom.tphsmm.references import per_step_product

    out = {k: models[k].reproduce(new_frames, x0, n_steps=n_steps).x for k in ("tphsmm", "tphsmm_paper")}
    out["tphsmm_expected"] = models["tphsmm"].expected(new_frames, x0, n_steps=n_steps)[0]
    out["tphsmm_mix"] = models["tphsmm"].retrieve(new_frames, n_steps)[0]
    out["oracle"] = per_step_product(demos, frames, new_frames)
    out["gmr"] = models["gmr"].predict(new_frames, n_steps)
    return out


def _letter_reproductions(demos, frames, x0, new_frames, n_steps: int, ks: dict, dt: float) -> dict:
    """Every letter method at its own K (``ks``: method -> K; "gmr_5" is GMR with 5)."""
    from fathom.tphsmm import TPHSMM
    from fathom.tphsmm.references import TimeGMR, per_step_product

    fitted: dict = {}

    def tphsmm(K, method="em"):
        if (K, method) not in fitted:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                fitted[K, method] = TPHSMM(n_states=K, dt=dt, method=method).fit(demos, frames)
        return fitted[K, method]

    runs = {
        "tphsmm": lambda K: tphsmm(K).reproduce(new_frames, x0, n_steps=n_steps).x,
        "tphsmm_expected": lambda K: tphsmm(K).expected(new_frames, x0, n_steps=n_steps)[0],
        "tphsmm_mix": lambda K: tphsmm(K).retrieve(new_frames, n_steps)[0],
        "tphsmm_mix_hsmm": lambda K: tphsmm(K).retrieve(new_frames, n_steps, source="durations")[0],
        "tphsmm_mix_lqt": lambda K: tphsmm(K).retrieve(new_frames, n_steps, x0=x0)[0],
        "tphsmm_paper": lambda K: tphsmm(K, "paper").reproduce(new_frames, x0, n_steps=n_steps).x,
        "gmr": lambda K: TimeGMR(n_states=K).fit(demos, frames).predict(new_frames, n_steps),
    }
    out = {}
    for name, K in ks.items():
        out[name] = runs["gmr" if name == "gmr_5" else name](K)
    out["oracle"] = per_step_product(demos, frames, new_frames)
    return out


def _summary(rows: list[dict]) -> dict:
    """Median over the rows of each method's metrics."""
    out = {}
    for m in rows[0]:
        keys = rows[0][m].keys()
        out[m] = {k: float(np.median([r[m][k] for r in rows])) for k in keys}
    return out


def synthetic(seeds=REPORT_SEEDS, n_demos=N_DEMOS, n_states: int = 5, keep: list | None = None) -> dict:
    results = {}
    for N in n_demos:
        held, train, chains = [], [], []
        for seed in seeds:
            demos, frames, tests, test_frames = pose_task(N, seed)
            models = _fit_all(demos, frames, n_states, 0.01)
            same_chain = all(_chain(models["tphsmm"].decode(d, f)) == list(range(n_states)) for d, f in zip(demos, frames))
            chains.append(same_chain)
            seed_rows = []
            for y, fs in zip(tests, test_frames):
                plans = _reproduce_all(models, demos, frames, y[0], fs, len(y))
                seed_rows.append({m: _errors(plans[m], y) for m in plans})
                if keep is not None and N == n_demos[len(n_demos) // 2] and seed == seeds[0] and len(keep) < 3:
                    keep.append((y, plans))
            held.append(_summary(seed_rows))
            tr = []
            for y, fs in zip(demos, frames):
                plans = _reproduce_all(models, demos, frames, y[0], fs, len(y))
                tr.append({m: _errors(plans[m], y) for m in plans})
            train.append(_summary(tr))
        results[f"N{N}"] = {"held_out": _summary(held), "train": _summary(train), "same_chain_all_seeds": bool(all(chains))}
    return {"seeds": list(seeds), "n_test_per_seed": N_TEST, "n_states": n_states, "by_n": results}


def _chain(states) -> list[int]:
    return [int(s) for k, s in enumerate(states) if k == 0 or s != states[k - 1]]


# ---------------------------------------------------------------- (b) 2Dletters, (c) valve
def data_dir() -> Path:
    """The public data sets: $FATHOM_SHARED_DATA (or $FATHOM_DATA_DIR), else ../shared/data."""
    from fathom.environment import environment
    from fathom.scenario import project_root

    env = environment()
    given = env.shared_data or env.data_dir
    return given if given else project_root().parent / "shared" / "data"


def _leave_one_out(demos, frames, n_states: int, dt: float, keep: list | None = None, ks: dict | None = None) -> dict:
    """Median errors with each demo held out in turn; ``ks``: the letters' per-method K."""
    rows = []
    for k in range(len(demos)):
        tr = [i for i in range(len(demos)) if i != k]
        d, f = [demos[i] for i in tr], [frames[i] for i in tr]
        if ks is None:
            plans = _reproduce_all(_fit_all(d, f, n_states, dt), d, f, demos[k][0], frames[k], len(demos[k]))
        else:
            plans = _letter_reproductions(d, f, demos[k][0], frames[k], len(demos[k]), ks, dt)
        rows.append({m: _errors(plans[m], demos[k]) for m in plans})
        if keep is not None and len(keep) < 3:
            keep.append((demos[k], plans))
    return {"n_demos": len(demos), **_summary(rows)}


def _letter(name: str):
    pos = np.load(data_dir() / f"2Dletters_{name}.npz", allow_pickle=False)["pos"]
    demos = [pos[m] for m in range(len(pos))]
    return demos, [[Frame(np.eye(2), x[0]), Frame(np.eye(2), x[-1])] for x in demos]


def letters(ks: dict | None = None, keep: dict | None = None) -> dict:
    ks = {**LETTER_K, "gmr_5": REFERENCE_STATES} if ks is None else ks
    folder = data_dir()
    out = {"data_dir": str(folder), "tuning_letter": "C", "reported_letter": "S", "k": dict(ks)}
    files = sorted(folder.glob("2Dletters_*.npz")) if folder.is_dir() else []
    if not files:
        return {**out, "skipped": f"no 2Dletters_*.npz in {folder} (set FATHOM_SHARED_DATA)"}
    for path in files:
        name = path.stem.split("_", 1)[1]
        demos, frames = _letter(name)
        k = keep.setdefault(name, []) if keep is not None else None
        out[name] = _leave_one_out(demos, frames, 0, 0.01, k, ks)
    return out


def choose_letter_k(grid=LETTER_GRID, letter: str = "C") -> dict:
    """The rule LETTER_K came from, on the tuning letter only: for each method, the K in
    ``grid`` with the lowest median leave-one-out RMSE. Returns {"k": method -> K,
    "rmse": method -> {K: RMSE}} (minutes of CPU: not part of the benchmark run)."""
    demos, frames = _letter(letter)
    names = [m for m in LETTER_K]
    table = {m: {} for m in names}
    for K in grid:
        r = _leave_one_out(demos, frames, 0, 0.01, None, {m: K for m in names})
        for m in names:
            table[m][K] = r[m]["rmse"]
    return {"k": {m: min(grid, key=lambda K: (table[m][K], K)) for m in names}, "rmse": table}


def valve(n_states: int = 5, keep: list | None = None) -> dict:
    from fathom.dataset import load_dataset
    from fathom.scenario import project_root

    demos, frames, _, dt = load_dataset(project_root() / "models" / "valve_demos.npz")
    return _leave_one_out(demos, frames, n_states, dt, keep)


# ---------------------------------------------------------------- plots and the command
NAMES = {"tphsmm": "TP-HSMM (EM) plan", "tphsmm_expected": "TP-HSMM expected over timings",
         "tphsmm_mix": "TP-HSMM mixture over timings", "tphsmm_mix_hsmm": "TP-HSMM mixture over forward variable",
         "tphsmm_mix_lqt": "TP-HSMM mixture over timings, LQT-tracked", "tphsmm_paper": "TP-HSMM (paper)",
         "oracle": "per-step product (oracle)", "gmr": "time-driven TP-GMR", "gmr_5": "time-driven TP-GMR, 5 components"}
def plots(kept: dict, out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    colors = ["C0", "C1", "C2", "C3", "C4", "C5", "C6", "C9", "C8"]  # C7 (grey) is the held-out demo's
    style = {m: (c, ls, NAMES[m]) for m, c, ls in zip(LETTER_METHODS, colors, ["-", "-", "-", "--", "--", "--", ":", "-.", "-."])}
    written = []
    for name, cases in kept.items():
        if not cases:
            continue
        fig, axes = plt.subplots(1, len(cases), figsize=(4.2 * len(cases), 3.8), squeeze=False)
        for ax, (y, plans) in zip(axes[0], cases):
            ax.plot(y[:, 0], y[:, 1], "k", lw=2.5, alpha=0.35, label="held-out demo")
            for m, x in plans.items():
                c, ls, label = style[m]
                ax.plot(x[:, 0], x[:, 1], color=c, ls=ls, lw=1.3, label=label)
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_xlabel("x")
            ax.set_ylabel("y")
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"generalize: {name}, reproductions against held-out demos (x-y)")
        fig.tight_layout()
        path = out / f"generalize_{name}.png"
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(str(path))
    return written


def bench_generalize(quick: bool = False, out: Path | None = None, progress=None) -> dict:
    """All three task sets; ``quick`` (``fathom eval --quick``): two report seeds, N = 6 only,
    K = 3, 5, 8 for the families, and no letters (their leave-one-out fits 15-30 states on
    each of 10 folds, ~30 s: the run without ``quick`` has them)."""
    from fathom.scenario import project_root

    say = progress or (lambda msg: None)
    t0 = time.perf_counter()
    kept: dict = {"synthetic": []}
    say("synthetic pose task")
    seeds = REPORT_SEEDS[:2] if quick else REPORT_SEEDS
    res = {"synthetic": synthetic(seeds, (6,) if quick else N_DEMOS, keep=kept["synthetic"])}
    letter_keep: dict = {}
    if quick:
        res["letters"] = {"skipped": "left out of the quick run (fathom bench generalize without --quick runs them)"}
    else:
        say("2Dletters leave-one-out")
        res["letters"] = letters(keep=letter_keep)
    for name, cases in letter_keep.items():
        kept[f"letter_{name}"] = cases
    say("pose-task families")
    from fathom.tphsmm.bench_families import families

    res["families"] = families(seeds=REPORT_SEEDS_FAMILIES[:2] if quick else REPORT_SEEDS_FAMILIES,
                               ks=(3, 5, 8) if quick else tuple(range(3, 11)), progress=say)
    say("valve demos leave-one-out")
    kept["valve"] = []
    res["valve"] = valve(keep=kept["valve"])
    res["plots"] = plots(kept, Path(out) if out else project_root() / "eval" / "generalize")
    res["wall_s"] = round(time.perf_counter() - t0, 1)
    res["quick"] = quick
    return res


def report_lines(r: dict) -> list[str]:
    """The ``fathom eval`` report's section: median errors beside the two references."""
    names = NAMES
    syn = r["synthetic"]
    lines = ["## 9. Generalization of the learning core (fathom bench generalize)", "",
             f"(a) Synthetic pose task, held-out frames, median over seeds {syn['seeds']} "
             f"({syn['n_test_per_seed']} test frame pairs each; hyper-parameters chosen on seeds {list(TUNING_SEEDS)}).",
             "Position RMSE / final position error (m) / orientation RMSE (rad); training demos in their own frames: RMSE.", "",
             "| N | " + " | ".join(names[m] for m in METHODS) + " | TP-HSMM train | one chain |",
             "|---|" + "---:|" * (len(METHODS) + 2)]
    for key, v in syn["by_n"].items():
        held = v["held_out"]
        cells = [f"{held[m]['rmse']:.3f} / {held[m]['final']:.3f} / {held[m]['rot_rmse']:.3f}" for m in METHODS]
        lines.append(f"| {key[1:]} | {' | '.join(cells)} | {v['train']['tphsmm']['rmse']:.3f} | {'yes' if v['same_chain_all_seeds'] else 'no'} |")
    let = r["letters"]
    lines += ["", "(b) 2Dletters, leave-one-out, median RMSE (data units; C was the tuning letter; each method's K, "
              "chosen on C by the lowest LOO RMSE, in brackets):", ""]
    if "skipped" in let:
        lines.append(f"skipped: {let['skipped']}")
    else:
        cols = LETTER_METHODS
        ks = let.get("k", {})
        lines += ["| letter | " + " | ".join(names[m] + (f" [{ks[m]}]" if m in ks else "") for m in cols) + " |",
                  "|---|" + "---:|" * len(cols)]
        for name in sorted(k for k in let if isinstance(let[k], dict) and k != "k"):
            lines.append(f"| {name}{' (tuning)' if name == let['tuning_letter'] else ''} | "
                         + " | ".join(f"{let[name][m]['rmse']:.3f}" if m in let[name] else "-" for m in cols) + " |")
    v = r["valve"]
    lines += ["", f"(c) Valve demos, leave-one-out ({v['n_demos']} demos), position RMSE / final (m) / orientation RMSE (rad):", "",
              "| " + " | ".join(names[m] for m in METHODS) + " |", "|" + "---:|" * len(METHODS),
              "| " + " | ".join(f"{v[m]['rmse']:.3f} / {v[m]['final']:.4f} / {v[m]['rot_rmse']:.3f}" for m in METHODS) + " |", ""]
    if "families" in r:
        from fathom.tphsmm.bench_families import report_lines as family_lines

        lines += family_lines(r["families"])
    lines += [f"![{p.rsplit('/', 1)[-1]}]({p.rsplit('/', 1)[-1]})" for p in r.get("plots", [])] + [""]
    return lines
