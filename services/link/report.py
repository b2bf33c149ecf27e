"""Bandwidth report from the link's accounting JSON: a markdown summary and a PNG plot.

Given a run folder (or a stats file with the run's ``result.json`` beside it) the plot is on
the run's clock (run time, seconds since the run started: the recording's ``run_time``, the
progress lines and result.json) and marks the engine's mode changes and the link's cuts and
outages; a bare stats file is plotted from the link's own start.
"""

from __future__ import annotations

import json
from pathlib import Path

DIRECTIONS = ("uplink", "downlink")


class ReportError(ValueError):
    """The file is not link accounting this report can read."""


STATS_NAME = "link_stats.json"  # in a run folder
MODE_COLOURS = {"hold": "tab:gray", "mixed": "tab:green", "autonomous": "tab:orange", "direct": "tab:blue"}


def stats_path(path: str | Path) -> Path:
    """The stats JSON for a run folder (its link_stats.json) or a file given directly."""
    path = Path(path)
    if path.is_dir():
        stats = path / STATS_NAME
        if not stats.is_file():
            raise ReportError(f"{path} is a folder without {STATS_NAME} (give a run folder, runs/<id>, or the link's stats JSON)")
        return stats
    return path


def run_marks(stats_file: Path, body: dict) -> dict | None:
    """What the run's result.json beside the stats says: where the link started on the run clock,
    the mode changes and the link's state changes (None: no result.json, plot from the link's start)."""
    result = Path(stats_file).parent / "result.json"
    try:
        doc = json.loads(result.read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(doc, dict) or doc.get("link_start_s") is None:
        return None
    return {"offset": float(doc["link_start_s"]), "modes": [(float(t), m) for t, m, *_ in doc.get("modes") or []],
            "link": [(float(t), st) for t, st in doc.get("link_states") or []],
            "operator_start_s": doc.get("operator_start_s")}


def load_stats(path: str | Path) -> dict:
    path = Path(path)
    try:
        body = json.loads(path.read_text())
    except FileNotFoundError:
        raise ReportError(f"no such file: {path}") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ReportError(f"{path} is not JSON: {exc}") from None
    if not isinstance(body, dict) or not isinstance(body.get("directions"), dict):
        raise ReportError(f"{path} is not link accounting (no 'directions'; expected fathom link's stats JSON)")
    for name in DIRECTIONS:
        d = body["directions"].get(name)
        if not isinstance(d, dict) or "totals" not in d or "keys" not in d:
            raise ReportError(f"{path}: direction '{name}' is missing or has no totals/keys")
    return body


def _kbps(nbytes: float, seconds: float) -> float:
    return nbytes * 8 / 1000 / seconds if seconds > 0 else 0.0


def _cap(body: dict, direction: str) -> float | None:
    cfg = (body.get("profile_config") or {}).get(direction) or {}
    return cfg.get("bandwidth_kbps")


def render_markdown(body: dict, png_name: str | None = None, marks: dict | None = None) -> str:
    elapsed = float(body.get("elapsed_s") or 0.0)
    lines = [f"# Link bandwidth report: profile `{body.get('profile', '?')}`", ""]
    if marks is not None:
        a = marks["offset"]
        lines.append(f"Times are run time (seconds since the run started, as in result.json and the recording's "
                     f"`run_time`). The link's accounting covers t = {a:.1f} .. {a + elapsed:.1f} s ({elapsed:.1f} s; "
                     f"the run's `wall_s` also counts starting and stopping the services); final state "
                     f"`{body.get('state', '?')}`.")
    else:
        lines.append(f"Link accounting over {elapsed:.1f} s from the link's start; final state `{body.get('state', '?')}`.")
    lines += ["", "## Totals", "",
              "| direction | offered msgs | delivered msgs | dropped msgs | in the link at stop | delivered bytes | mean rate kbit/s | cap kbit/s |",
              "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for name in DIRECTIONS:
        t = body["directions"][name]["totals"]
        dropped = sum(x["messages"] for x in t["dropped"].values())
        cap = _cap(body, name)
        inside = body["directions"][name].get("queued", 0) + body["directions"][name].get("in_flight", 0)
        lines.append(f"| {name} | {t['offered']['messages']} | {t['delivered']['messages']} | {dropped} | {inside} | "
                     f"{t['delivered']['bytes']:.0f} | {_kbps(t['delivered']['bytes'], elapsed):.2f} | "
                     f"{'unlimited' if cap is None else f'{cap:g}'} |")
    for name in DIRECTIONS:
        keys = body["directions"][name]["keys"]
        lines += ["", f"## {name.capitalize()} by key", ""]
        if not keys:
            lines.append("(nothing crossed)")
            continue
        lines += ["| key | msgs | payload B | attachment B | key B | overhead B | kbit/s | drops (cause: n) | queue p50/p99 ms | one-way p50 ms |",
                  "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|"]
        for key, k in keys.items():
            d = k["delivered"]
            drops = ", ".join(f"{c}: {x['messages']}" for c, x in k["dropped"].items()) or "-"
            q, lat = k.get("queue_delay_ms", {}), k.get("latency_ms", {})
            qd = f"{q['p50']:.1f} / {q['p99']:.1f}" if q.get("n") else "-"
            ow = f"{lat['p50']:.1f}" if lat.get("n") else "-"
            lines.append(f"| `{key}` | {d['messages']} | {d['payload']} | {d['attachment']} | {d['key']} | "
                         f"{d['overhead']:.0f} | {_kbps(d['bytes'], elapsed):.2f} | {drops} | {qd} | {ow} |")
    if png_name:
        lines += ["", f"![throughput per second]({png_name})"]
    return "\n".join(lines) + "\n"


def _mark_run(ax, marks: dict, t_end: float, label: bool) -> None:
    """Mode spans as shaded bands and the link's cuts/outages as hatched spans, run time."""
    modes, named = marks["modes"], set()

    def once(text):  # one legend entry per mode / link state
        if not label or text in named:
            return None
        named.add(text)
        return text

    for (t, m), t_next in zip(modes, [t for t, _ in modes[1:]] + [t_end]):
        ax.axvspan(t, max(t_next, t), color=MODE_COLOURS.get(m, "tab:purple"), alpha=0.12, linewidth=0,
                   label=once(f"mode {m}"))
        ax.axvline(t, color=MODE_COLOURS.get(m, "tab:purple"), linewidth=0.8)
    states = marks["link"]
    for (t, st), t_next in zip(states, [t for t, _ in states[1:]] + [t_end]):
        if st != "up":
            ax.axvspan(t, max(t_next, t), facecolor="none", edgecolor="tab:red", hatch="//", linewidth=0,
                       label=once(f"link {st}"))
            ax.axvline(t, color="tab:red", linestyle=":", linewidth=1.0)


def render_plot(body: dict, png_path: str | Path, marks: dict | None = None) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    offset = 0.0 if marks is None else marks["offset"]
    t_end = offset + float(body.get("elapsed_s") or 0.0)
    fig, axes = plt.subplots(len(DIRECTIONS), 1, figsize=(9, 5.5), sharex=True)
    for ax, name in zip(axes, DIRECTIONS):
        timeline = body["directions"][name].get("timeline") or {}
        rows = timeline.get("rows") or []
        bin_s = float(timeline.get("bin_s") or 1.0)
        t = [offset + r[0] for r in rows]
        rate = [r[1] * 8 / 1000 / bin_s for r in rows]
        ax.step(t, rate, where="post", label="delivered", color="tab:blue")
        if marks is not None:
            _mark_run(ax, marks, t_end, label=ax is axes[0])
        drops = [(offset + r[0], r[3]) for r in rows if r[3]]
        if drops:
            ax2 = ax.twinx()
            ax2.bar([d[0] for d in drops], [d[1] for d in drops], width=bin_s, alpha=0.3, color="tab:red",
                    align="edge", label="drops")
            ax2.set_ylabel("drops / bin")
        # The axis fits the data; a cap far above it is named, not drawn (it would flatten the line)
        top = max(rate, default=0.0)
        cap = _cap(body, name)
        if cap is not None and cap <= 1.5 * max(top, 1e-9):
            ax.axhline(cap, color="k", linestyle="--", linewidth=0.8, label=f"cap {cap:g} kbit/s")
            top = max(top, cap)
        ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
        cap_text = "" if cap is None or cap <= 1.5 * max(max(rate, default=0.0), 1e-9) else f" (cap {cap:g}, off scale)"
        ax.set_ylabel(f"{name}\nkbit/s{cap_text}", fontsize=9)
        ax.legend(loc="upper left", fontsize=7, ncol=3)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("run time [s] (since the run started)" if marks is not None else "time since link start [s]")
    fig.suptitle(f"link throughput, profile {body.get('profile', '?')}")
    fig.tight_layout()
    png_path = Path(png_path)
    fig.savefig(png_path, dpi=100)
    plt.close(fig)
    return png_path


def bandwidth_report(stats_file: str | Path, out_dir: str | Path | None = None) -> tuple[Path, Path]:
    """Write ``<stem>-bandwidth.md`` and ``.png`` (beside the stats, or in ``out_dir``).

    ``stats_file``: the link's stats JSON, or a run folder holding it (``link_stats.json``).
    With the run's result.json beside it, times are run time and modes and cuts are marked."""
    stats_file = stats_path(stats_file)
    body = load_stats(stats_file)
    marks = run_marks(stats_file, body)
    out = Path(out_dir) if out_dir is not None else stats_file.parent
    out.mkdir(parents=True, exist_ok=True)
    png = render_plot(body, out / f"{stats_file.stem}-bandwidth.png", marks)
    md = out / f"{stats_file.stem}-bandwidth.md"
    md.write_text(render_markdown(body, png.name, marks))
    return md, png
