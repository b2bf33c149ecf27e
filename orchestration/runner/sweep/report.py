"""A sweep's report: ``RUN/report.md`` and its figures, from ``RUN/results.parquet``.

Success rate over each varied parameter and over each pair (heat maps), the time-to-complete
and grasp-error distributions, and the failed and crashed cases, each with the command that
replays it alone and, where the sweep recorded it, its Rerun recording. Continuous parameters
are cut into equal-width bins over the spec's range; grid and choice values are their own bins.
"""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np

from fathom.orchestration.runner.sweep.spec import Choice, Grid, Integers, SweepSpec, Uniform
from fathom.orchestration.runner.sweep.store import param_column, read_results, run_spec

N_BINS = 6
MAX_LISTED = 40


def _bins(spec: SweepSpec, name: str, values: np.ndarray):
    """(labels, index of each value's bin) for one parameter."""
    d = spec.parameters[name]
    if isinstance(d, (Grid, Choice)):
        levels = list(d.grid if isinstance(d, Grid) else d.choice)
        lookup = {repr(v): k for k, v in enumerate(levels)}
        idx = np.array([lookup.get(repr(v), -1) for v in values])
        if np.any(idx < 0):  # numbers read back as floats
            idx = np.array([min(range(len(levels)), key=lambda k: abs(float(levels[k]) - float(v))) for v in values])
        return [_fmt(v) for v in levels], idx
    if isinstance(d, Integers) and d.integers[1] - d.integers[0] <= N_BINS:
        levels = list(range(*d.integers))
        return [str(v) for v in levels], np.asarray(values, dtype=int) - d.integers[0]
    lo, hi = (d.uniform if isinstance(d, Uniform) else d.integers)
    edges = np.linspace(lo, hi, N_BINS + 1)
    idx = np.clip(np.searchsorted(edges, np.asarray(values, dtype=float), side="right") - 1, 0, N_BINS - 1)
    return [f"{_fmt(a)}-{_fmt(b)}" for a, b in zip(edges[:-1], edges[1:])], idx


def _fmt(v, width: int = 24) -> str:
    if isinstance(v, float):
        return f"{v:.3g}"
    s = str(v)
    return s if len(s) <= width else "..." + s[-(width - 3):]  # the end of a long path says most


def _rate(ok: np.ndarray, idx: np.ndarray, n: int):
    counts = np.bincount(idx, minlength=n)
    succ = np.bincount(idx, weights=ok.astype(float), minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, succ / np.maximum(counts, 1), np.nan), counts


