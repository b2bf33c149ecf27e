import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")


def reference_data_dir() -> Path:
    """The public demonstration sets (pbdlib's Data02 etc.): $FATHOM_DATA_DIR, else the
    ``shared/data`` folder beside the checkout (``../shared/data``, where CI has it).
    (FATHOM_SHARED_DATA, the older name, is read too.)"""
    given = os.environ.get("FATHOM_DATA_DIR") or os.environ.get("FATHOM_SHARED_DATA")
    if given:
        return Path(given).expanduser()
    return Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = reference_data_dir()
    if not path.is_dir():
        pytest.skip(f"reference data folder not found at {path} (set FATHOM_DATA_DIR to the folder holding "
                    "pbdlib_matlab_Data02_tpgmm.npz)")
    return path


@pytest.fixture(scope="session")
def fathom_up(tmp_path_factory):
    """``fathom up NAME`` as a user types it, run once per scenario and shared by the tests that
    only read what it left (its verdict, recording, reports): ``fathom_up(name)`` gives (exit
    code, result.json, run folder, output). The tests that use it are in the stack group, so
    they share the run on one worker."""
    done: dict[str, tuple[int, dict, Path, str]] = {}

    def run(name: str) -> tuple[int, dict, Path, str]:
        if name not in done:
            runs = tmp_path_factory.mktemp(f"up-{name}")
            proc = subprocess.run([sys.executable, "-m", "fathom", "up", name, "--runs", str(runs)], cwd=_TESTS.parent,
                                  capture_output=True, text=True, timeout=300)
            run_dir = sorted(p for p in runs.iterdir() if p.is_dir())[-1]
            result = json.loads((run_dir / "result.json").read_text())
            done[name] = (proc.returncode, result, run_dir, proc.stdout + proc.stderr)
        return done[name]

    return run


# ---------------------------------------------------------------- running side by side
# `python3 -m pytest` runs on two xdist workers (pyproject's addopts: -n 2 --dist loadgroup).
# The tests of one group run one after another on one worker; different groups and ungrouped
# tests run side by side. A group holds tests that must not share the machine's two cores with
# each other: each starts many processes (a whole deployment, a browser, a Ray cluster, Docker)
# or measures a real-time loop. Files are matched by their path under tests/; a test can also
# carry its own mark (pytest.mark.xdist_group("stack")).
XDIST_GROUPS = {
    # the full compose run: minutes of image build and three deployments (FATHOM_TEST_COMPOSE=1)
    "docker": ("compose/test_compose_docker.py",),
    # whole deployments of real processes (fathom up, kill runs, the arm's loop under load)
    # and Chromium through chromedriver with the console and a deployment behind it (its
    # software-rendered page takes a core: beside another deployment, both ran 3-5x slower)
    "stack": ("system/test_up.py", "chaos/", "telemetry/test_up_recording.py", "integration/",
              "compose/test_same_as_up.py", "security/test_attacks.py",
              "arm/test_service.py", "ros2/test_run_backend.py", "ros2/test_run_mcap.py",  # (its camera rate and loop timing are measured)
              "console/test_browser.py", "console/test_page.py", "console/test_demos_console.py",
              "link/test_link_zenoh.py"),  # (the link's shaped delays and rates are measured to milliseconds)
    # Ray clusters (a head node, raylets, workers)
    "ray": ("sweep/test_local_sweep.py", "sweep/test_cluster.py", "sweep/test_resume_and_crash.py"),
}
# the longest first, so the two workers end together (each group is one unit of work)
GROUP_ORDER = ("docker", "stack", "ray")
_TESTS = Path(__file__).resolve().parent


def _group_of(item) -> str | None:
    mark = item.get_closest_marker("xdist_group")
    if mark is not None:
        return mark.args[0] if mark.args else mark.kwargs.get("name")
    try:
        rel = Path(str(item.path)).resolve().relative_to(_TESTS).as_posix()
    except ValueError:
        return None
    for group, patterns in XDIST_GROUPS.items():
        if any(rel == p or (p.endswith("/") and rel.startswith(p)) for p in patterns):
            return group
    return None


@pytest.hookimpl(tryfirst=True)  # before xdist reads the marks (it suffixes the node ids with the group)
def pytest_collection_modifyitems(config, items):
    groups = {}
    for item in items:
        group = _group_of(item)
        if group is not None:
            if item.get_closest_marker("xdist_group") is None:
                item.add_marker(pytest.mark.xdist_group(group))
            # a group's tests start deployments, browsers, Ray or Docker: never the quick tier
            # (`pytest -m "not slow"`)
            if item.get_closest_marker("slow") is None:
                item.add_marker(pytest.mark.slow)
            groups[item.nodeid] = group
    rank = {g: i for i, g in enumerate(GROUP_ORDER)}
    # stable: the grouped tests first (longest group first), then the rest in their order
    items.sort(key=lambda it: rank.get(groups.get(it.nodeid), len(rank)) if it.nodeid in groups else len(rank) + 1)


# ---------------------------------------------------------------- where the suite's CPU goes
# `python3 -m pytest --cpu-report`: per test, its wall time and the CPU of the test process and
# of the child processes it waited for (a deployment's services count: `fathom up` waits for
# them; a Ray cluster's workers do not), summed over the run and per worker. On two cores the
# run cannot end before its core-seconds over two.
def pytest_addoption(parser):
    parser.addoption("--cpu-report", action="store_true",
                     help="print the run's core-seconds and the tests that use the most CPU")


_CPU_ROWS: list[dict] = []


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    if not item.config.getoption("cpu_report"):
        yield
        return
    import resource
    import time

    def cpu() -> float:
        return sum(u.ru_utime + u.ru_stime for u in (resource.getrusage(resource.RUSAGE_SELF),
                                                     resource.getrusage(resource.RUSAGE_CHILDREN)))

    c0, w0 = cpu(), time.perf_counter()
    yield
    _CPU_ROWS.append({"test": item.nodeid, "wall_s": time.perf_counter() - w0, "cpu_s": cpu() - c0,
                      "worker": os.environ.get("PYTEST_XDIST_WORKER", "main")})


def pytest_sessionfinish(session):
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None and session.config.getoption("cpu_report"):
        workeroutput["cpu_rows"] = json.dumps(_CPU_ROWS)  # to the controller (xdist)


def pytest_testnodedown(node, error):
    rows = getattr(node, "workeroutput", {}).get("cpu_rows")
    if rows:
        _CPU_ROWS.extend(json.loads(rows))


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    if not config.getoption("cpu_report") or not _CPU_ROWS:
        return
    tr = terminalreporter
    total = sum(r["cpu_s"] for r in _CPU_ROWS)
    tr.write_sep("=", f"CPU: {total:.0f} core-s over {len(_CPU_ROWS)} tests")
    for w in sorted({r["worker"] for r in _CPU_ROWS}):
        mine = [r for r in _CPU_ROWS if r["worker"] == w]
        tr.write_line(f"{w}: {sum(r['wall_s'] for r in mine):.0f} s of tests, {sum(r['cpu_s'] for r in mine):.0f} core-s")
    for r in sorted(_CPU_ROWS, key=lambda r: -r["cpu_s"])[:20]:
        tr.write_line(f"{r['cpu_s']:7.1f} core-s {r['wall_s']:7.1f} s  {r['test']}")
