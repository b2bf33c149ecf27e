# LEO with handover spikes and loss bursts, plus two short cuts: the engine flips between
# mixed and autonomous and hands control back each time the link returns.
description: LEO link with handovers and two short outages; resume mixed on restore
link:
  profile: netem/leo.yaml
  codec: predictive       # the coded operator stream (docs/link.md); raw: 50 Hz states
  outages:
    - {start_s: 1.5, duration_s: 2.0}
    - {start_s: 5.0, duration_s: 1.5}
scene:
  robot_valve: [1.52, 0.04, -0.18, 0.7025614, -0.0185099, -0.7068645, 0.0800468]
engine:
  restore_policy: resume_mixed
time_limit_s: 40
