"""Learning and reproduction: the TP-HSMM, LQT, frames, quaternions and frame mapping."""

from fathom.tphsmm.frames import Frame
from fathom.tphsmm.model import TPHSMM, FitWarning, Locator, Plan, Planner, PlanWarning
from fathom.tphsmm.model_file import ModelFileError

__all__ = ["Frame", "TPHSMM", "FitWarning", "Locator", "Plan", "Planner", "PlanWarning", "ModelFileError"]
