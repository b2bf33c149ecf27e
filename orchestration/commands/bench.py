"""`fathom bench <area> [--json] [--set NAME=VALUE ...]`: benchmarks that print figures (never timed tests)."""

from __future__ import annotations

import importlib
import inspect
import json
import sys
import typing
from pathlib import Path

from fathom.bench import BenchFailed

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
# a benchmark's keyword arguments that are not settings (the command passes them itself)
_NOT_SETTINGS = ("progress",)


def add_arguments(p):
    p.add_argument("area", choices=sorted(AREAS), help="what to benchmark")
    p.add_argument("--json", action="store_true", help="print one JSON object only")
    p.add_argument("--quick", action="store_true", help="a smaller run, where the benchmark has one (generalize)")
    p.add_argument("--out", type=Path, default=None, help="folder for the benchmark's plots, where it draws some (generalize)")
    p.add_argument("--n", type=int, default=None, help="security: forged messages (10 000); chaos: kills per service (20)")
    p.add_argument("--set", dest="settings", action="append", default=[], metavar="NAME=VALUE",
                   help="one of the benchmark's settings (its sizes and durations, defaults as documented), "
                        "e.g. `fathom bench link --set n_latency=100`; a value is read as JSON where it parses "
                        "(lists: --set 'services=[\"engine\"]'); `--set list` prints the settings and their defaults")


def settings_of(func) -> dict[str, tuple[typing.Any, typing.Any]]:
    """The benchmark's settings: name -> (type, default), from its signature."""
    hints = typing.get_type_hints(func)
    out = {}
    for name, param in inspect.signature(func).parameters.items():
        if name in _NOT_SETTINGS or param.default is inspect.Parameter.empty:
            continue
        out[name] = (hints.get(name, typing.Any), param.default)
    return out


def parse_settings(func, pairs: list[str]) -> dict:
    """``NAME=VALUE`` strings, validated against the benchmark's signature; ValueError names what is wrong."""
    from pydantic import TypeAdapter, ValidationError

    known = settings_of(func)
    out = {}
    for pair in pairs:
        name, sep, raw = pair.partition("=")
        name = name.strip()
        if not sep or not name:
            raise ValueError(f"--set {pair!r}: expected NAME=VALUE")
        if name not in known:
            raise ValueError(f"unknown setting {name!r} (known: {', '.join(known) or 'none'})")
        try:
            value = json.loads(raw)
        except ValueError:
            value = raw
        try:
            out[name] = TypeAdapter(known[name][0]).validate_python(value)
        except ValidationError as exc:
            raise ValueError(f"setting {name}={raw!r}: {exc.errors()[0]['msg']}") from None
    return out


def run(args) -> int:
    module_name, func_name = AREAS[args.area]
    try:
        func = getattr(importlib.import_module(module_name), func_name)
    except (ImportError, AttributeError) as exc:
        print(f"fathom bench {args.area}: not available ({exc})", file=sys.stderr)
        return 2
    pairs = list(getattr(args, "settings", None) or [])
    if "list" in pairs:
        for name, (kind, default) in settings_of(func).items():
            print(f"{name:>20} = {default!r}  ({getattr(kind, '__name__', kind)})")
        return 0
    try:
        kwargs = parse_settings(func, pairs)
    except ValueError as exc:
        print(f"fathom bench {args.area}: {exc}", file=sys.stderr)
        return 2
    params = inspect.signature(func).parameters
    if args.n is not None and "n" in params:
        kwargs.setdefault("n", args.n)
    if "progress" in params:
        kwargs["progress"] = lambda msg: print(f"[bench {args.area}] {msg} ...", file=sys.stderr, flush=True)
    for name in ("quick", "out"):
        if name in params and getattr(args, name, None):
            kwargs.setdefault(name, getattr(args, name))
    try:
        result = func(**kwargs)
    except BenchFailed as exc:
        print(f"fathom bench {args.area}: {exc}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(result))
    else:
        for key, value in result.items():
            print(f"{key:>28}: {value}")
    return 0
