"""``fathom eval``'s report (``eval/<id>/report.md``): every number from the results, every
stated target with its verdict."""

from __future__ import annotations

from .eval_verdicts import TARGETS
from .evaluate import BANDWIDTH_MODES, CODEC_VARIANTS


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
        "## 8. Coding the operator stream",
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
