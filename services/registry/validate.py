"""Model-file validation at the registry's door.

A validator takes the offered bytes and either returns a :class:`CheckedModel` (the bytes to
store and the model's metadata) or raises :class:`InvalidModelError` naming what is wrong.
The default validator parses the file with the learning library itself
(``fathom.tphsmm.TPHSMM.from_bytes``), so the registry accepts exactly what the engine can load.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from fathom.registry.errors import InvalidModelError


@dataclass(frozen=True)
class CheckedModel:
    """A model file that passed validation."""

    data: bytes  # the bytes to store (the canonical file bytes)
    metadata: Mapping[str, Any] = field(default_factory=dict)


Validator = Callable[[bytes], CheckedModel]


def tphsmm_validator(data: bytes) -> CheckedModel:
    """Parse ``data`` as a TP-HSMM model file; reject anything the library would not load."""
    try:
        from fathom.tphsmm import TPHSMM
    except ImportError as exc:  # the library is part of the package; this is a broken install
        raise InvalidModelError(f"cannot validate model files: fathom.tphsmm unavailable ({exc})") from None
    try:
        model = TPHSMM.from_bytes(bytes(data))
    except ValueError as exc:  # ModelFileError subclasses ValueError
        raise InvalidModelError(f"not a valid TP-HSMM model file: {exc}") from None
    except Exception as exc:  # a parser bug on hostile input must still read as a rejection
        raise InvalidModelError(f"not a valid TP-HSMM model file: {type(exc).__name__}: {exc}") from None
    canonical = model.to_bytes()
    return CheckedModel(data=canonical, metadata=dict(model.metadata))
