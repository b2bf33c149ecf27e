"""Regenerate docs/img/console.png: `fathom up mixed-geo --operator console` (real processes, GEO
link), the page opened in Debian's headless Chromium (chromium + chromium-driver), the tool
dragged part of the way to the handle with the gizmo, and the page saved as a PNG.

Needs the page built: npm --prefix services/console/web ci && npm --prefix services/console/web run build
Run from the checkout: python3 docs/render-console.py [OUT.png]
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

from PIL import Image

from fathom.bus import free_port
from fathom.scenario import load_scenario
from fathom import scene
from fathom.services.console import browser

ROOT = Path(__file__).resolve().parents[1]


def wait_for(driver, script: str, timeout: float, what: str):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if driver.execute_script(script):
            return
        time.sleep(0.2)
    sys.exit(f"render-console: timed out waiting for {what}")


def drag(driver, target, view: str) -> None:
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.common.by import By

    driver.find_element(By.ID, f"v-{view}").click()
    time.sleep(0.3)
    x0, y0 = driver.execute_script("return window.fathomConsole.toScreen(...arguments)",
                                   *driver.execute_script("return window.fathomConsole.tool()")[:3])
    x1, y1 = driver.execute_script("return window.fathomConsole.toScreen(...arguments)", *target[:3])
    ab = ActionBuilder(driver, duration=40)
    ab.pointer_action.move_to_location(round(x0), round(y0))
    ab.pointer_action.pointer_down()
    for s in [i / 12 for i in range(1, 13)]:
        ab.pointer_action.move_to_location(round(x0 + s * (x1 - x0)), round(y0 + s * (y1 - y0)))
    ab.pointer_action.pointer_up()
    ab.perform()
    time.sleep(0.3)


def main() -> None:
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "img" / "console.png"
    if browser.missing():
        sys.exit(f"render-console: {browser.missing()}")
    sc = load_scenario("mixed-geo")
    stand_off = scene.pregrasp_pose(sc.scene.operator_valve, 0.05)
    port = free_port()
    lines: list[str] = []
    with tempfile.TemporaryDirectory() as tmp:
        proc = subprocess.Popen([sys.executable, "-m", "fathom", "up", "mixed-geo", "--operator", "console",
                                 "--console-port", str(port), "--runs", f"{tmp}/runs",
                                 "--registry-store", f"{tmp}/registry"],
                                cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        threading.Thread(target=lambda: lines.extend(proc.stdout), daemon=True).start()
        url, driver = f"http://127.0.0.1:{port}/", None
        try:
            deadline = time.monotonic() + 180
            while True:
                if proc.poll() is not None or time.monotonic() > deadline:
                    sys.exit("render-console: the console never came up:\n" + "".join(lines[-30:]))
                try:
                    urllib.request.urlopen(url, timeout=2).close()
                    break
                except OSError:
                    time.sleep(0.5)
            driver = browser.open_chromium(1280, 760)
            driver.get(url)
            wait_for(driver, "return window.fathomConsole && window.fathomConsole.built", 60, "the page's scene")
            wait_for(driver, "const v = window.fathomConsole.view; return v && v.engine && v.engine.mode === 'mixed'",
                     60, "the engine in mixed mode")
            drag(driver, stand_off, "top")
            drag(driver, stand_off, "side")
            driver.find_element("id", "v-persp").click()
            time.sleep(3.0)  # let the delayed robot ghost follow over GEO
            driver.save_screenshot(str(out))
        finally:
            if driver is not None:
                driver.quit()
            proc.terminate()
            proc.wait(60)
    img = Image.open(out).convert("RGB")
    img.quantize(colors=128).save(out, optimize=True)
    print(f"wrote {out} ({out.stat().st_size // 1024} kB)")


if __name__ == "__main__":
    main()
