"""The direct-teleop person (move and wait): it decides its next move reaction_s after the
delayed picture shows the arm at rest, not after its own command ended."""

import numpy as np

from fathom.scenario import load_scenario
from fathom.services.operator.core import HOME_TOOL_POSE
from fathom.services.operator.direct import MoveAndWait

DOWN_PERIOD = 0.2  # the arm state the person watches arrives at 5 Hz


def _feed(person, t, pose, speed):
    person.on_feedback(t, pose, [speed, 0.0, 0.0, 0.0, 0.0, 0.0], False, 0.0)


def test_next_move_waits_for_the_picture_of_rest_then_reaction_time():
    valve = np.asarray(load_scenario("mixed-geo").scene.robot_valve, dtype=float)
    start = np.asarray(HOME_TOOL_POSE, dtype=float)
    p = MoveAndWait(valve, start, seed=0, reaction_s=1.0, move_s=1.0)
    _feed(p, 0.0, start, 0.0)
    p.step(0.0)  # looks, plans the first move
    assert p.phase == "move" and p.moves == 1
    # the picture lags the command: it shows the arm moving until 1.6 s, at rest from 1.8 s
    t, decided = 0.0, None
    while t < 6.0 and decided is None:
        t = round(t + 0.02, 10)
        if abs(t / DOWN_PERIOD - round(t / DOWN_PERIOD)) < 1e-9:
            _feed(p, t, start, 0.05 if t <= 1.6 else 0.0)
        p.step(t)
        if p.moves == 2:
            decided = t
    # at rest in the pictures of 1.8 s and 2.0 s: the second one shows it; 1 s to decide
    assert decided is not None and abs(decided - 3.0) < 0.021, decided


def test_a_move_the_picture_never_shows_still_waits_reaction_time_after_its_end():
    """A tiny correction (slower than the settle speed all along) is judged once it ended."""
    valve = np.asarray(load_scenario("mixed-geo").scene.robot_valve, dtype=float)
    start = np.asarray(HOME_TOOL_POSE, dtype=float)
    p = MoveAndWait(valve, start, seed=0, reaction_s=1.0, move_s=1.0)
    _feed(p, 0.0, start, 0.0)
    p.step(0.0)
    t, decided = 0.0, None
    while t < 6.0 and decided is None:
        t = round(t + 0.02, 10)
        if abs(t / DOWN_PERIOD - round(t / DOWN_PERIOD)) < 1e-9:
            _feed(p, t, start, 0.001)
        p.step(t)
        if p.moves == 2:
            decided = t
    # pictures after the move's end (1.0 s): 1.2 s and 1.4 s show rest; decide at 2.4 s
    assert decided is not None and abs(decided - 2.4) < 0.021, decided
