# The arm's reach for the valve task: the robot's valve placed over a grid in front of the arm
# (x forward, y sideways, 15 cm below and above the arm's shoulder), facing it or turned 45
# degrees about the vertical; mixed teleop over GEO. The report draws where the engine calls the task out of
# reach over where it succeeds (docs/failures.md).
description: the robot's valve over a grid in front of the arm (x 1.3-1.75 m, y -0.6-0.6 m, z -0.35 and -0.05 m), facing the arm or yawed 45 deg; mixed teleop over GEO
base: mixed-geo
overrides:
  time_limit_s: 30
parameters:
  valve_x_m: {grid: [1.3, 1.45, 1.6, 1.75]}
  valve_y_m: {grid: [-0.6, -0.4, -0.2, 0.0, 0.2, 0.4, 0.6]}
  valve_z_m: {grid: [-0.35, -0.05]}
  valve_yaw_deg: {grid: [0, 45]}
seed: 0
