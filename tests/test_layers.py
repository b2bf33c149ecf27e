"""The imports point one way (docs/layers.md): orchestration -> services -> library.

- the library (shared/fathom, ``fathom.*``) imports neither a service nor the orchestration;
  ``python -m fathom`` (``fathom/__main__.py``) is the one exception: it runs the CLI;
- a service (services/, ``fathom.services.*``) never imports the orchestration;
- a service imports another service only through that service's ``api`` module;
- the orchestration (orchestration/, ``fathom.orchestration.*``) may import anything.

Every import in every source file counts, module-level or inside a function, absolute or
relative, and so does a module named to ``importlib.import_module``.
"""

from __future__ import annotations

import ast
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIBRARY, SERVICES, ORCHESTRATION = "fathom", "fathom.services", "fathom.orchestration"
#: source folder -> the package it installs as (setup.py's package_dir)
TREES = {"shared/fathom": LIBRARY, "services": SERVICES, "orchestration": ORCHESTRATION}
#: files allowed to point upwards, and why
UPWARD_OK = {"fathom.__main__"}  # `python -m fathom` runs the CLI


def module_name(path: Path, folder: Path, package: str) -> str:
    parts = list(path.relative_to(folder).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join([package, *parts])


def imported(tree: ast.AST, module: str, is_package: bool) -> list[tuple[int, str]]:
    """(line, dotted target) for every import in ``tree``; ``from a import b`` gives ``a.b``
    (b may be a module), relative imports are resolved against ``module``."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = module.split(".")
                anchor = anchor if is_package else anchor[:-1]
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join(anchor + ([base] if base else []))
            out += [(node.lineno, f"{base}.{a.name}" if a.name != "*" else base) for a in node.names]
        elif (isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)
              and ((isinstance(node.func, ast.Attribute) and node.func.attr == "import_module")
                   or (isinstance(node.func, ast.Name) and node.func.id in ("import_module", "__import__")))):
            out.append((node.lineno, node.args[0].value))
    return out


def layer(module: str) -> str:
    for name in (ORCHESTRATION, SERVICES):
        if module == name or module.startswith(name + "."):
            return name
    return LIBRARY


def service_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[2] if len(parts) > 2 and layer(module) == SERVICES else None


def wrong_way(source: str, target: str) -> str | None:
    """Why the import ``source -> target`` breaks the layers, or None when it is fine."""
    if not (target == "fathom" or target.startswith("fathom.")):
        return None
    src, dst = layer(source), layer(target)
    if src == LIBRARY and dst != LIBRARY and source not in UPWARD_OK:
        return f"the library imports {dst}"
    if src == SERVICES and dst == ORCHESTRATION:
        return "a service imports the orchestration"
    if src == SERVICES and dst == SERVICES and service_of(source) != service_of(target):
        other = service_of(target)
        if other is None:
            return "a service imports the services package"
        api = f"{SERVICES}.{other}.api"
        if not (target == api or target.startswith(api + ".")):
            return f"a service imports service {other!r} beside its api module"
    return None


def violations(root: Path = ROOT, trees: dict[str, str] = TREES) -> list[str]:
    found = []
    for folder, package in trees.items():
        base = root / folder
        for path in sorted(base.rglob("*.py")):
            if "node_modules" in path.parts:
                continue
            module = module_name(path, base, package)
            tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
            for line, target in imported(tree, module, path.name == "__init__.py"):
                why = wrong_way(module, target)
                if why:
                    found.append(f"{path.relative_to(root)}:{line}: {module} -> {target}: {why}")
    return found


def test_the_imports_point_one_way():
    found = violations()
    assert not found, "imports against the layers (docs/layers.md):\n" + "\n".join(found)


def test_every_tree_is_scanned():
    """The check sees the real trees: each holds modules (a renamed folder would pass vacuously)."""
    for folder in TREES:
        assert len(list((ROOT / folder).rglob("*.py"))) > 5, folder


def _write(root: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text))


def test_the_check_fails_on_each_wrong_arrow(tmp_path):
    """A synthetic tree with one wrong import of each kind (and the allowed ones beside them):
    each wrong one is reported, with its file and line, and nothing else is."""
    _write(tmp_path, {
        "shared/fathom/__init__.py": "",
        "shared/fathom/__main__.py": "from fathom.orchestration.cli import main\n",
        "shared/fathom/good.py": "import numpy\nfrom fathom import wire\nfrom . import other\n",
        "shared/fathom/pkg/__init__.py": "",
        "shared/fathom/pkg/bad.py": "import os\n\n\ndef f():\n    from fathom.services.arm import core\n",
        "shared/fathom/rel.py": "from .services.arm import core\n",  # relative: fathom.services is fathom's child
        "shared/fathom/pkg/lazy.py": "import importlib\nimportlib.import_module('fathom.orchestration.cli')\n",
        "services/__init__.py": "",
        "services/arm/__init__.py": "",
        "services/arm/api.py": "from .core import ArmCore\n",
        "services/arm/core.py": "from fathom import scene\nfrom . import impedance\n",
        "services/console/__init__.py": "",
        "services/console/ok.py": "from fathom.services.arm.api import ArmCore\nfrom fathom.services.console import core\n",
        "services/console/internals.py": "from fathom.services.arm.core import ArmCore\n",
        "services/console/whole.py": "from fathom.services import arm\n",
        "services/console/up.py": "import fathom.orchestration.runner.up\n",
        "orchestration/__init__.py": "",
        "orchestration/cli.py": "from fathom.services.arm.core import ArmCore\nfrom fathom import scene\n",
    })
    found = violations(tmp_path)
    assert sorted(found) == sorted([
        "shared/fathom/pkg/bad.py:5: fathom.pkg.bad -> fathom.services.arm.core: the library imports fathom.services",
        "shared/fathom/rel.py:1: fathom.rel -> fathom.services.arm.core: the library imports fathom.services",
        "shared/fathom/pkg/lazy.py:2: fathom.pkg.lazy -> fathom.orchestration.cli: the library imports fathom.orchestration",
        "services/console/internals.py:1: fathom.services.console.internals -> fathom.services.arm.core.ArmCore: "
        "a service imports service 'arm' beside its api module",
        "services/console/whole.py:1: fathom.services.console.whole -> fathom.services.arm: "
        "a service imports service 'arm' beside its api module",
        "services/console/up.py:1: fathom.services.console.up -> fathom.orchestration.runner.up: "
        "a service imports the orchestration",
    ]), found
