"""Learning and reproduction: the TP-HSMM, LQT, frames, quaternions and frame mapping.

The estimator's names load on first use (PEP 562): a process that needs only the quaternions or
the frames (the arm, the judge, the scene) does not import the EM, numba or scipy.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from fathom.tphsmm.frames import Frame
    from fathom.tphsmm.model import TPHSMM, FitWarning, Locator, Plan, Planner, PlanWarning
    from fathom.tphsmm.model_file import ModelFileError

__all__ = ["Frame", "TPHSMM", "FitWarning", "Locator", "Plan", "Planner", "PlanWarning", "ModelFileError"]

_HOME = {"Frame": "fathom.tphsmm.frames", "ModelFileError": "fathom.tphsmm.model_file",
         **{name: "fathom.tphsmm.model" for name in ("TPHSMM", "FitWarning", "Locator", "Plan", "Planner", "PlanWarning")}}


def __getattr__(name: str):
    if name not in _HOME:
        raise AttributeError(f"module 'fathom.tphsmm' has no attribute {name!r}")
    value = getattr(importlib.import_module(_HOME[name]), name)
    globals()[name] = value
    return value
