import shutil
import subprocess
from pathlib import Path

import pytest

WEB = Path(__file__).resolve().parents[2] / "services" / "console" / "web"


@pytest.fixture(scope="session", autouse=True)
def console_page_built():
    """The page is bundled from npm at build time (.ci/run does it); build it here if a
    checkout has not yet, so the console can serve it."""
    if (WEB / "dist" / "console.js").exists():
        return
    npm = shutil.which("npm")
    if npm is None:
        pytest.fail(f"the console page is not built and npm is missing: install Node.js + npm, then "
                    f"`npm --prefix {WEB} ci && npm --prefix {WEB} run build`")
    for cmd in ([npm, "ci", "--no-audit", "--no-fund"], [npm, "run", "build"]):
        subprocess.run(cmd, cwd=WEB, check=True, capture_output=True, timeout=300)
