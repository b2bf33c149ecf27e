# Mixed teleop over GEO with the robot's valve 33 cm beyond the operator's, out of the arm's
# reach: the engine says so within a second of locating it and holds the arm (docs/failures.md).
description: mixed teleop over GEO; the robot's valve 33 cm beyond the operator's, out of the arm's reach
link:
  profile: netem/geo-vsat.yaml
  codec: predictive
scene:
  operator_valve: [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]
  robot_valve: [1.83, -0.05, -0.17, 0.6875694, -0.0185099, -0.7068645, 0.1650708]
operator:
  mode: mixed
time_limit_s: 12
