"""`fathom bench <area> [--json]`: benchmarks that print figures (never timed tests)."""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

NAME = "bench"
HELP = "run a benchmark and print its figures: core, generalize, link, arm, engine, registry, telemetry, sim, console, security, chaos, memory, sweep, ros2"

# area -> (module, function)
AREAS = {
    "core": ("fathom.tphsmm.bench", "bench_core"),
    "generalize": ("fathom.tphsmm.generalize", "bench_generalize"),
    "link": ("fathom.orchestration.bench.link", "bench_link"),
    "arm": ("fathom.orchestration.bench.arm", "bench_arm"),
    "engine": ("fathom.services.engine.bench", "bench_engine"),
    "registry": ("fathom.services.registry.bench", "bench_registry"),
    "telemetry": ("fathom.telemetry.bench", "bench_telemetry"),
    "sim": ("fathom.orchestration.bench.sim", "bench_sim"),
    "console": ("fathom.orchestration.bench.console", "bench_console"),
    "console-person": ("fathom.orchestration.bench.console", "bench_console_person"),  # recorded human paths via the page, GEO and LEO
    "security": ("fathom.orchestration.runner.attack", "bench_security"),  # forged/replayed/oversized/flood/rogue router
    "chaos": ("fathom.orchestration.runner.chaos", "bench_chaos"),  # kill -9 each service mid-task (real processes)
    "memory": ("fathom.orchestration.runner.memory", "bench_memory"),  # every service's RSS over a 10-minute run
    "sweep": ("fathom.orchestration.runner.sweep.bench", "bench_sweep"),
    "ros2": ("fathom.orchestration.bench.ros2", "bench_ros2"),  # the ROS 2 face: CPU, added latency, arm loop on/off
}


def add_arguments(p):
    p.add_argument("area", choices=sorted(AREAS), help="what to benchmark")
    p.add_argument("--json", action="store_true", help="print one JSON object only")
    p.add_argument("--quick", action="store_true", help="a smaller run, where the benchmark has one (generalize)")
    p.add_argument("--out", type=Path, default=None, help="folder for the benchmark's plots, where it draws some (generalize)")
    p.add_argument("--n", type=int, default=None, help="security: forged messages (10 000); chaos: kills per service (20)")


def run(args) -> int:
    module_name, func_name = AREAS[args.area]
    try:
        func = getattr(importlib.import_module(module_name), func_name)
    except (ImportError, AttributeError) as exc:
        print(f"fathom bench {args.area}: not available ({exc})", file=sys.stderr)
        return 2
    kwargs = {}
    if args.n is not None and "n" in func.__code__.co_varnames:
        kwargs["n"] = args.n
    if "progress" in func.__code__.co_varnames:
        kwargs["progress"] = lambda msg: print(f"[bench {args.area}] {msg} ...", file=sys.stderr, flush=True)
    for name in ("quick", "out"):
        if name in func.__code__.co_varnames and getattr(args, name, None):
            kwargs[name] = getattr(args, name)
    result = func(**kwargs)
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:>28}: {value}")
    return 0
