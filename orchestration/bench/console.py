"""``fathom bench console``: the operator station's page in Debian's headless Chromium.

Starts a router and ``fathom console`` (the real shell), opens the page (the full scene: arm,
valve, frames, model states, workspace, gizmo) at 1280x760, counts requestAnimationFrame
callbacks for a while, then drags the tool with synthetic mouse events and keys and reads the
console's own account of input-to-publish latency (the input event's timestamp in the page ->
the OperatorState put on Zenoh, one machine clock) and its publish rate. Needs selenium and
Debian's chromium + chromium-driver. No GPU here: WebGL runs on SwiftShader."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from fathom.bench import BenchFailed


def bench_console(fps_seconds: float = 15.0, drag_seconds: float = 12.0, progress=None) -> dict:
    from fathom.bus import free_port
    from fathom.scenario import ROOT

    from fathom.services.console import browser

    say = progress or (lambda m: None)
    why = browser.missing()
    if why:
        raise ValueError(f"bench console needs a real browser: {why}")
    tmp = Path(tempfile.mkdtemp(prefix="fathom-bench-console-"))
    rport, wport = free_port(), free_port()
    say("router and console")
    router = subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{rport}"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stats_file = tmp / "console_stats.json"
    console = subprocess.Popen([sys.executable, "-m", "fathom", "console", "--insecure-dev", "--router", f"tcp/127.0.0.1:{rport}",
                                "--model-file", str(ROOT / "models" / "valve.tphsmm"), "--port", str(wport),
                                "--stats-file", str(stats_file)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    driver = None
    out: dict = {}
    try:
        deadline = time.monotonic() + 90
        url = None
        while time.monotonic() < deadline:
            line = console.stdout.readline()
            if "fathom console ready" in line:
                url = line.split("ready:", 1)[1].strip()
                break
            if not line and console.poll() is not None:
                raise ValueError("fathom console did not start")
        if url is None:
            raise ValueError("fathom console did not get ready in 90 s")
        driver = browser.open_chromium(1280, 760)
        driver.get(url)
        _wait(driver, "return window.fathomConsole && window.fathomConsole.built", 60)
        say("warm-up (the render scale settles)")
        time.sleep(6.0)
        say(f"page fps over {fps_seconds:g} s")
        fps, scales = [], []
        t_end = time.monotonic() + fps_seconds
        while time.monotonic() < t_end:
            time.sleep(1.0)
            fps.append(driver.execute_script("return window.fathomConsole.fps"))
            scales.append(driver.execute_script("return window.fathomConsole.renderScale"))
        render = driver.execute_script("return window.fathomConsole.renderStats")
        out.update(page_fps_median=round(float(np.median(fps)), 1), page_fps_p10=round(float(np.percentile(fps, 10)), 1),
                   render_scale_median=round(float(np.median(scales)), 2), render_js_ms=round(render["ms"], 2),
                   draw_calls=render["calls"], triangles=render["triangles"])
        say(f"synthetic drags and keys for {drag_seconds:g} s")
        _drag_for(driver, drag_seconds)
        counts = driver.execute_script("return window.fathomConsole.inputCounts")
        out.update(pointermove_events=counts["pointermove"], pointerrawupdate_events=counts["pointerrawupdate"])
    finally:
        if driver is not None:
            driver.quit()
        console.terminate()
        try:
            console.wait(20)
        finally:
            router.terminate()
            router.wait(20)
    summary = json.loads(stats_file.read_text())
    lat = summary.get("latency_ms", {})
    out.update(publish_hz=round(summary["publish_hz"], 2), input_to_publish_ms_median=round(lat.get("median", float("nan")), 2),
               input_to_publish_ms_p95=round(lat.get("p95", float("nan")), 2), input_to_publish_ms_max=round(lat.get("max", float("nan")), 2),
               latency_samples=lat.get("n", 0), latency_parts_ms_median=summary.get("latency_parts_ms_median", {}),
               load_average_1min=round(os.getloadavg()[0], 2), cpus=os.cpu_count())
    return out


def _wait(driver, script: str, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if driver.execute_script(script):
            return
        time.sleep(0.2)
    raise ValueError(f"the page did not get ready ({script})")


def _drag_for(driver, seconds: float) -> None:
    """Back-and-forth gizmo drags in the side view (the tool stays in the workspace), with a
    key nudge between drags."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.by import By

    driver.find_element(By.ID, "v-side").click()
    time.sleep(0.5)
    t_end = time.monotonic() + seconds
    sign = 1
    while time.monotonic() < t_end:
        tool = driver.execute_script("return window.fathomConsole.tool()")
        x0, y0 = driver.execute_script("return window.fathomConsole.toScreen(...arguments)", *tool[:3])
        ab = ActionBuilder(driver, duration=30)
        ab.pointer_action.move_to_location(round(x0), round(y0))
        ab.pointer_action.pointer_down()
        for k in range(1, 21):
            ab.pointer_action.move_to_location(round(x0 + sign * 4 * k), round(y0 - sign * 2 * k))
        ab.pointer_action.pointer_up()
        ab.perform()
        ActionChains(driver).send_keys("r" if sign > 0 else "f").perform()
        sign = -sign


