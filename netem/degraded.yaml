# A bad day on GEO: heavy jitter, 64 kbit/s, bursty 5 % loss, frequent short outages and one
# scheduled 20 s outage a minute into the run.
name: degraded
description: degraded GEO, 64 kbit/s, 5 % burst loss, outages every ~30 s and a 20 s cut at t=60 s
overhead_bytes: 48
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink:
  latency_ms: 350
  jitter: {distribution: exponential, ms: 60}
  bandwidth_kbps: 64
  loss: {model: gilbert_elliott, loss_rate: 0.05, mean_burst: 8}
downlink:
  latency_ms: 350
  jitter: {distribution: exponential, ms: 60}
  bandwidth_kbps: 64
  loss: {model: gilbert_elliott, loss_rate: 0.05, mean_burst: 8}
outages:
  scheduled: [{start_s: 60, duration_s: 20}]
  random: {mean_up_s: 30, mean_down_s: 3, max_down_s: 15}
priorities:            # drop priority by key prefix: 0 is dropped last
  fathom/operator/command: 0
  fathom/operator/state: 1
  fathom/link/heartbeat: 1
  fathom/operator/frames: 2
  fathom/registry: 3
  fathom/engine/status: 3
  fathom/engine/prediction: 4
  fathom/arm/state/down: 5
  fathom/arm/camera: 7
