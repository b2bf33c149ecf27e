# mixed-geo with 5 % burst loss on the uplink: the coded operator stream's loss test.
description: mixed teleop over GEO with 5 % Gilbert-Elliott loss on the uplink
link:
  profile: netem/geo-lossy.yaml
  codec: predictive
  tolerances:             # GEO: the engine plays the stream 0.25 s behind and interpolates between
    lag_s: 0.25           #   knots (a twentieth of the 50 Hz samples; docs/link.md, tuned on seeds 0-4)
    pos_tol_m: 0.004
    wait_s: 0.12          # ... extrapolates at most 0.12 s past its newest knot, then waits, and plays
    hedge_factor: 0       #   past what lost packets held: a loss costs a wait, not a wrong pose
  downlink:               # the arm's tool pose for the display, coded the same way (docs/link.md,
    codec: predictive     #   tuned on seeds 0-2); the full arm state beside it every 5 s
    full_state_hz: 0.2
scene:
  operator_valve: [1.5, 0.0, -0.2, 0.7071067811865476, 0.0, -0.7071067811865476, 0.0]
  robot_valve: [1.53, -0.05, -0.17, 0.6875694, -0.0185099, -0.7068645, 0.1650708]
operator:
  mode: mixed
time_limit_s: 40
