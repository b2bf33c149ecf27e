# L-band (FleetBroadband-like) GEO service: 128-352 kbit/s, ~700 ms RTT, and gaps (blockage,
# beam switches) of up to 70 s.
name: l-band
description: L-band GEO, 128 kbit/s up / 352 kbit/s down, ~700 ms RTT, gaps up to 70 s
overhead_bytes: 48
key_ids: true              # keys go once in full, then as 2-byte ids (Zenoh declared key expressions)
uplink:
  latency_ms: 340
  jitter: {distribution: exponential, ms: 25}
  bandwidth_kbps: 128
  loss: {model: gilbert_elliott, loss_rate: 0.01, mean_burst: 4}
downlink:
  latency_ms: 340
  jitter: {distribution: exponential, ms: 25}
  bandwidth_kbps: 352
  loss: {model: gilbert_elliott, loss_rate: 0.01, mean_burst: 4}
outages:
  random: {mean_up_s: 300, mean_down_s: 20, max_down_s: 70}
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
