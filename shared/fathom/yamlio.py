"""Reading the project's YAML files (config, scenarios, link profiles): one mapping per file.

libyaml's loader when PyYAML was built with it: a link profile parses in ~0.6 ms instead of
~4.5 ms, which is ~1 % of a whole ``fathom sim`` run. Errors name the kind of file and its path.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_mapping(path: str | Path, what: str, *, error: type[Exception] = ValueError,
                 expected: str = "a mapping", empty_ok: bool = False) -> dict[str, Any]:
    """The top-level mapping of a YAML file. ``what`` names the file in errors ("scenario",
    "link profile", ...); problems raise ``error`` (a missing file: FileNotFoundError, which
    callers may word themselves); an empty file is ``{}`` where ``empty_ok``."""
    p = Path(path)
    text = p.read_text()
    try:
        doc = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        raise error(f"{what} {p} is not valid YAML: {exc}") from None
    if doc is None and empty_ok:
        return {}
    if not isinstance(doc, dict):
        raise error(f"{what} {p}: expected {expected}")
    return doc