def build_report(run_dir: str | Path, spec: SweepSpec | None = None, wall_s: float | None = None) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    run_dir = Path(run_dir)
    spec = spec or run_spec(run_dir)
    rows = read_results(run_dir).to_pylist()
    rows.sort(key=lambda r: r["case"])
    n = len(rows)
    ok = np.array([r["status"] == "ok" and bool(r["success"]) for r in rows])
    errors = [r for r in rows if r["status"] != "ok"]
    failed = [r for r in rows if r["status"] == "ok" and not r["success"]]
    names = list(spec.parameters)
    figs: list[tuple[str, str]] = []
    lines = [f"# Sweep `{spec.name}`", ""]
    if spec.description:
        lines += [spec.description, ""]
    lines += [f"Base scenario `{spec.base}`, {spec.cases} cases, seed {spec.seed}; "
              f"{n} stored{'' if n == spec.cases else ' (incomplete)'}. Each case is one `fathom sim` run on "
              "a virtual clock, deterministic for its seed.", ""]
    lines += ["| | |", "|---|---|",
              f"| success | {ok.sum()} of {n} ({100 * ok.mean() if n else 0:.1f} %) |",
              f"| failed (ran, did not succeed) | {len(failed)} |",
              f"| errors (crashed) | {len(errors)} |"]
    times = np.array([r["time_to_complete_s"] for r in rows if r["status"] == "ok" and r["success"] and r["time_to_complete_s"] is not None])
    gerr = np.array([r["grasp_pos_error_m"] for r in rows if r["status"] == "ok" and r["grasp_pos_error_m"] is not None])
    if len(times):
        lines.append(f"| time to complete (successes) | median {np.median(times):.2f} s, 90th percentile {np.percentile(times, 90):.2f} s, max {times.max():.2f} s |")
    if len(gerr):
        lines.append(f"| grasp position error (grasped cases) | median {1000 * np.median(gerr):.1f} mm, max {1000 * gerr.max():.1f} mm |")
    case_wall = [r["wall_s"] for r in rows if r["wall_s"] is not None]
    if case_wall:
        lines.append(f"| case wall time | mean {np.mean(case_wall):.2f} s, total {np.sum(case_wall):.0f} s{'' if wall_s is None else f' (sweep {wall_s:.0f} s)'} |")
    lines.append("")
    lines.append("Parameters: " + "; ".join(f"`{k}` {_describe(d)}" for k, d in spec.parameters.items()))
    if spec.overrides:
        lines[-1] += f"; fixed: {', '.join(f'`{k}` = {v}' for k, v in spec.overrides.items())}"
    lines.append("")

    done_t = np.array([np.nan if r["time_to_complete_s"] is None else r["time_to_complete_s"] for r in rows], dtype=float)
    done_ok = ok & np.isfinite(done_t)
    binned = {}
    for name in names:
        col = param_column(name)
        vals = np.array([r.get(col) for r in rows], dtype=object)
        binned[name] = _bins(spec, name, vals)

    # success over each parameter
    if n:
        fig, axes = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.4), squeeze=False)
        lines += ["## Success rate over each parameter", ""]
        for ax, name in zip(axes[0], names):
            labels, idx = binned[name]
            rate, counts = _rate(ok, idx, len(labels))
            ax.bar(range(len(labels)), np.nan_to_num(rate) * 100, color="tab:blue")
            ax.set_xticks(range(len(labels)), labels, rotation=45, ha="right", fontsize=8)
            ax.set_ylim(0, 105)
            ax.set_ylabel("success %")
            ax.set_title(name, fontsize=10)
            lines += [f"`{name}`: " + ", ".join(f"{lab}: {'-' if c == 0 else f'{100 * r:.0f} %'} ({c})" for lab, r, c in zip(labels, rate, counts)), ""]
            med = [np.median(done_t[(idx == k) & done_ok]) if np.any((idx == k) & done_ok) else None for k in range(len(labels))]
            if any(m is not None for m in med):
                lines += ["median time to complete: " + ", ".join(f"{lab}: {'-' if m is None else f'{m:.2f} s'}" for lab, m in zip(labels, med)), ""]
        fig.tight_layout()
        fig.savefig(run_dir / "success_by_parameter.png", dpi=110)
        plt.close(fig)
        figs.append(("success rate over each parameter", "success_by_parameter.png"))
        lines += ["![success by parameter](success_by_parameter.png)", ""]

    # heat maps over pairs
    pairs = list(itertools.combinations(names, 2))
    if pairs and n:
        lines += ["## Success rate over pairs of parameters", ""]
        for a, b in pairs:
            la, ia = binned[a]
            lb, ib = binned[b]
            cell = ia * len(lb) + ib
            rate, counts = _rate(ok, cell, len(la) * len(lb))
            rate, counts = rate.reshape(len(la), len(lb)), counts.reshape(len(la), len(lb))
            fig, ax = plt.subplots(figsize=(max(4.5, 1.5 + 0.75 * len(lb)), max(3.0, 1.0 + 0.55 * len(la))))
            im = ax.imshow(rate * 100, origin="lower", cmap="RdYlGn", vmin=0, vmax=100, aspect="auto")
            for y in range(len(la)):
                for x in range(len(lb)):
                    if counts[y, x]:
                        ax.text(x, y, f"{100 * rate[y, x]:.0f}\n({counts[y, x]})", ha="center", va="center", fontsize=7)
            ax.set_xticks(range(len(lb)), lb, rotation=45, ha="right", fontsize=8)
            ax.set_yticks(range(len(la)), la, fontsize=8)
            ax.set_xlabel(b)
            ax.set_ylabel(a)
            ax.set_title("success % (cases)", fontsize=9)
            fig.colorbar(im, ax=ax, fraction=0.05)
            fig.tight_layout()
            fname = f"heatmap_{param_column(a)}__{param_column(b)}.png"
            fig.savefig(run_dir / fname, dpi=110)
            plt.close(fig)
            lines += [f"![{a} x {b}]({fname})", ""]

    # distributions
    if len(times) or len(gerr):
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.2))
        if len(times):
            axes[0].hist(times, bins=20, color="tab:green")
        axes[0].set_xlabel("time to complete (s), successful cases")
        if len(gerr):
            axes[1].hist(gerr * 1000, bins=20, color="tab:orange")
        axes[1].set_xlabel("grasp position error (mm), grasped cases")
        fig.tight_layout()
        fig.savefig(run_dir / "distributions.png", dpi=110)
        plt.close(fig)
        lines += ["## Time to complete and grasp error", "", "![distributions](distributions.png)", ""]

    # the failed cases
    lines += ["## Failed cases", ""]
    if not failed and not errors:
        lines += ["None.", ""]
    else:
        lines += [f"{len(failed)} failed, {len(errors)} crashed. Each replays alone by the command beside it, which "
                  f"records it with Rerun into `runs/sim-{spec.name}-case-N/recording.rrd` (`fathom view` on that folder opens it)"
                  + ("; the sweep itself recorded the first few (`recordings/case-N/` in the run folder)." if (run_dir / "recordings").is_dir() else "."), "",
                  "| case | " + " | ".join(names) + " | what happened | replay |", "|---" * (len(names) + 3) + "|"]
        for r in (errors + failed)[:MAX_LISTED]:
            rec = run_dir / "recordings" / f"case-{r['case']}" / "recording.rrd"
            where = f" (recorded: `{rec.relative_to(run_dir)}`)" if rec.exists() else ""
            vals = " | ".join(_fmt(r.get(param_column(k))) for k in names)
            what = ("error: " if r["status"] != "ok" else "") + str(r["reason"]).replace("|", "/")
            lines.append(f"| {r['case']} | {vals} | {what} | `{spec.replay_command(r['case'])}`{where} |")
        if len(failed) + len(errors) > MAX_LISTED:
            lines.append(f"\n({len(failed) + len(errors) - MAX_LISTED} more: `fathom sweep query {run_dir} \"SELECT * FROM cases WHERE NOT coalesce(success, false)\"`)")
        lines.append("")
    if errors:
        lines += ["Tracebacks are in the `error` column; the first one:", "", "```", (errors[0].get("error") or "").strip()[-2000:], "```", ""]
    lines += ["Query the rows: `fathom sweep query " + str(run_dir) + " \"SELECT ... FROM cases\"`.", ""]
    out = run_dir / "report.md"
    out.write_text("\n".join(lines))
    (run_dir / "summary.json").write_text(json.dumps({"cases": n, "success": int(ok.sum()), "failed": len(failed), "errors": len(errors)}))
    return out


def _describe(d) -> str:
    if isinstance(d, Grid):
        return "grid " + ", ".join(_fmt(v) for v in d.grid)
    if isinstance(d, Choice):
        return "drawn from " + ", ".join(_fmt(v) for v in d.choice)
    if isinstance(d, Uniform):
        return f"uniform in [{_fmt(d.uniform[0])}, {_fmt(d.uniform[1])}]"
    return f"integers in [{d.integers[0]}, {d.integers[1]})"
