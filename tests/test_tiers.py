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


def _collected(marks: str) -> list[str]:
    proc = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-n", "0", "-p", "no:cacheprovider", "-m", marks],
                          cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return [ln.strip() for ln in proc.stdout.splitlines() if "::" in ln]


@pytest.mark.slow
def test_the_quick_tier_leaves_out_every_grouped_test_and_every_bench_smoke(request):
    patterns = [p for group in _groups().values() for p in group]
    for p in patterns:  # each names a test file or folder that is there
        assert (ROOT / "tests" / p).exists(), p

    def grouped(nodeid: str) -> bool:
        rel = nodeid.split("::")[0].removeprefix("tests/")
        return any(rel == p or (p.endswith("/") and rel.startswith(p)) for p in patterns)

    # (node id, in the quick tier): this session's tests with the marks their collection gave
    # them (what -m selects by) when it collected the whole suite, else a collection of its own
    tests = [(it.nodeid, it.get_closest_marker("slow") is None) for it in request.session.items]
    if not any(grouped(n) for n, _ in tests):  # run on a part of the suite
        tests = [(n, False) for n in _collected("slow")] + [(n, True) for n in _collected("not slow")]
    assert [n for n, _ in tests if grouped(n)], "no grouped test collected"
    assert not [n for n, q in tests if q and grouped(n)]
    assert not [n for n, q in tests if q and "test_bench_runs_small_and_prints_json[" in n]
    # the pure cores stay in it
    for folder in ("tests/tphsmm/", "tests/wire/", "tests/linkcode/", "tests/engine/"):
        assert any(n.startswith(folder) and q for n, q in tests), folder
