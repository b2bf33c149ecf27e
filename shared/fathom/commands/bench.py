"""`fathom bench <area> [--json]`: benchmarks that print figures (never timed tests)."""

from __future__ import annotations

import importlib
import json
import sys

NAME = "bench"
HELP = "run a benchmark and print its figures: core, link, arm, engine, registry, telemetry, sim, sweep"

# area -> (module, function)
AREAS = {
    "core": ("fathom.tphsmm.bench", "bench_core"),
    "link": ("fathom.services.link.bench", "bench_link"),
    "arm": ("fathom.services.arm.bench", "bench_arm"),
    "engine": ("fathom.services.engine.bench", "bench_engine"),
    "registry": ("fathom.services.registry.bench", "bench_registry"),
    "telemetry": ("fathom.telemetry.bench", "bench_telemetry"),
    "sim": ("fathom.runner.bench", "bench_sim"),
    "sweep": ("fathom.runner.sweep.bench", "bench_sweep"),
}


def add_arguments(p):
    p.add_argument("area", choices=sorted(AREAS), help="what to benchmark")
    p.add_argument("--json", action="store_true", help="print one JSON object only")


def run(args) -> int:
    module_name, func_name = AREAS[args.area]
    try:
        func = getattr(importlib.import_module(module_name), func_name)
    except (ImportError, AttributeError) as exc:
        print(f"fathom bench {args.area}: not available ({exc})", file=sys.stderr)
        return 2
    kwargs = {}
    if "progress" in func.__code__.co_varnames:
        kwargs["progress"] = lambda msg: print(f"[bench {args.area}] {msg} ...", file=sys.stderr, flush=True)
    result = func(**kwargs)
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:>28}: {value}")
    return 0
