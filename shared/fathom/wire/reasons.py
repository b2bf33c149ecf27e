"""Why the engine is in its mode, and whether the task is within the arm's reach.

The one list of the words the engine uses in ``EngineStatus.reason`` and ``EngineStatus.reach``
(and in the ``reasons`` of a run's ``result.json``). A receiver that meets a word it does not
know (a newer engine) shows ``reason_text``, which is always plain words with numbers.

=======================  ===========  ===================================================
reason                   mode         when
=======================  ===========  ===================================================
``no_model``             hold         no task model loaded yet (waiting for a model)
``model_mismatch``       hold         the operator runs another model; the engine fetches it
``waiting_frames``       hold         the operator's or the robot's task frames are not in
``waiting_operator``     hold         a model and frames, but no operator stream yet
``operator_in_control``  mixed        the operator's motion is mapped onto the robot's frames
``direct``               direct       direct teleoperation: the operator's pose as it is
``link_lost``            autonomous   the link's heartbeat stopped: the engine finishes alone
``operator_silent``      autonomous   the link is up but the operator's stream stopped
``requested``            autonomous   the operator asked the engine to finish
``waiting_arm``          hold or      no arm state yet (the engine has never heard the arm: it
                         autonomous   drives nothing until it does), or autonomy asked for and
                                      waiting for the arm's state or the perceived frames
``arm_silent``           hold         the arm's state stopped for ``arm_state_timeout_s``: the arm
                                      is held where it was last seen; the engine goes on with
                                      what it was doing when the state is back
``awaiting_confirm``     autonomous   link restored; the engine finishes until the operator confirms
``handed_over``          mixed        control handed back to the operator (restore, confirm)
``resumed``              any          a restarted engine took up its previous mode
``task_done``            hold         the valve is turned
``aborted``              hold         the operator pressed abort
``unreachable``          hold         a key pose of the task is out of the arm's reach
``bad_scene``            hold         the perceived frames cannot be used (NaN, inside the base)
=======================  ===========  ===================================================

``reach`` (the last reach check of the task's key poses in the robot's scene):
``unknown`` (not checked yet: no model or no perceived frames), ``reachable`` (with margin),
``near_limit`` (reachable only near a joint limit or a singularity: the engine goes on and says
so in ``reason_text``), ``unreachable`` (by ``reach_miss_m`` / ``reach_miss_rad``; the engine
holds).
"""

from __future__ import annotations

from enum import Enum


class Reason(str, Enum):
    NO_MODEL = "no_model"
    MODEL_MISMATCH = "model_mismatch"
    WAITING_FRAMES = "waiting_frames"
    WAITING_OPERATOR = "waiting_operator"
    OPERATOR_IN_CONTROL = "operator_in_control"
    DIRECT = "direct"
    LINK_LOST = "link_lost"
    OPERATOR_SILENT = "operator_silent"
    REQUESTED = "requested"
    WAITING_ARM = "waiting_arm"
    ARM_SILENT = "arm_silent"
    AWAITING_CONFIRM = "awaiting_confirm"
    HANDED_OVER = "handed_over"
    RESUMED = "resumed"
    TASK_DONE = "task_done"
    ABORTED = "aborted"
    UNREACHABLE = "unreachable"
    BAD_SCENE = "bad_scene"


class Reach(str, Enum):
    UNKNOWN = "unknown"
    REACHABLE = "reachable"
    NEAR_LIMIT = "near_limit"
    UNREACHABLE = "unreachable"


#: the plain words for each reason, where the engine has nothing more to say
REASON_TEXT: dict[Reason, str] = {
    Reason.NO_MODEL: "no model",
    Reason.MODEL_MISMATCH: "the operator's model is not the engine's: fetching it",
    Reason.WAITING_FRAMES: "waiting for operator and robot frames",
    Reason.WAITING_OPERATOR: "waiting for the operator",
    Reason.OPERATOR_IN_CONTROL: "operator in control",
    Reason.DIRECT: "direct teleoperation",
    Reason.LINK_LOST: "link lost",
    Reason.OPERATOR_SILENT: "operator silent",
    Reason.REQUESTED: "requested by the operator",
    Reason.WAITING_ARM: "no arm state yet: waiting for the arm",
    Reason.ARM_SILENT: "arm silent: no arm state, holding the arm where it is",
    Reason.AWAITING_CONFIRM: "link restored: finishing until the operator confirms",
    Reason.HANDED_OVER: "handed over to the operator",
    Reason.RESUMED: "resumed after a restart",
    Reason.TASK_DONE: "task done",
    Reason.ABORTED: "aborted by the operator",
    Reason.UNREACHABLE: "the task is out of the arm's reach",
    Reason.BAD_SCENE: "the perceived frames cannot be used",
}

MAX_REASON_TEXT = 200

REASONS = frozenset(r.value for r in Reason)
REACH_VALUES = frozenset(r.value for r in Reach)


def clip_text(text: str, limit: int = MAX_REASON_TEXT) -> str:
    """``text`` on one line, at most ``limit`` characters (an ellipsis where it was cut)."""
    one = " ".join(str(text).split())
    return one if len(one) <= limit else one[: limit - 3] + "..."


__all__ = ["Reason", "Reach", "REASON_TEXT", "REASONS", "REACH_VALUES", "MAX_REASON_TEXT", "clip_text"]
