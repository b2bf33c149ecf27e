"""Bandwidth report from the link's accounting JSON: a markdown summary and a PNG plot."""

from __future__ import annotations

import json
from pathlib import Path

DIRECTIONS = ("uplink", "downlink")


class ReportError(ValueError):
    """The file is not link accounting this report can read."""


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


def render_markdown(body: dict, png_name: str | None = None) -> str:
    elapsed = float(body.get("elapsed_s") or 0.0)
    lines = [f"# Link bandwidth report: profile `{body.get('profile', '?')}`", ""]
    lines.append(f"Run length {elapsed:.1f} s; final state `{body.get('state', '?')}`.")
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


def render_plot(body: dict, png_path: str | Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(DIRECTIONS), 1, figsize=(8, 5), sharex=True)
    for ax, name in zip(axes, DIRECTIONS):
        timeline = body["directions"][name].get("timeline") or {}
        rows = timeline.get("rows") or []
        bin_s = float(timeline.get("bin_s") or 1.0)
        t = [r[0] for r in rows]
        ax.step(t, [r[1] * 8 / 1000 / bin_s for r in rows], where="post", label="delivered")
        drops = [(r[0], r[3]) for r in rows if r[3]]
        if drops:
            ax2 = ax.twinx()
            ax2.bar([d[0] for d in drops], [d[1] for d in drops], width=bin_s, alpha=0.3, color="tab:red",
                    align="edge", label="drops")
            ax2.set_ylabel("drops / bin")
        cap = _cap(body, name)
        if cap is not None:
            ax.axhline(cap, color="k", linestyle="--", linewidth=0.8, label=f"cap {cap:g} kbit/s")
        ax.set_ylim(bottom=0)
        ax.set_ylabel(f"{name}\nkbit/s")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time since link start [s]")
    fig.suptitle(f"link throughput, profile {body.get('profile', '?')}")
    fig.tight_layout()
    png_path = Path(png_path)
    fig.savefig(png_path, dpi=100)
    plt.close(fig)
    return png_path


def bandwidth_report(stats_file: str | Path, out_dir: str | Path | None = None) -> tuple[Path, Path]:
    """Write ``<stem>-bandwidth.md`` and ``.png`` (beside the file, or in ``out_dir``)."""
    stats_file = Path(stats_file)
    body = load_stats(stats_file)
    out = Path(out_dir) if out_dir is not None else stats_file.parent
    out.mkdir(parents=True, exist_ok=True)
    png = render_plot(body, out / f"{stats_file.stem}-bandwidth.png")
    md = out / f"{stats_file.stem}-bandwidth.md"
    md.write_text(render_markdown(body, png.name))
    return md, png
