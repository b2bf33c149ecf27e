"""The page in Debian's headless Chromium against a real `fathom console`: it loads and works
without a gamepad or WebXR (neither exists here) and says so; keys move the tool; a gamepad,
where the browser offers one, drives it (one is injected through the Gamepad API)."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from fathom.bus import free_port
from fathom.services.console import browser

from .pages import url_in
from .test_browser import wait_for

ROOT = Path(__file__).resolve().parents[2]
pytestmark = [pytest.mark.zenoh, pytest.mark.slow, pytest.mark.timeout(240),
              pytest.mark.skipif(browser.missing() is not None, reason=f"no real browser: {browser.missing()}")]


@pytest.fixture(scope="module")
def console_url():
    rport, wport = free_port(), free_port()
    router = subprocess.Popen([sys.executable, "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{rport}"], cwd=ROOT,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    console = subprocess.Popen([sys.executable, "-m", "fathom", "console", "--insecure-dev", "--router", f"tcp/127.0.0.1:{rport}",
                                "--model-file", str(ROOT / "models" / "valve.tphsmm"), "--port", str(wport)], cwd=ROOT,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = console.stdout.readline()
        while "fathom console ready" not in line:
            assert line or console.poll() is None, "fathom console did not start"
            line = console.stdout.readline()
        yield url_in(line)
    finally:
        console.terminate()
        console.wait(20)
        router.terminate()
        router.wait(20)


def _held_x(driver) -> float:
    return driver.execute_script("return window.fathomConsole.view.pose[0]")


def test_page_works_without_gamepad_or_webxr_and_keys_move_the_tool(console_url):
    from selenium.webdriver.common.action_chains import ActionChains

    driver = browser.open_chromium(1000, 640)
    try:
        driver.get(console_url)
        wait_for(driver, "return window.fathomConsole && window.fathomConsole.built && window.fathomConsole.view", 60, "the scene")
        info = driver.find_element("id", "xrinfo").text
        assert "WebXR is not offered" in info or "No VR headset" in info, info
        assert driver.execute_script("return window.fathomConsole.gamepad") is False
        assert driver.execute_script("return window.fathomConsole.xr") is False
        x0 = _held_x(driver)
        for _ in range(6):
            ActionChains(driver).send_keys("w").perform()  # +5 mm in x each
            time.sleep(0.05)
        wait_for(driver, f"return window.fathomConsole.view.pose[0] > {x0 + 0.025}", 10, "the console to hold the nudged pose")
        assert abs(_held_x(driver) - (x0 + 0.03)) < 1e-3
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        assert not errors, errors
    finally:
        driver.quit()


def test_a_gamepad_drives_the_tool_where_the_browser_offers_one(console_url):
    driver = browser.open_chromium(1000, 640)
    try:
        # a pad with the left stick pushed forward, through the standard Gamepad API
        driver.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": """
            const pad = {id: 'test pad', index: 0, connected: true, mapping: 'standard', timestamp: 0,
                         axes: [0, -1, 0, 0], buttons: Array.from({length: 16}, () => ({pressed: false, value: 0}))};
            navigator.getGamepads = () => [pad];"""})
        driver.get(console_url)
        wait_for(driver, "return window.fathomConsole && window.fathomConsole.built && window.fathomConsole.view", 60, "the scene")
        x0 = _held_x(driver)
        wait_for(driver, "return window.fathomConsole.gamepad", 10, "the page to see the gamepad")
        wait_for(driver, f"return window.fathomConsole.view.pose[0] > {x0 + 0.03}", 20, "the stick to move the tool forward")
    finally:
        driver.quit()
