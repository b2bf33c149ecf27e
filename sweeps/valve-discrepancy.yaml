# Where the arm stops coping with a robot-side valve that is not where the operator's is:
# displacement (random direction) x rotation (random axis), mixed teleop over GEO.
# Within the eval's range (<= 20 cm, <= 45 deg) every case succeeds; this maps beyond it.
description: mixed teleop over GEO, robot valve moved 0-40 cm and turned 0-90 deg from the operator's
base: mixed-geo
parameters:
  valve_offset_m: {grid: [0.0, 0.08, 0.16, 0.24, 0.32, 0.40]}
  valve_rotation_deg: {grid: [0, 15, 30, 45, 60, 75, 90]}
cases: 126   # 3 cases (directions, axes, operator seeds) per grid point
seed: 0
