"""The quick tier, `pytest -m "not slow"`: none of the tests that start deployments, browsers, Ray
or Docker (the xdist groups of tests/conftest.py), and no `fathom bench` smoke."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _groups() -> dict:
    """tests/conftest.py's XDIST_GROUPS (loaded by path: other folders have a conftest of their own)."""
    spec = importlib.util.spec_from_file_location("fathom_tests_conftest", ROOT / "tests" / "conftest.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.XDIST_GROUPS


def _collected(*args: str) -> list[str]:
    proc = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-n", "0", "-p", "no:cacheprovider", *args],
                          cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return [ln.strip() for ln in proc.stdout.splitlines() if "::" in ln]


@pytest.mark.slow
def test_the_quick_tier_leaves_out_every_grouped_test_and_every_bench_smoke():
    quick = _collected("-m", "not slow")
    everything = _collected()
    assert set(quick) < set(everything)
    patterns = [p for group in _groups().values() for p in group]

    def grouped(node: str) -> bool:
        rel = node.split("::")[0].removeprefix("tests/")
        return any(rel == p or (p.endswith("/") and rel.startswith(p)) for p in patterns)

    assert [n for n in everything if grouped(n)], "no grouped test collected: the patterns no longer match the files"
    assert not [n for n in quick if grouped(n)]
    assert not [n for n in quick if "test_bench_runs_small_and_prints_json[" in n]
    # the pure cores stay in it
    for folder in ("tests/tphsmm/", "tests/wire/", "tests/linkcode/", "tests/engine/"):
        assert any(n.startswith(folder) for n in quick), folder
