"""A person at the console, played by Chromium (headless, Debian's chromium + chromium-driver):
the page is opened on the deployment `fathom up --operator console` starts (real processes,
GEO link), the tool is dragged with the gizmo along a path to the handle by synthetic mouse
events, the arm grasps, the valve is turned with the keys, and the run must succeed in mixed
mode with the engine having received the console's states. A screenshot goes to the run folder."""

from __future__ import annotations

import json
import re
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from fathom.bus import free_port
from fathom.scenario import load_scenario
from fathom import scene

from fathom.services.console import browser

from .pages import url_in

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(600),
              pytest.mark.skipif(browser.missing() is not None, reason=f"no real browser: {browser.missing()}")]


class Up:
    """`fathom up SCENARIO --operator console` as a subprocess, its output collected."""

    def __init__(self, runs: Path, scenario: str = "mixed-geo"):
        self.port = free_port()
        self.lines: list[str] = []
        self.proc = subprocess.Popen([sys.executable, "-m", "fathom", "up", scenario, "--operator", "console",
                                      "--console-port", str(self.port), "--runs", str(runs)], cwd=ROOT,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        threading.Thread(target=self._read, daemon=True).start()
        self.page = f"http://127.0.0.1:{self.port}/"

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line.rstrip())

    @property
    def output(self) -> str:
        return "\n".join(self.lines)

    @property
    def url(self) -> str:
        """The operator station's URL as `fathom up` printed it (with the run's token)."""
        for line in self.lines:
            if "operator station:" in line:
                return url_in(line)
        raise AssertionError(f"no operator station URL printed:\n{self.output}")

    def run_dir(self) -> Path:
        for line in self.lines:
            m = re.search(r"\(run folder (.+)\)$", line)
            if m:
                return Path(m.group(1))
        raise AssertionError(f"no run folder printed:\n{self.output}")

    def wait_page(self, timeout: float = 150.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            assert self.proc.poll() is None, f"fathom up exited early:\n{self.output[-3000:]}"
            try:
                with urllib.request.urlopen(self.page, timeout=2) as r:
                    if r.status == 200:
                        return
            except urllib.error.HTTPError as exc:  # 401 without the token: the page is up
                if exc.code == 401:
                    return
            except OSError:
                time.sleep(0.5)
        raise AssertionError(f"the console page never came up at {self.page}:\n{self.output[-3000:]}")

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()


def wait_for(driver, script: str, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = driver.execute_script(script)
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")


def drag_tool(driver, target, view: str, steps: int = 12) -> None:
    """Press on the gizmo's centre (it moves in the plane facing the camera) and drag it along
    a straight path to where ``target`` is on the screen in this view."""
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.by import By

    driver.find_element(By.ID, f"v-{view}").click()
    time.sleep(0.3)
    tool = driver.execute_script("return window.fathomConsole.tool()")
    x0, y0 = driver.execute_script("return window.fathomConsole.toScreen(...arguments)", *tool[:3])
    x1, y1 = driver.execute_script("return window.fathomConsole.toScreen(...arguments)", *target[:3])
    ab = ActionBuilder(driver, duration=40)
    ab.pointer_action.move_to_location(round(x0), round(y0))
    ab.pointer_action.pause(0.1)
    ab.pointer_action.pointer_down()
    for s in np.linspace(0.0, 1.0, steps + 1)[1:]:
        ab.pointer_action.move_to_location(round(x0 + s * (x1 - x0)), round(y0 + s * (y1 - y0)))
    ab.pointer_action.pause(0.1)
    ab.pointer_action.pointer_up()
    ab.perform()
    time.sleep(0.2)


def nudge_to(driver, target, tol: float = 0.0015, rounds: int = 60) -> float:
    """The last millimetres with the keys (shift: 1 mm steps), as a person would."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    keys = {(0, 1): "w", (0, -1): "s", (1, 1): "a", (1, -1): "d", (2, 1): "r", (2, -1): "f"}
    err = np.inf
    for _ in range(rounds):
        p = np.array(driver.execute_script("return window.fathomConsole.tool()")[:3])
        d = np.asarray(target[:3]) - p
        err = float(np.linalg.norm(d))
        if err <= tol:
            break
        i = int(np.argmax(np.abs(d)))
        ActionChains(driver).key_down(Keys.SHIFT).send_keys(keys[(i, int(np.sign(d[i])))]).key_up(Keys.SHIFT).perform()
    return err


def test_person_drags_grasps_and_turns_over_geo(tmp_path):
    sc = load_scenario("mixed-geo")
    grasp = scene.grasp_pose(sc.scene.operator_valve)
    before = scene.pregrasp_pose(sc.scene.operator_valve, 0.05)
    up = Up(tmp_path / "runs")
    driver = None
    try:
        up.wait_page()
        run_dir = up.run_dir()
        driver = browser.open_chromium()
        driver.get(up.url)
        wait_for(driver, "return window.fathomConsole && window.fathomConsole.built", 60, "the page's scene")
        wait_for(driver, "const v = window.fathomConsole.view; return v && v.engine && v.engine.mode === 'mixed'", 60,
                 "the engine in mixed mode on the console's stream")
        # the reach: a path in the top view (x, y), then in the side view (x, z), to a stand-off
        # in front of the handle, then in to the handle
        for target in (before, grasp):
            for _ in range(2):
                drag_tool(driver, target, "top")
                drag_tool(driver, target, "side")
        err = nudge_to(driver, grasp)
        assert err < 0.003, f"the tool is {err * 1000:.1f} mm from the handle after the drags and nudges"
        tool = np.array(driver.execute_script("return window.fathomConsole.tool()"))
        # (60 s: on a loaded CI machine the delayed robot once took longer than 30 s to close on it)
        wait_for(driver, "const v = window.fathomConsole.view; return v && v.ghost && v.ghost.grasped", 60,
                 "the robot (delayed state) to grasp the handle")
        # the turn: Q turns the tool about the valve axis, 3 degrees a press
        from selenium.webdriver.common.action_chains import ActionChains

        for _ in range(34):
            ActionChains(driver).send_keys("q").perform()
            time.sleep(0.08)
        wait_for(driver, "const v = window.fathomConsole.view; return v && v.ghost && v.ghost.valve_angle > 1.2", 60,
                 "the valve to turn")
        driver.save_screenshot(str(run_dir / "console.png"))
        view = driver.execute_script("return window.fathomConsole.view")
        fps = driver.execute_script("return window.fathomConsole.fps")
        up.proc.wait(120)
    finally:
        if driver is not None:
            driver.quit()
        up.stop()
    out = up.output
    assert up.proc.returncode == 0, out[-3000:]
    result = json.loads((run_dir / "result.json").read_text())
    assert result["success"], result["reason"]
    modes = [m for _, m, _ in result["modes"]]
    # the person did it, not the engine alone: the person held the controls at the end, and any
    # autonomous stretch was the engine covering a stalled stream (a loaded machine can stall the
    # browser for a while), shorter than the person's own time
    spans = [(m, t1 - t0) for (t0, m, _), (t1, _, _) in zip(result["modes"], result["modes"][1:])]
    active = [m for m in modes if m != "hold"]
    assert active and active[-1] == "mixed", result["modes"]
    alone = sum(d for m, d in spans if m == "autonomous")
    assert all(r[2] in ("operator_silent", "awaiting_confirm", "waiting_arm") for r in result["reasons"] if r[1] == "autonomous"), result["reasons"]
    assert alone < sum(d for m, d in spans if m == "mixed"), result["modes"]
    assert result["valve_angle_deg"] >= sc.success.turn_deg
    assert result["grasp_pos_error_m"] < sc.success.pos_tol_m
    # the engine received the console's states: the link delivered them offshore
    stats = json.loads((run_dir / "link_stats.json").read_text())
    delivered = stats["directions"]["uplink"]["keys"]["fathom/operator/state"]["delivered"]["messages"]
    # the stream is coded: a packet carries many 50 Hz samples, so the link delivers the packets sent
    # (less what the GEO profile lost), not one message a sample
    sent = result["link_coding"]["packets"]
    assert sent >= 20 and delivered >= 0.9 * sent, (delivered, sent)
    console = json.loads((run_dir / "console_stats.json").read_text())
    assert console["counts"]["refused"] == 0 and console["counts"]["states"] >= delivered
    # 50 Hz (exact on a virtual clock: test_console_core); on a loaded 2-core machine late ticks
    # are dropped as the scripted operator drops them (36 Hz seen at a load average of 35)
    assert 20.0 < console["publish_hz"] <= 50.5, console
    assert view["console"]["latency_ms_median"] is not None
    assert (run_dir / "console.png").stat().st_size > 10_000
    assert fps > 0 and abs(tool[3:] @ grasp[3:]) > 0.99  # the orientation stayed the grasp's
    # the person's stream was coded as the scripted operator's: far under the raw 56 kbit/s over GEO
    assert result["link_coding"]["codec"] == "predictive" and result["link_coding"]["packets"] < 0.2 * console["counts"]["states"]
    assert result["bandwidth_by_mode"]["mixed"]["uplink_kbit_s"] < 10.0, result["bandwidth_by_mode"]
    print(f"\nconsole e2e: uplink while mixed {result['bandwidth_by_mode']['mixed']['uplink_kbit_s']:.2f} kbit/s, "
          f"downlink {result['bandwidth_by_mode']['mixed']['downlink_kbit_s']:.2f} kbit/s, reconstruction "
          f"{result['link_coding'].get('reconstruction')}")
    print(f"\nconsole e2e: grasp at {result['grasp_time_s']:.1f} s, done at {result['time_to_complete_s']:.1f} s, "
          f"grasp error {result['grasp_pos_error_m'] * 1000:.1f} mm, valve {result['valve_angle_deg']:.1f} deg, "
          f"{delivered} states delivered, publish {console['publish_hz']:.1f} Hz, latency {console['latency_ms']}, "
          f"page fps {console['page_fps']}; run folder {run_dir}")
