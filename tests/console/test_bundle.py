"""The console's page ships with fathom: the bundle in the package is what a fresh build from
package-lock.json makes (esbuild's output is deterministic), a wheel and an sdist carry it,
and the README's install into a new venv serves it."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from fathom.services.console import browser
from fathom.services.console.web_server import PageNotBuilt, page_files

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "services" / "console" / "web"


@pytest.mark.slow
def test_the_shipped_bundle_is_a_fresh_build_of_the_locked_sources(tmp_path):
    npm = shutil.which("npm")
    if npm is None:
        pytest.fail(f"npm is needed to check the bundle: install Node.js + npm (then `npm --prefix {WEB} ci`)")
    work = tmp_path / "web"
    work.mkdir()
    for name in ("package.json", "package-lock.json", "src"):
        src = WEB / name
        (shutil.copytree if src.is_dir() else shutil.copy2)(src, work / name)
    if (WEB / "node_modules").is_dir():  # the locked tree already installed: no download needed
        (work / "node_modules").symlink_to(WEB / "node_modules")
    else:
        subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=work, check=True, capture_output=True, timeout=300)
    subprocess.run([npm, "run", "build"], cwd=work, check=True, capture_output=True, timeout=300)
    fresh, shipped = (work / "dist" / "console.js").read_bytes(), (WEB / "dist" / "console.js").read_bytes()
    assert fresh == shipped, (f"services/console/web/dist/console.js ({len(shipped)} B) is not the build of src/ "
                              f"({len(fresh)} B): run `npm --prefix {WEB} run build` and commit it")


def test_a_missing_page_names_the_one_command_that_brings_it_back(tmp_path):
    web = tmp_path / "services" / "console" / "web"
    web.mkdir(parents=True)
    (web / "index.html").write_text("<!doctype html>")
    with pytest.raises(PageNotBuilt) as err:
        page_files(web)
    msg = str(err.value)
    assert "\n" not in msg and "dist/console.js" in msg and "pip install --force-reinstall --no-deps fathom" in msg


def _git_files(dest: Path) -> None:
    """The checkout as a new user gets it (tracked files only)."""
    names = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True, check=True).stdout.split(b"\0")
    for raw in filter(None, names):
        rel = raw.decode()
        src = ROOT / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)


def _build_requirements() -> list[str]:
    import tomllib

    return tomllib.loads((ROOT / "pyproject.toml").read_text())["build-system"]["requires"]


def _pip(py: Path, env: dict, *args: str, cwd: Path | None = None) -> None:
    """``py -m pip <args>``; a failure fails the test with pip's own last lines."""
    done = subprocess.run([str(py), "-m", "pip", "-q", *args], cwd=cwd, env=env, timeout=400,
                          capture_output=True, text=True)
    if done.returncode != 0:
        tail = "\n".join((done.stdout + done.stderr).strip().splitlines()[-15:])
        pytest.fail(f"pip {' '.join(args)} exited {done.returncode}:\n{tail}")


@pytest.mark.slow
@pytest.mark.timeout(600)
def test_the_readme_install_in_a_new_venv_serves_the_page_and_the_wheel_and_sdist_carry_it(tmp_path):
    """README: ``pip install -e .`` (here into a venv that sees this machine's installed
    dependencies, so nothing is downloaded), then ``fathom console`` serves the page with its
    bundle; the wheel and the sdist built from the same tree both hold console.js."""
    import urllib.request
    import zipfile
    import tarfile

    src = tmp_path / "checkout"  # (not "fathom": the working folder would shadow the package)
    _git_files(src)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, timeout=120)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "FATHOM_HOME", "VIRTUAL_ENV")}
    # pip's isolated build would fetch pyproject's build requirements; without isolation they
    # must be in the venv: a no-op where this machine has them (.ci/run installs them), fetched
    # from the package index where it does not (setuptools 65 alone has no bdist_wheel)
    _pip(py, env, "install", *_build_requirements())
    _pip(py, env, "install", "--no-build-isolation", "-e", ".", cwd=src)
    out = subprocess.run([str(py), "-c", "import fathom.services.console.service as s; print(s.__file__)"], cwd=tmp_path,
                         capture_output=True, text=True, env=env, check=True).stdout
    assert out.strip().startswith(str(src)), out  # the new venv's fathom is the new checkout's
    from fathom.bus import free_port

    rport, wport = free_port(), free_port()
    router = subprocess.Popen([str(py), "-m", "fathom", "router", "--listen", f"tcp/127.0.0.1:{rport}"], cwd=tmp_path, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    console = subprocess.Popen([str(py), "-m", "fathom", "console", "--insecure-dev", "--router", f"tcp/127.0.0.1:{rport}",
                                "--model-file", str(src / "models" / "valve.tphsmm"), "--port", str(wport), "--run-for", "60"],
                               cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        from .pages import url_in

        line = console.stdout.readline()
        deadline = time.monotonic() + 120
        while "fathom console ready" not in line and time.monotonic() < deadline:
            assert line or console.poll() is None, "fathom console did not start in the new venv"
            line = console.stdout.readline()
        url = url_in(line)
        opener = urllib.request.build_opener(urllib.request.HTTPCookieProcessor())
        with opener.open(url, timeout=10) as r:  # the token for the cookie, then the page
            page = r.read().decode()
        with opener.open(url.split("?")[0] + "console.js", timeout=10) as r:
            js = r.read()
        assert "console.js" in page and js == (WEB / "dist" / "console.js").read_bytes()
    finally:
        console.terminate()
        console.wait(20)
        router.terminate()
        router.wait(20)
    dist = tmp_path / "dist"
    _pip(py, env, "wheel", "--no-deps", "--no-build-isolation", "-w", str(dist), str(src))
    subprocess.run([str(py), "setup.py", "-q", "sdist", "-d", str(dist)], cwd=src, check=True, env=env, timeout=400,
                   capture_output=True)
    wheel = next(dist.glob("*.whl"))
    assert "fathom/services/console/web/dist/console.js" in zipfile.ZipFile(wheel).namelist()
    with tarfile.open(next(dist.glob("*.tar.gz"))) as tar:
        assert any(n.endswith("services/console/web/dist/console.js") for n in tar.getnames())
