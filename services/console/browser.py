"""Debian's Chromium, headless, driven through chromium-driver (Selenium): used by the
console's browser tests and its page benchmark. WebGL runs in software (SwiftShader)."""

from __future__ import annotations

import shutil
from pathlib import Path

CHROMIUM = next((p for p in ("/usr/bin/chromium", "/usr/bin/chromium-browser") if Path(p).exists()), None)
DRIVER = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if Path("/usr/bin/chromedriver").exists() else None)


def missing() -> str | None:
    """Why a real browser cannot run here (None: it can)."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    if CHROMIUM is None or DRIVER is None:
        return "Debian's chromium and chromium-driver are not installed (apt-get install -y chromium chromium-driver; .ci/run does)"
    return None


def open_chromium(width: int = 1280, height: int = 760):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    # no GPU here: WebGL on SwiftShader, and software compositing (--disable-gpu), which on
    # this 2-core machine gave ~50 fps where SwiftShader compositing gave 10-15
    for arg in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", f"--window-size={width},{height}",
                "--disable-gpu", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
                "--disable-background-timer-throttling", "--disable-renderer-backgrounding", "--no-first-run"):
        opts.add_argument(arg)
    return webdriver.Chrome(service=Service(DRIVER), options=opts)
