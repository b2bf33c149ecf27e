"""The arm's reach: joint-limited IK of a task's key poses, with a margin (Pinocchio)."""

from fathom.reach.check import (NEAR_LIMIT, REACHABLE, UNREACHABLE, KeyResult, ReachChecker, ReachConfig, ReachReport,
                                grasp_error, key_poses, turn_about_valve, turn_room)
from fathom.reach.ik import IKResult, solve
from fathom.reach.kinematics import ArmKinematics

__all__ = ["ArmKinematics", "IKResult", "solve", "ReachChecker", "ReachConfig", "ReachReport", "KeyResult", "key_poses",
           "turn_about_valve", "turn_room", "grasp_error", "REACHABLE", "NEAR_LIMIT", "UNREACHABLE"]