def bench_console_person(quick: bool = False, progress=None) -> dict:
    """``fathom bench console-person``: a person's motion through the page, over GEO and LEO.

    For each recorded human-like path (``services/console/paths``: several speeds,
    hesitations, tremor, corrections; ``human_path``, seeded) and each link (``mixed-geo``, and
    the same scenario over ``netem/leo.yaml``), starts ``fathom up SCENARIO --operator console``
    (real processes), opens the printed URL in Chromium, waits for mixed mode and replays the
    path as the page's own input, then stops the run and reads its ``result.json``: uplink and
    downlink kbit/s while mixed, the engine's reconstruction of the console's coded stream
    (RMS, max) and, from the console's true stream, the worst single lost packet
    (``fathom.linkcode.loss_probe``, 0.3 s delay). ``quick``: the first path over GEO only."""
    from fathom.scenario import SCENARIO_DIR

    from fathom.services.console import browser
    from fathom.services.console.human_path import PATHS_DIR

    say = progress or (lambda m: None)
    why = browser.missing()
    if why:
        raise ValueError(f"bench console-person needs a real browser: {why}")
    tmp = Path(tempfile.mkdtemp(prefix="fathom-bench-person-"))
    leo = tmp / "mixed-leo.yaml"
    leo.write_text((SCENARIO_DIR / "mixed-geo.yaml").read_text().replace("profile: netem/geo-vsat.yaml", "profile: netem/leo.yaml")
                   .replace("description: mixed teleop over GEO", "description: mixed teleop over LEO"))
    links = {"geo": str(SCENARIO_DIR / "mixed-geo.yaml"), "leo": str(leo)}
    paths = sorted(PATHS_DIR.glob("person-*.json"))
    if quick:
        paths, links = paths[:1], {"geo": links["geo"]}
    out: dict = {}
    for name, scenario in links.items():
        for path in paths:
            say(f"{path.stem} over {name.upper()}")
            out[f"{name}/{path.stem}"] = _person_run(scenario, path, tmp / f"{name}-{path.stem}", say)
    out.update(load_average_1min=round(os.getloadavg()[0], 2), cpus=os.cpu_count())
    return out


