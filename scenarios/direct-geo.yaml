# The paper's baseline (Sect. 5.4): direct teleoperation with video over GEO, move-and-wait.
description: direct teleop over GEO with the wrist camera; the operator moves and waits
link:
  profile: netem/geo-vsat.yaml
scene:
  operator_valve: [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]
  robot_valve: [1.53, -0.05, -0.17, 0.6875694, -0.0185099, -0.7068645, 0.1650708]
operator:
  mode: direct
time_limit_s: 150
