"""Helpers for the compose tests: the checkout, and the docker/ scripts (not a package) as modules."""

import importlib.util
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def load_script(name: str):
    path = ROOT / "docker" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"fathom_docker_{name}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module
