# Where the arm stops coping with a robot-side valve that is not where the operator's is:
# displacement (random direction) x rotation (random axis), mixed teleop over GEO.
# `fathom eval` covers <= 20 cm / <= 45 deg (all succeed); this maps the range beyond it.
description: mixed teleop over GEO, the robot's valve moved 0-40 cm and turned 0-90 deg from the operator's
base: mixed-geo
parameters:
  valve_offset_m: {grid: [0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40]}
  valve_rotation_deg: {grid: [0, 15, 30, 45, 60, 75, 90]}
cases: 189   # 3 per grid point, each with its own direction, axis and operator seed
seed: 0
