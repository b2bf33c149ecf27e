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
        while time.monotonic() < deadline:
            line = console.stdout.readline()
            if "fathom console ready" in line:
                break
            if not line and console.poll() is not None:
                raise ValueError("fathom console did not start")
        driver = browser.open_chromium(1280, 760)
        driver.get(f"http://127.0.0.1:{wport}/")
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
