"""docker/build-base.sh reads the Debian mirror from apt's sources, both formats, skipping the rest."""

import os
import shutil
import subprocess

import pytest

from composetestlib import ROOT

pytestmark = pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")

DEB822 = """\
Types: deb
URIs: http://security.example.test/debian-security
Suites: bookworm-security
Components: main

Types: deb
URIs: http://disabled.example.test/debian
Suites: bookworm
Components: main
Enabled: no

# a comment between stanzas
Types: deb-src deb
URIs: http://mirror.example.test/debian http://second.example.test/debian
Suites: bookworm bookworm-updates
Components: main contrib
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
"""

ONE_LINE = """\
# deb http://commented.example.test/debian bookworm main
deb http://security.example.test/debian-security bookworm-security main
deb-src http://src.example.test/debian bookworm main
deb [arch=amd64 signed-by=/usr/share/keyrings/x.gpg] http://oneline.example.test/debian bookworm main non-free
"""


def _print_source(apt_etc, **env):
    return subprocess.run(["bash", str(ROOT / "docker" / "build-base.sh"), "--print-source"], capture_output=True,
                          text=True, timeout=30, env={**os.environ, "FATHOM_APT_ETC": str(apt_etc), **env})


def test_deb822_sources(tmp_path):
    (tmp_path / "sources.list.d").mkdir()
    (tmp_path / "sources.list.d" / "debian.sources").write_text(DEB822)
    out = _print_source(tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["http://mirror.example.test/debian", "bookworm", "debian:bookworm-slim"]


def test_one_line_sources(tmp_path):
    (tmp_path / "sources.list.d").mkdir()
    (tmp_path / "sources.list").write_text(ONE_LINE)
    out = _print_source(tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "http://oneline.example.test/debian"


def test_overrides_and_missing_mirror(tmp_path):
    (tmp_path / "sources.list.d").mkdir()
    (tmp_path / "sources.list").write_text("deb http://security.example.test/debian-security bookworm-security main\n")
    out = _print_source(tmp_path)
    assert out.returncode == 2 and "no Debian mirror found" in out.stderr and "FATHOM_BASE_MIRROR" in out.stderr
    out = _print_source(tmp_path, FATHOM_BASE_MIRROR="http://given.example.test/debian",
                        FATHOM_BASE_IMAGE="debian:trixie-slim")
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["http://given.example.test/debian", "trixie", "debian:trixie-slim"]
    out = _print_source(tmp_path, FATHOM_BASE_IMAGE="ubuntu:24.04", FATHOM_BASE_MIRROR="http://x.test/u")
    assert out.returncode == 2 and "can only build debian" in out.stderr
