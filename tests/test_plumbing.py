"""One way for each piece of plumbing (docs/layers.md): the process environment is read in
the settings modules only (fathom.environment, fathom.config), and signal handlers are
installed by fathom.signals.StopOnSignal only."""

from __future__ import annotations

import ast
from pathlib import Path

from test_layers import ROOT, TREES, _write

#: files that may touch os.environ, and why
ENVIRONMENT_OK = {
    "shared/fathom/environment.py": "the environment's settings module",
    "shared/fathom/config.py": "the services' settings (FATHOM_<SECTION>_<FIELD>, FATHOM_CONFIG)",
    "shared/fathom/__init__.py": "thread counts for the BLAS libraries, set before numpy loads",
}
SIGNALS_OK = {"shared/fathom/signals.py"}


def _uses(tree: ast.AST) -> tuple[list[int], list[int]]:
    """(lines touching the environment, lines installing a signal handler)."""
    env, sig = [], []
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            if node.value.id in ("os", "_os") and node.attr in ("environ", "getenv", "putenv", "unsetenv"):
                env.append(node.lineno)
            if node.value.id == "signal" and node.attr == "signal":
                sig.append(node.lineno)
        elif isinstance(node, ast.ImportFrom) and node.module == "os":
            env += [node.lineno for a in node.names if a.name in ("environ", "getenv", "putenv")]
        elif isinstance(node, ast.ImportFrom) and node.module == "signal":
            sig += [node.lineno for a in node.names if a.name == "signal"]
    return env, sig


def plumbing_violations(root: Path = ROOT) -> list[str]:
    found = []
    for folder in TREES:
        for path in sorted((root / folder).rglob("*.py")):
            if "node_modules" in path.parts:
                continue
            rel = path.relative_to(root).as_posix()
            env, sig = _uses(ast.parse(path.read_text(encoding="utf-8")))
            if rel not in ENVIRONMENT_OK:
                found += [f"{rel}:{n}: reads the environment beside fathom.environment" for n in env]
            if rel not in SIGNALS_OK:
                found += [f"{rel}:{n}: a signal handler beside fathom.signals.StopOnSignal" for n in sig]
    return found


def test_one_settings_path_and_one_signal_helper():
    found = plumbing_violations()
    assert not found, "\n".join(found)


def test_the_check_fails_on_each_kind(tmp_path):
    _write(tmp_path, {
        "shared/fathom/environment.py": "import os\nos.environ.get('FATHOM_HOME')\n",
        "shared/fathom/signals.py": "import signal\nsignal.signal(signal.SIGINT, print)\n",
        "shared/fathom/x.py": "import os\n\n\ndef f():\n    return os.environ['HOME'], os.getenv('A')\n",
        "services/a/b.py": "from os import environ\nimport signal\nsignal.signal(signal.SIGTERM, print)\n",
        "orchestration/c.py": "from signal import signal\nimport os\nos.getpid()\n",
    })
    assert sorted(plumbing_violations(tmp_path)) == sorted([
        "shared/fathom/x.py:5: reads the environment beside fathom.environment",
        "shared/fathom/x.py:5: reads the environment beside fathom.environment",
        "services/a/b.py:1: reads the environment beside fathom.environment",
        "services/a/b.py:3: a signal handler beside fathom.signals.StopOnSignal",
        "orchestration/c.py:1: a signal handler beside fathom.signals.StopOnSignal",
    ])