def _person_run(scenario: str, path: Path, runs: Path, say) -> dict:
    import re
    import threading

    from fathom.bus import free_port

    from fathom.services.console import browser
    from fathom.services.console.human_path import load_path

    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "up", scenario, "--operator", "console", "--console-port", str(port),
                             "--runs", str(runs)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines: list[str] = []
    threading.Thread(target=lambda: lines.extend(ln.rstrip() for ln in proc.stdout), daemon=True).start()
    driver = None
    try:
        url = run = None
        deadline = time.monotonic() + 150
        while time.monotonic() < deadline and url is None:
            for ln in list(lines):
                m = re.search(r"operator station: (\S+) \(run folder (.+)\)$", ln)
                if m:
                    url, run = m.group(1), Path(m.group(2))
            if proc.poll() is not None:
                raise ValueError("fathom up exited early:\n" + "\n".join(lines[-20:]))
            time.sleep(0.3)
        if url is None:
            raise ValueError("fathom up printed no operator station")
        while time.monotonic() < deadline and not any("[up] starting console" in ln for ln in lines):
            time.sleep(0.3)
        from selenium.common.exceptions import WebDriverException

        driver = None
        while time.monotonic() < deadline:  # the console serves its page once it has the model
            try:
                driver = driver or browser.open_chromium(1280, 760)
                driver.get(url)  # refused until the console listens
                _wait(driver, "return window.fathomConsole && window.fathomConsole.built", 20)
                break
            except (ValueError, WebDriverException):
                time.sleep(1.0)
        else:
            raise ValueError("the console's page did not load within 150 s:\n" + "\n".join(lines[-20:]))
        _wait(driver, "const v = window.fathomConsole.view; return v && v.engine && v.engine.mode === 'mixed'", 90)
        t, poses = load_path(path)
        driver.execute_script("return window.fathomConsole.replay(arguments[0], arguments[1])", t.tolist(), poses.tolist())
        time.sleep(float(t[-1]) + 1.0)
        _wait(driver, "return !window.fathomConsole.replaying", 30)
        time.sleep(2.0)  # the last packets cross the link
        fps = driver.execute_script("return window.fathomConsole.fps")
        done = driver.execute_script("const e = window.fathomConsole.view.engine; return !!e && e.mode === 'hold' && e.phase >= 1")
        if done:  # the person turned the valve: the run ends by itself (its verdict, then result.json)
            proc.wait(120)
    finally:
        if driver is not None:
            driver.quit()
        if proc.poll() is None:
            proc.terminate()
        proc.wait(120)
    if not (run / "result.json").is_file():  # say what fathom up said, not a missing file
        raise BenchFailed(f"fathom up (exit {proc.returncode}) left no result.json in {run}; its last lines:\n"
                          + "\n".join(lines[-25:]))
    return person_run_figures(run, scenario, fps)


def person_run_figures(run: Path, scenario: str, fps: float | None = None) -> dict:
    """The figures of one run with a person at the console, from its folder."""
    from fathom.linkcode.loss_probe import probe_single_losses
    from fathom.scenario import load_scenario
    from fathom.scene import BASE_POSE
    from fathom.tphsmm import TPHSMM, Frame

    result = json.loads((run / "result.json").read_text())
    mixed = result.get("bandwidth_by_mode", {}).get("mixed", {})
    coding = result.get("link_coding", {})
    rec = coding.get("reconstruction") or {}
    sent = json.loads((run / "operator_stream.json").read_text())
    stream = np.asarray(sent["stream"], dtype=float)
    sc = load_scenario(scenario)
    model = TPHSMM.load(sc.path(sc.model))
    mapper = model.mapper([Frame.from_pose(np.asarray(BASE_POSE, dtype=float)), Frame.from_pose(np.asarray(sc.scene.operator_valve))])
    keep = np.concatenate([[True], np.diff(stream[:, 0]) > 0])
    stream = stream[keep]
    probe = probe_single_losses(sc.link.codec_config(), stream[:, 0], stream[:, 1:8], mapper.importance(stream[:, 1:8]),
                                weights=mapper.importance, delay_s=0.3).summary()
    console = json.loads((run / "console_stats.json").read_text())
    return {"mixed_s": round(mixed.get("seconds", 0.0), 1), "uplink_kbit_s": round(mixed.get("uplink_kbit_s", float("nan")), 2),
            "downlink_kbit_s": round(mixed.get("downlink_kbit_s", float("nan")), 2),
            "states": sent["samples"], "packets": sent["packets"],
            "reconstruction": {k: (round(v, 4) if isinstance(v, float) else v) for k, v in rec.items()},
            "missed": coding.get("missed"), "waited_s": coding.get("waited_s"),
            "one_lost_pos_max_mm": round(probe["one_lost_pos_max_mm"], 2), "one_lost_rot_max_deg": round(probe["one_lost_rot_max_deg"], 2),
            "lossless_pos_rms_mm_probe": round(probe["lossless_pos_rms_mm"], 2),
            "lossless_pos_max_mm_probe": round(probe["lossless_pos_max_mm"], 2),
            "input_to_publish_ms_median": round(console.get("latency_ms", {}).get("median", float("nan")), 2),
            "success": result.get("success"), "page_fps": None if fps is None else round(float(fps), 1), "run": str(run)}
