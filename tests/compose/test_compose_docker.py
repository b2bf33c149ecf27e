"""With a Docker engine: the real compose tool accepts compose.yaml; the full run on request.

The full run (docker/ci-compose.sh: base image, image build, mixed-geo under compose, then its
kill run) takes minutes, so it runs only with FATHOM_TEST_COMPOSE=1; CI calls the script directly.
"""

import os
import shutil
import subprocess

import pytest

from composetestlib import ROOT

pytestmark = pytest.mark.docker


def _compose() -> list[str]:
    docker = shutil.which("docker")
    if docker and subprocess.run([docker, "compose", "version"], capture_output=True).returncode == 0:
        return [docker, "compose"]
    if shutil.which("docker-compose"):
        return ["docker-compose"]
    pytest.skip("no docker compose / docker-compose here")


def test_compose_config_is_valid():
    cmd = _compose()
    out = subprocess.run([*cmd, "config", "-q"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    services = subprocess.run([*cmd, "config", "--services"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert set(services.stdout.split()) >= {"router-onshore", "router-offshore", "registry", "link", "arm",
                                            "engine", "operator", "watch"}


@pytest.mark.slow
@pytest.mark.timeout(1500)  # a fresh machine: apt, debootstrap, a 2 GB image build, then the run
@pytest.mark.skipif(os.environ.get("FATHOM_TEST_COMPOSE") != "1", reason="full compose run: set FATHOM_TEST_COMPOSE=1")
def test_mixed_geo_under_compose():
    if shutil.which("docker") is None and os.geteuid() != 0:
        pytest.skip("no docker and not root")
    out = subprocess.run(["bash", str(ROOT / "docker" / "ci-compose.sh")], cwd=ROOT, capture_output=True, text=True,
                         timeout=1200)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "SUCCESS: mixed-geo under compose" in out.stdout
    # and its kill runs: each victim (the engine, then the offshore router) killed -9 mid-task,
    # restarted by Docker, its new process heard by the judge
    victims = os.environ.get("FATHOM_CI_KILL", "engine router-offshore").split()
    if victims != ["none"]:
        for victim in victims:
            assert f"survived a kill -9 of the {victim}; its restart in" in out.stdout
        # the engine's kill run (FATHOM_CI_ROS2_KILL, default engine) drives the arm through
        # ROS 2 (profile ros2): the valve turned, /joint_states heard on the offshore router only
        if os.environ.get("FATHOM_CI_ROS2_KILL", "engine") in victims:
            assert "with the ROS 2 arm backend: the valve turned, /joint_states offshore only" in out.stdout
