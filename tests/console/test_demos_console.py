"""`fathom demos record --console`: a person (Chromium, headless) records a demonstration at
the page; the dataset file has the scripted recorder's format and the arm's achieved motion."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from fathom.bus import free_port
from fathom import scene
from fathom.services.console import browser
from fathom.services.console.demos import PersonDemoRecorder, resample
from fathom.services.demos.recorder import load_dataset

from .pages import url_in
from .test_browser import drag_tool, wait_for

ROOT = Path(__file__).resolve().parents[2]


def test_resample_keeps_the_ends_and_unit_quaternions():
    t = np.array([0.0, 0.5, 2.0])
    p = np.array([[0, 0, 0, 1, 0, 0, 0], [1, 0, 0, 0, 1, 0, 0], [2, 0, 0, -1, 0, 0, 0]], dtype=float)
    x = resample(t, p, 5)
    np.testing.assert_allclose(x[0, :3], [0, 0, 0])
    np.testing.assert_allclose(x[-1, :3], [2, 0, 0])
    np.testing.assert_allclose(np.linalg.norm(x[:, 3:], axis=1), 1.0)


def test_recorder_core_keeps_a_demo_of_the_arm_following_the_person():
    r = PersonDemoRecorder(1, T=40, seed=3)
    start, grasp = np.array(r.out.tool_pose), scene.grasp_pose(r.valve)
    assert "too short" in (r.start() and r.stop())
    r.start()
    for k in range(1, 121):
        s = min(1.0, k / 100)
        p = (1 - s) * start + s * grasp
        p[3:] /= np.linalg.norm(p[3:])
        r.advance(0.02 * k + 0.5, p)
    assert "kept" in r.stop() and r.done
    ds = r.dataset()
    assert ds["x"].shape == (1, 40, 7) and ds["frame_poses"].shape == (1, 2, 7)
    assert np.linalg.norm(ds["x"][0, -1, :3] - grasp[:3]) < 0.01  # the arm got there
    assert np.linalg.norm(ds["x"][0, 0, :3] - start[:3]) < 0.05


@pytest.mark.slow
@pytest.mark.timeout(240)
@pytest.mark.skipif(browser.missing() is not None, reason=f"no real browser: {browser.missing()}")
def test_a_person_records_a_demonstration_at_the_page(tmp_path):
    from selenium.webdriver.common.by import By

    port, out = free_port(), tmp_path / "demos.npz"
    proc = subprocess.Popen([sys.executable, "-m", "fathom", "demos", "record", "--console", "--n", "1", "--T", "60",
                             "--seed", "5", "--port", str(port), "--out", str(out)], cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    driver = None
    try:
        line = proc.stdout.readline()
        while "open http" not in line:
            assert line or proc.poll() is None, "fathom demos record --console did not start"
            line = proc.stdout.readline()
        driver = browser.open_chromium()
        driver.get(url_in(line))
        wait_for(driver, "return window.fathomConsole && window.fathomConsole.built", 60, "the page's scene")
        driver.find_element(By.ID, "b-record").click()
        time.sleep(0.3)
        start = np.array(driver.execute_script("return window.fathomConsole.tool()"))
        target = start.copy()
        target[:3] += [0.15, 0.05, -0.05]
        drag_tool(driver, target, "top")
        drag_tool(driver, target, "side")
        time.sleep(1.0)
        driver.find_element(By.ID, "b-stop").click()
        proc.wait(60)
    finally:
        if driver is not None:
            driver.quit()
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, proc.stdout.read()[-2000:]
    ds = load_dataset(out)
    x = ds["x"][0]
    assert x.shape == (60, 7)
    moved = x[-1, :3] - x[0, :3]
    assert np.linalg.norm(moved - [0.15, 0.05, -0.05]) < 0.04, moved  # the arm followed the drags
