"""The one CLI: ``fathom <command>``.

Each command is a module in :mod:`fathom.orchestration.commands` that defines ``NAME``, ``HELP``,
``add_arguments(parser)`` and ``run(args) -> int``. Command modules import their heavy
dependencies inside ``run`` so that ``fathom --help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys

from fathom import __version__
from fathom.orchestration import commands


def _command_modules():
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"fathom.orchestration.commands.{info.name}")
        if hasattr(module, "NAME") and hasattr(module, "run"):
            yield module


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="fathom",
        description="Semi-autonomous ROV teleoperation over a satellite link (TP-HSMM + LQT).",
    )
    parser.add_argument("--version", action="version", version=f"fathom {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="<command>")
    for module in _command_modules():
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "_run"):
        parser.print_help()
        return 2
    try:
        code = int(args._run(args) or 0)
        sys.stdout.flush()  # here, so that a closed pipe is caught below and not at exit
        return code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `fathom view latest --summary | head -2`: the reader stopped reading
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
        return 141
    except (ValueError, FileNotFoundError) as exc:
        # Bad input: one clear line, no traceback from deep inside.
        print(f"fathom {args.command}: error: {exc}", file=sys.stderr)
        return 2


def entry() -> None:
    """The process entry (the ``fathom`` command, ``python -m fathom``): :func:`main`, then
    the exit without the interpreter's teardown of its modules.

    Once ``main`` has returned, every service has closed what it opened (its Zenoh session,
    its recording, its files); what the interpreter would still do is free every module it
    loaded (numpy, scipy, numba, MuJoCo, Rerun), 0.4-0.9 s of CPU per process at each stop
    of a deployment. The exit handlers still run (Rerun's and logging's flushes among them)
    and the standard streams are flushed. While a thread that is not a daemon still runs,
    Python exits as usual: it waits for that thread.
    """
    code = main()
    import atexit
    import os
    import threading

    main_thread = threading.main_thread()
    if any(t.is_alive() and not t.daemon for t in threading.enumerate() if t is not main_thread):
        sys.exit(code)
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe or stream: nothing more can reach it
            pass
    os._exit(code)


if __name__ == "__main__":  # pragma: no cover
    entry()
