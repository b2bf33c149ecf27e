# The link is cut for good at ~40 % of the task: the engine finishes it autonomously.
description: GEO link cut at 40 % of the reach; autonomous completion from the model
link:
  profile: netem/geo-vsat.yaml
  codec: predictive       # the coded operator stream (docs/link.md); raw: 50 Hz states
  tolerances:             # GEO: the engine plays the stream 0.25 s behind and interpolates between
    lag_s: 0.25           #   knots (a twentieth of the 50 Hz samples; docs/link.md, tuned on seeds 0-4)
    pos_tol_m: 0.004
    wait_s: 0.12          # ... extrapolates at most 0.12 s past its newest knot, then waits, and plays
    hedge_factor: 0       #   past what lost packets held: a loss costs a wait, not a wrong pose
  downlink:               # the arm's tool pose for the display, coded the same way (docs/link.md,
    codec: predictive     #   tuned on seeds 0-2); the full arm state beside it every 5 s
    full_state_hz: 0.2
  cut_at_fraction: 0.4
scene:
  operator_valve: [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]
  robot_valve: [1.47, 0.06, -0.23, 0.6941152, 0.0123407, -0.7069991, -0.1349223]
operator:
  mode: mixed
success:
  require_autonomous: true
time_limit_s: 40
